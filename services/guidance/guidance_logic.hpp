// Guidance at message level: state and contact of a tick in, that tick's heading reference out.
// Shared by the DDS node and by auv_sim.
#pragma once

#include <cstdint>
#include <string>

#include "auv_msgs/auv_msgs.h"
#include "auv/common/mission_config.hpp"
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

}  // namespace auv::guidance
