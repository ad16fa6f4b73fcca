#include "plausibility.hpp"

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

std::optional<Implausibility> check_plausibility(const NavSentence* prev, const NavSentence& next, double dt_s,
                                                 const PlausibilityLimits& l) {
  const double water_speed = std::hypot(next.u_mps, next.v_mps);
  if (water_speed > l.max_water_speed_mps)
    return because(ImplausibleRule::kWaterSpeed, "speed through the water", water_speed, l.max_water_speed_mps, "m/s");
  if (std::abs(next.r_radps) > l.max_turn_rate_radps)
    return because(ImplausibleRule::kTurnRate, "yaw rate", std::abs(next.r_radps) * kDegPerRad,
                   l.max_turn_rate_radps * kDegPerRad, "deg/s");
  if (!prev) return std::nullopt;
  const double jump = std::hypot(next.x_m - prev->x_m, next.y_m - prev->y_m);
  const double reach = l.max_ground_speed_mps * dt_s + l.max_position_jump_m;
  if (jump > reach) return because(ImplausibleRule::kPositionJump, "position moved", jump, reach, "m");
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
