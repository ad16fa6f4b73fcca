// Whether a navigation sentence can follow the previous one: the physical limits of the vehicle
// between two ticks (speed, turn rate, rudder slew, position jump). Pure: no I/O, no clock.
#pragma once

#include <optional>
#include <string>

#include "vehicle_protocol.hpp"

namespace auv::link {

// Limits of the link file's plausibility section (defaults: the NPS AUV at 1.5 m/s, with margin).
struct PlausibilityLimits {
  double max_water_speed_mps = 3.0;   // |(u, v)|: twice the NPS AUV's 1.5 m/s through the water
  double max_ground_speed_mps = 5.0;  // position change over time: water speed plus 2 m/s of current
  double max_position_jump_m = 5.0;   // added to that: a navigation fix may move the estimate this much
  double max_turn_rate_radps =
      0.2617993877991494;  // 15 deg/s, |r| and heading change (the NPS AUV: 7.2 deg/s at full rudder)
  double max_rudder_rate_radps = 0.5235987755982988;  // 30 deg/s, actual rudder change (the canards slew 20 deg/s)
};

enum class ImplausibleRule { kWaterSpeed, kTurnRate, kHeadingChange, kPositionJump, kRudderRate };
const char* to_string(ImplausibleRule r);  // snake_case, as in the log

struct Implausibility {
  ImplausibleRule rule;
  std::string detail;  // the value and its limit, for the log
};

// Why `next` cannot be the vehicle's state dt_s after `prev`, or nullopt when it can. Without a
// previous state (the first tick, or after a lost link) only the rules on `next` alone apply
// (water speed, yaw rate).
std::optional<Implausibility> check_plausibility(const NavSentence* prev, const NavSentence& next, double dt_s,
                                                 const PlausibilityLimits& limits);

}  // namespace auv::link
