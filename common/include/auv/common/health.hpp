// What a process tells the mission log besides its topics: events on auv/event (the warnings it
// prints, and above all why it ends a mission early) and its counters on auv/counters. auv_recorder
// writes the events to events.csv and both into metrics.json, so a fault seen by any process shows
// in the results, not only in that process's own log.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auv/common/dds.hpp"
#include "auv/common/node.hpp"

namespace auv {

class Health {
 public:
  using Counters = std::vector<std::pair<std::string, std::uint64_t>>;

  Health(dds::Participant& participant, std::string source, std::uint32_t vehicle_id, double sample_period_s);
  Health(const Health&) = delete;
  Health& operator=(const Health&) = delete;

  // A fault seen and handled. Printed on stderr and published, both rate-limited per code (at most
  // one every 2 s, with the count so far), so a flood of bad samples floods neither.
  void warn(std::uint64_t seq, const std::string& code, const std::string& text);
  // The mission cannot go on: printed and published (never rate-limited) as the reason the
  // mission ends with outcome aborted.
  void abort(std::uint64_t seq, const std::string& code, const std::string& text);
  // When counters go out: kPeriodic when a second has passed since the last time; kNow at once (the
  // mission may be ending); kFinal at once, marked as the flight's last figures (the mission's last
  // tick is handled, or the process stops), which the recorder waits for before metrics.json; all
  // that follow are marked final too.
  enum class Counting { kPeriodic, kNow, kFinal };
  void publish_counters(std::uint64_t seq, const Counters& counters, Counting when = Counting::kPeriodic);
  // Waits, at most timeout, until every matched reader has acknowledged what was published, so
  // that an abort reason or the last counters are not lost when the process exits right after.
  void flush(std::chrono::milliseconds timeout);

  const std::string& source() const { return source_; }

 private:
  void publish_event(std::uint64_t seq, std::uint32_t severity, const std::string& code, const std::string& text);

  std::string source_;
  std::uint32_t vehicle_id_;
  double period_s_;
  std::mutex mutex_;
  RateLimitedLog log_;
  dds::Writer<msg::MissionEvent> events_;
  dds::Writer<msg::ProcessCounters> counters_;
  std::chrono::steady_clock::time_point last_counters_{};
  bool final_sent_ = false;  // every counters sample after the first final one is marked final
};

// A state sample behind the tick already answered belongs to a second flight of this vehicle (a
// vehicle side flying from tick 0 again): guidance and the MPC do not answer it, count it, and say
// so once.
class StateWentBack {
 public:
  // True (counted, the first one said) when state_seq lies behind the tick answered.
  bool check(Health& health, std::uint64_t state_seq, std::optional<std::uint64_t> answered_seq);
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t count_ = 0;
};

}  // namespace auv
