// The MPC at message level: state and reference of a tick in, that tick's rudder command out.
// Shared by the DDS node and by auv_sim.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "auv/common/answering.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/note.hpp"
#include "auv_msgs/auv_msgs.h"
#include "mpc_controller.hpp"

namespace auv::mpc {

class MpcLogic {
 public:
  explicit MpcLogic(const MissionConfig& mission);
  // Why a sample cannot be used, for the log ("" when it can). Counted in rejected().
  std::string why_rejected(const msg::VehicleState& s);
  std::string why_rejected(const msg::HeadingReference& r);
  bool valid(const msg::VehicleState& s) { return why_rejected(s).empty(); }
  bool valid(const msg::HeadingReference& r) { return why_rejected(r).empty(); }
  // Solves the tick; the solve time is measured here (wall clock) and reported in the command.
  msg::RudderCommand step(const msg::VehicleState& s, const msg::HeadingReference& ref);
  // The neutral command with the failsafe flag, for a tick whose inputs did not come.
  msg::RudderCommand failsafe(std::uint64_t seq) const;
  std::uint64_t rejected() const { return rejected_; }

 private:
  MissionConfig mission_;
  MpcController core_;
  std::uint64_t rejected_ = 0;
};

// What auv_mpc does after a step: write the command, say the notes, publish the counters of tick
// seq (periodically, and besides when due says so).
struct MpcStep {
  std::optional<msg::RudderCommand> command;
  Notes notes;
  std::uint64_t seq = 0;
  CountersDue due = CountersDue::kPeriodic;
};

// auv_mpc's answering rules, with time as an argument (monotonic seconds), so that every rule is
// unit-tested and auv_sim answers by them:
//   - a tick is answered when its state and its reference are in (paper Eq. 16 solved once);
//   - a repeated state (the vehicle side asks again) gets the same answer again, never a new solve;
//   - a reference missing for the deadline after the state came: the neutral failsafe command;
//   - no state at all for the deadline mid-mission: the vehicle side is missing (said once per gap),
//     the neutral failsafe for the tick that should have come, once per deadline;
//   - a state behind the tick answered (another flight of this vehicle) is not answered;
//   - joining mid-flight with a warm start or the offset-free estimate is said: they start afresh.
// The node checks who wrote a sample (AdmittedReader) before it comes here.
class MpcAnswering {
 public:
  MpcAnswering(const MissionConfig& mission, double deadline_s, double now_s);
  void take_state(const msg::VehicleState& s, double now_s, Notes& notes);
  void take_ref(const msg::HeadingReference& r, Notes& notes);
  // After the samples of a step (and on the watchdog's period): what to write.
  MpcStep answer(double now_s);
  // When answer() would next act with no new sample (monotonic seconds; +inf: never): a watchdog's
  // deadline, so the node sleeps until then instead of polling.
  double next_event_s() const;
  Counters counters() const;
  std::uint64_t tick() const { return state_ ? state_->seq() : 0; }  // of the last state taken
  std::string summary() const;  // "stopped after tick 12, 0 failsafe commands, 0 rejected samples"

 private:
  MissionConfig mission_;
  MpcLogic logic_;
  double deadline_s_;
  std::optional<msg::VehicleState> state_;
  std::optional<msg::HeadingReference> ref_;
  std::optional<msg::RudderCommand> answered_;
  bool fresh_state_ = false;  // a state sample came since the last answer()
  double last_progress_s_, last_state_s_, last_missing_failsafe_s_;
  bool vehicle_missing_ = false;
  std::uint64_t failsafes_ = 0, vehicle_missing_events_ = 0;
  StateWentBack went_back_;
};

}  // namespace auv::mpc
