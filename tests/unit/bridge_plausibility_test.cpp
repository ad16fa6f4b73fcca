// The plausibility rules of auv_bridge, one by one: what the vehicle cannot reach in one period.
#include <gtest/gtest.h>

#include <cmath>

#include "plausibility.hpp"

using namespace auv::link;

namespace {

constexpr double kT = 0.5;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

NavSentence at(double x, double y, double psi_deg = 0.0) {
  NavSentence n;
  n.x_m = x;
  n.y_m = y;
  n.psi_rad = psi_deg * kDeg;
  n.u_mps = 1.5;
  n.v_mps = 0.05;
  n.r_radps = 0.01;
  n.rudder_rad = 0.0;
  return n;
}

std::optional<ImplausibleRule> rule(const NavSentence* prev, const NavSentence& next, double dt = kT) {
  const auto r = check_plausibility(prev, next, dt, PlausibilityLimits{});
  if (r) return r->rule;
  return std::nullopt;
}

}  // namespace

TEST(Plausibility, TheShippedMissionsMovesPass) {
  // The largest moves per tick of the shipped missions (auv_sim, every tick): 1.28 m (1 m/s of
  // current), 3.6 deg of heading, 10 deg of rudder (its slew limit), 7.2 deg/s of yaw rate.
  const NavSentence prev = at(0, 0, 10);
  NavSentence next = at(1.28, 0.0, 13.6);
  next.rudder_rad = 10 * kDeg;
  next.r_radps = 7.2 * kDeg;
  EXPECT_FALSE(rule(&prev, next));
  EXPECT_FALSE(rule(nullptr, next));
}

TEST(Plausibility, PositionJumpBeyondGroundSpeedAndFixCorrection) {
  const NavSentence prev = at(0, 0);
  EXPECT_FALSE(rule(&prev, at(7.4, 0)));  // 5 m/s * 0.5 s + 5 m
  EXPECT_EQ(rule(&prev, at(7.6, 0)), ImplausibleRule::kPositionJump);
  EXPECT_EQ(rule(&prev, at(0, -500)), ImplausibleRule::kPositionJump);
  EXPECT_FALSE(rule(&prev, at(0, -500), 100.0));  // after 100 s (a silence) it can be there
}

TEST(Plausibility, HeadingChangeBeyondTheTurnRateAcrossPlusMinusPi) {
  const NavSentence prev = at(0, 0, 179);
  EXPECT_FALSE(rule(&prev, at(0, 0, -175)));                                // 6 deg across +-180
  EXPECT_EQ(rule(&prev, at(0, 0, -170)), ImplausibleRule::kHeadingChange);  // 11 deg > 15 deg/s * 0.5 s
  EXPECT_EQ(rule(&prev, at(0, 0, 0)), ImplausibleRule::kHeadingChange);
}

TEST(Plausibility, YawRateAndWaterSpeedApplyEvenWithoutAPreviousState) {
  NavSentence n = at(0, 0);
  n.r_radps = 16 * kDeg;
  EXPECT_EQ(rule(nullptr, n), ImplausibleRule::kTurnRate);
  n.r_radps = -16 * kDeg;
  EXPECT_EQ(rule(nullptr, n), ImplausibleRule::kTurnRate);
  n = at(0, 0);
  n.u_mps = 2.9;
  n.v_mps = 0.8;  // |(u, v)| = 3.008 m/s
  EXPECT_EQ(rule(nullptr, n), ImplausibleRule::kWaterSpeed);
}

TEST(Plausibility, RudderFasterThanItsSlew) {
  const NavSentence prev = at(0, 0);
  NavSentence next = at(0.75, 0);
  next.rudder_rad = 14 * kDeg;  // 30 deg/s * 0.5 s = 15 deg
  EXPECT_FALSE(rule(&prev, next));
  next.rudder_rad = -16 * kDeg;
  EXPECT_EQ(rule(&prev, next), ImplausibleRule::kRudderRate);
}

TEST(Plausibility, DetailNamesTheValueAndTheLimit) {
  const NavSentence prev = at(0, 0);
  const auto r = check_plausibility(&prev, at(0, 500), kT, PlausibilityLimits{});
  ASSERT_TRUE(r);
  EXPECT_STREQ(to_string(r->rule), "position_jump");
  EXPECT_NE(r->detail.find("500"), std::string::npos) << r->detail;
  EXPECT_NE(r->detail.find("7.5"), std::string::npos) << r->detail;
}
