// Guidance at message level: state and contact of a tick in, that tick's heading reference out.
// Shared by the DDS node and by auv_sim.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "auv/common/answering.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/note.hpp"
#include "auv_msgs/auv_msgs.h"
#include "guidance_core.hpp"

namespace auv::guidance {

// What guidance has to say of a tick, beyond its reference: nothing, a warning, or the end of the
// mission; code names the cause (an auv/event code: echo_lost, waypoint_unreachable).
struct Verdict {
  enum class Kind { kNone, kWarning, kAbort };
  Kind kind = Kind::kNone;
  std::string code;
  std::string text;  // for a person: how long, since when, where the vehicle is and what it does
};

// What the sonar cannot see is said: no valid contact for longer than echo_lost_warn_s is a
// warning (once per loss), for longer than echo_lost_abort_s the end of the mission (aborted).
// A loss counts from the last valid echo, or, when there has been none, from the first tick seen.
// Pure: the tick, its contact and where the vehicle is come in, the verdict goes out.
class EchoLostWatch {
 public:
  EchoLostWatch(double warn_s, double abort_s, double period_s);
  Verdict update(std::uint64_t seq, const msg::TargetContact& c, double vehicle_x, double vehicle_y);

 private:
  std::string describe(std::uint64_t seq, std::uint64_t lost_ticks, double vehicle_x, double vehicle_y) const;
  double period_s_;
  std::uint64_t warn_after_ticks_, abort_after_ticks_;  // a loss of more ticks than these
  bool seen_any_tick_ = false, seen_echo_ = false, warned_ = false, aborted_ = false;
  std::uint64_t first_seq_ = 0, last_echo_seq_ = 0;
  double last_echo_x_ = 0, last_echo_y_ = 0;
};

// A waypoint the current makes unreachable is said: a warning when guidance first finds the leg
// unreachable (it then holds the heading into the current), the end of the mission (aborted) when
// it stays so for longer than abort_s. A leg made good again ends the episode; the next is said anew.
class UnreachableLegWatch {
 public:
  UnreachableLegWatch(double abort_s, double period_s, double speed_through_water_mps);
  Verdict update(std::uint64_t seq, const GuidanceOutput& out, const Waypoint& target, double vehicle_x,
                 double vehicle_y);

 private:
  std::string describe(const GuidanceOutput& out, const Waypoint& target, double vehicle_x, double vehicle_y,
                       std::uint64_t seq) const;
  double period_s_, speed_;
  std::uint64_t abort_after_ticks_;
  bool in_episode_ = false, aborted_ = false;
  std::uint64_t since_ = 0;
};

class GuidanceLogic {
 public:
  explicit GuidanceLogic(const MissionConfig& mission);
  // Whether this law needs the target contact to answer a tick.
  bool needs_contact() const { return mission_.guidance.law != GuidanceLaw::kWaypoints; }
  // Why a sample cannot be used, for the log ("" when it can): another vehicle's, flagged
  // implausible by the vehicle side, or not finite. Counted in rejected().
  std::string why_rejected(const msg::VehicleState& s);
  std::string why_rejected(const msg::TargetContact& c);
  bool valid(const msg::VehicleState& s) { return why_rejected(s).empty(); }
  bool valid(const msg::TargetContact& c) { return why_rejected(c).empty(); }
  // contact may be null when the law does not need it.
  msg::HeadingReference step(const msg::VehicleState& s, const msg::TargetContact* c);
  // What the last step said (EchoLostWatch, UnreachableLegWatch): the node publishes a warning as
  // an event, and on an abort publishes it and ends the mission without answering that tick.
  const Verdict& verdict() const { return verdict_; }
  std::uint64_t rejected() const { return rejected_; }

 private:
  MissionConfig mission_;
  Guidance core_;
  EchoLostWatch echo_watch_;
  UnreachableLegWatch leg_watch_;
  Verdict verdict_;
  std::uint64_t rejected_ = 0;
};

// What auv_guidance does after a step: write the reference, say the notes (an abort among them
// ends the mission: nothing more is answered), publish the counters of tick seq.
struct GuidanceStep {
  std::optional<msg::HeadingReference> ref;
  Notes notes;
  std::uint64_t seq = 0;
  CountersDue due = CountersDue::kPeriodic;
  bool abort = false;
};

// auv_guidance's answering rules, with time as an argument (monotonic seconds), so that every
// rule is unit-tested and auv_sim answers by them:
//   - a tick is answered when its state is in, and its contact when the law needs one;
//   - a repeated state (the vehicle side asks again) gets the same reference again;
//   - what the sonar and the current do (Verdict) is said; an abort verdict answers nothing more;
//   - no state at all for the deadline mid-mission: the vehicle side is missing (said once per gap);
//   - a state behind the tick answered (another flight of this vehicle) is not answered;
//   - joining a flight mid-way: waypoint following cannot go on honestly (which waypoints were
//     reached died with the process): the mission ends; the pursuit laws and the cable say so.
// The node checks who wrote a sample (AdmittedReader) before it comes here.
class GuidanceAnswering {
 public:
  GuidanceAnswering(const MissionConfig& mission, double deadline_s, double now_s);
  void take_state(const msg::VehicleState& s, double now_s, Notes& notes);
  void take_contact(const msg::TargetContact& c, Notes& notes);
  GuidanceStep answer(double now_s);
  // When answer() would next act with no new sample (monotonic seconds; +inf: never): the missing
  // vehicle's deadline, so the node sleeps until then instead of polling.
  double next_event_s() const;
  bool ended() const { return ended_; }  // an abort was said: nothing more is answered
  Counters counters() const;
  std::uint64_t tick() const { return answered_ ? answered_->seq() : 0; }  // of the last answer
  std::string summary() const;  // "stopped after tick 12, 0 rejected samples"

 private:
  MissionConfig mission_;
  GuidanceLogic logic_;
  double deadline_s_;
  std::optional<msg::VehicleState> state_;
  std::optional<msg::TargetContact> contact_;
  std::optional<msg::HeadingReference> answered_;
  bool fresh_state_ = false;
  double last_state_s_;
  bool vehicle_missing_ = false, ended_ = false;
  std::optional<Note> end_;  // the abort said by take_state, for the next answer()
  std::uint64_t vehicle_missing_events_ = 0;
  StateWentBack went_back_;
};

}  // namespace auv::guidance
