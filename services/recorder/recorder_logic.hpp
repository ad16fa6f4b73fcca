// The recorder's own rules around the TickAssembler, pure (time, samples and figures in as
// arguments): how the mission ends (the first reason heard decides), when the progress line and
// metrics.json are due, what the progress line says, and the counters the recorder publishes.
#pragma once

#include <cstdint>
#include <string>

#include "auv/common/mission_config.hpp"
#include "auv/common/note.hpp"
#include "auv_msgs/auv_msgs.h"
#include "mission_log.hpp"
#include "tick_assembler.hpp"

namespace auv::recorder {

// How the mission ends. The first reason decides the outcome; later ones change nothing (after an
// abort, the last tick coming in does not make it a goal reached). Within one step of the loop
// the order is: a stop, an abort event of a process, the assembler's failure, the last tick.
class MissionEnding {
 public:
  bool in_progress() const { return outcome_.outcome == Outcome::kInProgress; }
  bool aborted() const { return outcome_.outcome == Outcome::kAborted; }
  const MissionOutcome& outcome() const { return outcome_; }
  // SIGINT/SIGTERM before the mission's end.
  void stopped();
  // An event of one of the vehicle's processes: an abort ends the mission with its reason.
  void on_event(const msg::MissionEvent& e);
  // After the step's rows: the assembler failed (a tick went back, a stall), or the row marked
  // mission_complete is written and the metrics judge the end (goal, tick limit).
  void after_step(const TickAssembler& assembler, const Metrics& metrics);

 private:
  void finish(Outcome o, const std::string& reason);
  MissionOutcome outcome_;
};

// Something due every period_s (monotonic seconds): due once more than the period has passed since
// it last was, or at once when anyway; each time it is due the period starts again.
class Periodic {
 public:
  Periodic(double period_s, double last_s) : period_s_(period_s), last_s_(last_s) {}
  bool due(double now_s, bool anyway = false) {
    if (!anyway && !(now_s - last_s_ > period_s_)) return false;
    last_s_ = now_s;
    return true;
  }

 private:
  double period_s_, last_s_;
};

// --progress: "\r[mission] tick k/N  x ... m  y ... m  heading error ... deg  rudder ... deg " of
// the last row written, rewritten in place on stderr.
std::string progress_line(const MissionConfig& mission, const TickRecord& last);

// Who may say what on auv/event and auv/counters: a process speaks for itself only. A report is
// taken when its source is the program its writer's participant announced (writer_program); one
// with source auv_recorder only from this recorder (from_self): another recorder of the vehicle
// never ends this one's mission. "" when taken, else why not (for the warning).
std::string report_refused(const std::string& source, const std::string& writer_program, bool from_self);

// The recorder's figures on auv/counters; not_from_this_vehicle: samples its readers dropped.
Counters recorder_counters(const Metrics& metrics, const TickAssembler& assembler, std::uint64_t not_from_this_vehicle);

}  // namespace auv::recorder
