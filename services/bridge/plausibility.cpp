#include "plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace auv::link {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

double wrapped(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

Implausibility because(ImplausibleRule rule, const char* what, double value, double limit, const char* unit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %.3g %s, the limit is %.3g %s", what, value, unit, limit, unit);
  return {rule, buf};
}

}  // namespace

const char* to_string(ImplausibleRule r) {
  switch (r) {
    case ImplausibleRule::kWaterSpeed:
      return "water_speed";
    case ImplausibleRule::kTurnRate:
      return "turn_rate";
    case ImplausibleRule::kHeadingChange:
      return "heading_change";
    case ImplausibleRule::kPositionJump:
      return "position_jump";
    case ImplausibleRule::kRudderRate:
      return "rudder_rate";
  }
  return "unknown_rule";
}

double position_jump_m(const NavSentence& prev, const NavSentence& next, double dt_s, const PlausibilityLimits& l) {
  // Dead reckoning from prev to next: heading and velocity through the water interpolated linearly
  // between the two states (the shorter way round), integrated by the midpoint rule in steps of at
  // most 50 ms. Over a period or a few skipped ticks the NPS AUV's heading rate changes little, so
  // what is left is the current, and the navigation's own error.
  if (dt_s > kDeadReckoningMaxGap_s)
    return std::max(
        0.0, std::hypot(next.x_m - prev.x_m, next.y_m - prev.y_m) - (l.max_water_speed_mps + l.max_current_mps) * dt_s);
  const double turn = wrapped(next.psi_rad - prev.psi_rad);
  const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / 0.05)));
  double north = 0, east = 0;
  for (int i = 0; i < steps; ++i) {
    const double s = (i + 0.5) / steps;
    const double psi = prev.psi_rad + s * turn;
    const double u = prev.u_mps + s * (next.u_mps - prev.u_mps);
    const double v = prev.v_mps + s * (next.v_mps - prev.v_mps);
    // x north, y east, heading clockwise from north.
    north += (u * std::cos(psi) - v * std::sin(psi)) * dt_s / steps;
    east += (u * std::sin(psi) + v * std::cos(psi)) * dt_s / steps;
  }
  const double off_track = std::hypot(next.x_m - prev.x_m - north, next.y_m - prev.y_m - east);
  return std::max(0.0, off_track - l.max_current_mps * dt_s);
}

double refilled_jump_budget_m(double budget_m, double dt_s, const PlausibilityLimits& l) {
  const double refill = l.jump_refill_s > 0 ? l.max_position_jump_m * dt_s / l.jump_refill_s : l.max_position_jump_m;
  return std::min(l.max_position_jump_m, budget_m + refill);
}

std::optional<Implausibility> check_plausibility(const NavSentence* prev, const NavSentence& next, double dt_s,
                                                 const PlausibilityLimits& l, double jump_budget_m) {
  const double water_speed = std::hypot(next.u_mps, next.v_mps);
  if (water_speed > l.max_water_speed_mps)
    return because(ImplausibleRule::kWaterSpeed, "speed through the water", water_speed, l.max_water_speed_mps, "m/s");
  if (std::abs(next.r_radps) > l.max_turn_rate_radps)
    return because(ImplausibleRule::kTurnRate, "yaw rate", std::abs(next.r_radps) * kDegPerRad,
                   l.max_turn_rate_radps * kDegPerRad, "deg/s");
  if (!prev) return std::nullopt;
  const double jump = position_jump_m(*prev, next, dt_s, l);
  if (jump > jump_budget_m) {
    // The detail says how far past the current, and what was left of the fix allowance.
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "position %.3g m %s (%.3g m/s of current taken off), the fix allowance left is %.3g m", jump,
                  dt_s > kDeadReckoningMaxGap_s ? "beyond reach" : "off the dead-reckoned track", l.max_current_mps,
                  jump_budget_m);
    return Implausibility{ImplausibleRule::kPositionJump, buf};
  }
  const double turn = std::abs(wrapped(next.psi_rad - prev->psi_rad));
  if (turn > l.max_turn_rate_radps * dt_s)
    return because(ImplausibleRule::kHeadingChange, "heading changed", turn * kDegPerRad,
                   l.max_turn_rate_radps * dt_s * kDegPerRad, "deg");
  const double slew = std::abs(next.rudder_rad - prev->rudder_rad);
  if (slew > l.max_rudder_rate_radps * dt_s)
    return because(ImplausibleRule::kRudderRate, "rudder moved", slew * kDegPerRad,
                   l.max_rudder_rate_radps * dt_s * kDegPerRad, "deg");
  return std::nullopt;
}

}  // namespace auv::link
