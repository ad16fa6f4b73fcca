// Guidance at message level: state and contact of a tick in, that tick's heading reference out.
// Shared by the DDS node and by auv_sim.
#pragma once

#include <cstdint>
#include <string>

#include "auv_msgs/auv_msgs.h"
#include "auv/common/mission_config.hpp"
#include "guidance_core.hpp"

namespace auv::guidance {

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
  std::uint64_t rejected() const { return rejected_; }

 private:
  MissionConfig mission_;
  Guidance core_;
  std::uint64_t rejected_ = 0;
};

}  // namespace auv::guidance
