// The plant at message level: what auv_plant publishes each tick and what it does with the rudder
// command it gets back. Shared by the DDS node and by auv_sim so that both fly identical missions.
#pragma once

#include <cstdint>

#include "auv_msgs/auv_msgs.h"
#include "auv/common/mission_config.hpp"
#include "plant_core.hpp"

namespace auv::plant {

class PlantLogic {
 public:
  // rudder_deadline_s: how long a rudder command may be held when the next is missing (QoS deadline).
  PlantLogic(const MissionConfig& mission, double rudder_deadline_s);

  std::uint64_t seq() const { return seq_; }
  // This tick's measured state and sonar contact.
  msg::VehicleState state() const;
  msg::TargetContact contact();
  // True when the command answers this tick: same vehicle and seq, finite, |delta| <= 90 deg.
  // Bad values are counted in rejected() and never applied. In lockstep a failsafe command (the
  // MPC's watchdog fired on the wall clock) is not an answer: the tick waits for the real one, so
  // a slow start-up can never change the trajectory. In realtime it counts as a missing command.
  bool accept(const msg::RudderCommand& cmd);
  // Applies this tick's command (nullptr: none arrived in time) over one period: seq advances.
  void advance(const msg::RudderCommand* cmd);

  const VehicleSimulator& simulator() const { return sim_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t failsafe_ticks() const { return failsafe_.failsafe_ticks(); }

 private:
  MissionConfig mission_;
  VehicleSimulator sim_;
  TargetModel target_;
  MeasurementNoise noise_;
  RudderFailsafe failsafe_;
  std::uint64_t seq_ = 0;
  std::uint32_t status_ = 0;
  std::uint64_t rejected_ = 0;
  Measurement measured_{};
};

}  // namespace auv::plant
