// Whether a navigation sentence can follow the previous one: the physical limits of the vehicle
// between two ticks (speed, turn rate, rudder slew, position jump). Pure: no I/O, no clock.
#pragma once

#include <optional>
#include <string>

#include "vehicle_protocol.hpp"

namespace auv::link {

// Limits of the link file's plausibility section (defaults: the NPS AUV at 1.5 m/s, with margin).
struct PlausibilityLimits {
  double max_water_speed_mps = 3.0;  // |(u, v)|: twice the NPS AUV's 1.5 m/s through the water
  // The position must follow the vehicle's own reported velocity through the water (dead
  // reckoning) up to this much current: how far the water may carry it off that track.
  double max_current_mps = 2.0;
  // On top of that a navigation fix may move the estimate this much, once: the allowance is spent
  // by what goes past the current and comes back over jump_refill_s. A forger cannot spend it
  // again every tick (a per-tick allowance let states drifting 5 m a tick through).
  double max_position_jump_m = 5.0;
  double jump_refill_s = 60.0;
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

// Over longer gaps than this (a long link_silence_timeout) the heading between the two states is
// not known well enough to dead-reckon: only how far the vehicle can go, (water speed + current) * dt.
constexpr double kDeadReckoningMaxGap_s = 5.0;

// How far `next` lies off where `prev` would have gone in dt_s on the two states' own reported
// headings and velocities through the water (dead reckoning), beyond what the current can explain:
// what a navigation fix must account for [m], 0 when the current explains it all.
double position_jump_m(const NavSentence& prev, const NavSentence& next, double dt_s, const PlausibilityLimits& l);

// The jump allowance available dt_s after it stood at budget_m: refilled at max_position_jump_m per
// jump_refill_s, never above max_position_jump_m.
double refilled_jump_budget_m(double budget_m, double dt_s, const PlausibilityLimits& l);

// Why `next` cannot be the vehicle's state dt_s after `prev`, or nullopt when it can;
// jump_budget_m: the allowance for a navigation fix left (refilled_jump_budget_m). Without a
// previous state (the first tick, or after a lost link) only the rules on `next` alone apply
// (water speed, yaw rate).
std::optional<Implausibility> check_plausibility(const NavSentence* prev, const NavSentence& next, double dt_s,
                                                 const PlausibilityLimits& limits, double jump_budget_m);

}  // namespace auv::link
