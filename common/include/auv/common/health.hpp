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

#include "auv/common/answering.hpp"
#include "auv/common/dds.hpp"
#include "auv/common/node.hpp"
#include "auv/common/note.hpp"

namespace auv {

class Health {
 public:
  using Counters = auv::Counters;

  Health(dds::Participant& participant, std::string source, std::uint32_t vehicle_id, double sample_period_s);
  Health(const Health&) = delete;
  Health& operator=(const Health&) = delete;

  // A fault seen and handled. Printed on stderr and published, both rate-limited per code (at most
  // one every 2 s, with the count so far), so a flood of bad samples floods neither.
  void warn(std::uint64_t seq, const std::string& code, const std::string& text);
  // The mission cannot go on: printed and published (never rate-limited) as the reason the
  // mission ends with outcome aborted.
  void abort(std::uint64_t seq, const std::string& code, const std::string& text);
  // A note of a process's logic, said as a warning or an abort.
  void say(const Note& note) {
    note.abort() ? abort(note.seq, note.code, note.text) : warn(note.seq, note.code, note.text);
  }
  void say(const Notes& notes) {
    for (const Note& n : notes) say(n);
  }
  // When counters go out: kPeriodic when a second has passed since the last time; kNow at once (the
  // mission may be ending); kFinal at once, marked as the flight's last figures (the mission's last
  // tick is handled, or the process stops), which the recorder waits for before metrics.json; all
  // that follow are marked final too.
  using Counting = CountersDue;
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

}  // namespace auv
