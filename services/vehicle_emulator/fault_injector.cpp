#include "fault_injector.hpp"

#include <chrono>
#include <iostream>
#include <stdexcept>

#include "auv/common/runtime.hpp"

namespace auv::emulator {

FaultInjector::FaultInjector(std::vector<Attack> attacks, std::optional<FloodSpec> flood, link::Transport& transport,
                             link::Authenticator* auth, std::string program, const std::string& record_path,
                             std::optional<RecordedLines> replay)
    : attacks_(std::move(attacks)),
      flood_(flood),
      transport_(transport),
      auth_(auth),
      program_(std::move(program)),
      other_key_(link::LinkKey::from_hex("5a5a5a5a5a5a5a5a5a5a5a5a5a5a5a5a")),
      replay_(std::move(replay)) {
  if (!record_path.empty()) {
    record_.open(record_path, std::ios::out | std::ios::trunc);
    if (!record_) throw std::runtime_error("--record-lines: cannot write " + record_path);
  }
}

void FaultInjector::record(const std::string& phase, bool sent, const std::string& lines) {
  if (!record_.is_open()) return;
  std::size_t start = 0;
  while (start < lines.size()) {
    std::size_t end = lines.find_first_of("\r\n", start);
    if (end == std::string::npos) end = lines.size();
    if (end > start) {
      const std::string entry = recording_entry(phase, sent, std::string_view(lines).substr(start, end - start));
      if (recorded_.insert(entry).second) record_ << entry << std::flush;
    }
    start = end + 1;
  }
}

// The recorded lines of `phase` (CR LF each), once per key; said on stderr as `what` lines.
std::string FaultInjector::replay_once(const std::string& key, bool received, const std::string& phase,
                                       const std::string& what) {
  if (!replay_ || !replayed_.insert(key).second) return "";
  const auto& lines = received ? replay_->received : replay_->sent;
  const auto it = lines.find(phase);
  if (it == lines.end()) return "";
  std::string out;
  for (const auto& l : it->second) out += l + "\r\n";
  std::cerr << program_ << ": fault injection: " << it->second.size() << " " << what << std::endl;
  return out;
}

std::string FaultInjector::replay_sent(const std::string& phase) {
  return replay_once("tx " + phase, false, phase, "lines another run sent in its phase " + phase + ", replayed");
}

std::string FaultInjector::replay_hello_again() {
  return replay_once("tx hello again", false, kHelloPhase,
                     "hello lines of another run replayed again, this run's session settled");
}

std::string FaultInjector::replay_received(const std::string& phase) {
  return replay_once("rx " + phase, true, phase,
                     "lines the bridge of another run sent in its phase " + phase + ", taken as if from the bridge");
}

FaultInjector::~FaultInjector() { join(); }

void FaultInjector::join() {
  if (flooder_.joinable()) flooder_.join();
}

link::NavSentence FaultInjector::navigation(std::uint64_t k, link::NavSentence nav) const {
  for (const auto& a : attacks_)
    if (a.tick == k && a.kind == AttackKind::kGlitch) nav.x_m += kForgedOffset_m;
  return nav;
}

void FaultInjector::after_tick(std::uint64_t k, const link::NavSentence& true_nav, const std::string& lines,
                               const std::function<void(const std::string&)>& send) {
  sent_lines_.push_back(lines);
  if (sent_lines_.size() > 6) sent_lines_.pop_front();
  for (const auto& a : attacks_) {
    if (a.tick != k) continue;
    const std::string extra =
        attack_lines(a.kind, true_nav, lines, sent_lines_.size() == 6 ? sent_lines_.front() : "", auth_, other_key_);
    if (!extra.empty()) send(extra);
    std::cerr << program_ << ": fault injection: " << to_string(a.kind) << " at tick " << k << std::endl;
  }
  if (flood_ && flood_->tick == k && !flooder_.joinable())
    flooder_ = std::thread([this, spec = *flood_] { run_flood(spec); });
}

// Sends spec.rate_per_s junk datagrams per second for spec.seconds on the vehicle's own socket (UDP
// send is safe beside the main thread's), paced on the monotonic clock; stops by itself.
void FaultInjector::run_flood(FloodSpec spec) {
  using Clock = std::chrono::steady_clock;
  std::cerr << program_ << ": flood: sending " << spec.rate_per_s << " junk datagrams/s for " << spec.seconds
            << " s from tick " << spec.tick << std::endl;
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(spec.seconds));
  std::uint64_t sent = 0, failed = 0;
  std::string err;
  auto next = t0;
  while (!stop_requested()) {
    const auto now = Clock::now();
    if (now >= end) break;
    const auto due = static_cast<std::uint64_t>(spec.rate_per_s * std::chrono::duration<double>(now - t0).count());
    for (; sent < due; ++sent)
      if (!transport_.send(junk_datagram(sent), err)) ++failed;
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cerr << program_ << ": flood: sent " << sent << " datagrams in " << took << " s ("
            << (took > 0 ? sent / took : 0) << " datagrams/s), " << failed << " not sent" << std::endl;
}

}  // namespace auv::emulator
