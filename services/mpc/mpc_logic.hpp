// The MPC at message level: state and reference of a tick in, that tick's rudder command out.
// Shared by the DDS node and by auv_sim.
#pragma once

#include <cstdint>
#include <string>

#include "auv_msgs/auv_msgs.h"
#include "auv/common/mission_config.hpp"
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

}  // namespace auv::mpc
