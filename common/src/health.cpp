#include "auv/common/health.hpp"

#include <iostream>

namespace auv {
namespace {
// The IDL's bounded strings: a longer text would not serialise, so it is cut (and says so).
std::string bounded(const std::string& s, std::size_t max) {
  if (s.size() <= max) return s;
  return s.substr(0, max - 3) + "...";
}
}  // namespace

Health::Health(dds::Participant& participant, std::string source, std::uint32_t vehicle_id, double sample_period_s)
    : source_(std::move(source)),
      vehicle_id_(vehicle_id),
      period_s_(sample_period_s),
      log_(source_),
      events_(participant),
      counters_(participant) {}

void Health::publish_event(std::uint64_t seq, std::uint32_t severity, const std::string& code,
                           const std::string& text) {
  msg::MissionEvent e;
  e.vehicle_id(vehicle_id_);
  e.seq(seq);
  e.stamp(static_cast<double>(seq) * period_s_);
  e.source(bounded(source_, 32));
  e.severity(severity);
  e.code(bounded(code, 48));
  e.text(bounded(text, 400));
  events_.write(e);
}

void Health::warn(std::uint64_t seq, const std::string& code, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  const unsigned long count = log_.warn(code, text);
  if (count == 0) return;
  publish_event(seq, msg::EVENT_WARNING, code, count > 1 ? text + " (" + std::to_string(count) + " so far)" : text);
}

void Health::abort(std::uint64_t seq, const std::string& code, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::cerr << source_ << ": aborting the mission: " << text << std::endl;
  publish_event(seq, msg::EVENT_ABORT, code, text);
}

void Health::publish_counters(std::uint64_t seq, const Counters& counters, Counting when) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (when == Counting::kPeriodic && now - last_counters_ < std::chrono::seconds(1)) return;
  last_counters_ = now;
  msg::ProcessCounters m;
  m.vehicle_id(vehicle_id_);
  m.source(bounded(source_, 32));
  m.seq(seq);
  m.stamp(static_cast<double>(seq) * period_s_);
  // Once final, always: the last tick stays handled, and a later once-a-second publication must not
  // replace the final figures with ones the recorder would wait on.
  final_sent_ = final_sent_ || when == Counting::kFinal;
  m.final_figures(final_sent_);
  for (const auto& [name, value] : counters) {
    if (m.counters().size() >= 64) break;
    msg::Counter c;
    c.name(bounded(name, 48));
    c.value(value);
    m.counters().push_back(c);
  }
  counters_.write(m);
}

void Health::flush(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  events_.wait_for_acknowledgments(timeout);
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
  if (left.count() > 0) counters_.wait_for_acknowledgments(left);
}

}  // namespace auv
