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
  const PlausibilityLimits l;
  const auto r = check_plausibility(prev, next, dt, l, l.max_position_jump_m);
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
  EXPECT_EQ(position_jump_m(prev, next, kT, PlausibilityLimits{}), 0.0);  // the current explains it all
}

TEST(Plausibility, PositionOffTheDeadReckonedTrackBeyondCurrentAndFix) {
  // Heading north at 1.5 m/s (and 0.05 m/s of sway east): the track runs 0.75 m north, 0.025 m east
  // in a period; 2 m/s of current may carry it 1 m off that, a fix 5 m more.
  const NavSentence prev = at(0, 0);
  EXPECT_FALSE(rule(&prev, at(0.75 + 5.9, 0.025)));
  EXPECT_EQ(rule(&prev, at(0.75 + 6.1, 0.025)), ImplausibleRule::kPositionJump);
  EXPECT_FALSE(rule(&prev, at(0.75, 0.025 - 5.9)));  // sideways as well
  EXPECT_EQ(rule(&prev, at(0.75, 0.025 - 6.1)), ImplausibleRule::kPositionJump);
  // Backwards against the reported speed: 0.75 m behind where it stood is 1.5 m off the track.
  EXPECT_NEAR(position_jump_m(prev, at(-0.75, 0.025), kT, PlausibilityLimits{}), 0.5, 1e-12);
  EXPECT_EQ(rule(&prev, at(0, -500)), ImplausibleRule::kPositionJump);
  EXPECT_FALSE(rule(&prev, at(0, -500), 100.0));  // after 100 s (a silence) it can be there
}

TEST(Plausibility, ATurnIsDeadReckonedAlongItsArc) {
  // 1.5 m/s, turning from north to east at 15 deg/s for 6 s (skipped ticks): the arc ends about
  // (5.7, 5.7) m from where it began, not on the straight line of either heading.
  NavSentence prev = at(0, 0, 0), next = at(0, 0, 90);
  prev.v_mps = next.v_mps = 0;
  const double radius = 1.5 / (15 * kDeg);
  next.x_m = radius;
  next.y_m = radius;
  PlausibilityLimits no_current;
  no_current.max_current_mps = 0.0;
  EXPECT_LT(position_jump_m(prev, next, 6.0, no_current), 0.01);
}

TEST(Plausibility, TheFixAllowanceIsSpentAndRefilled) {
  const PlausibilityLimits l;  // 5 m, back over 60 s
  const NavSentence prev = at(0, 0);
  const NavSentence off = at(0.75 + 1.0 + 4.0, 0.025);  // 4 m past what the current explains
  EXPECT_NEAR(position_jump_m(prev, off, kT, l), 4.0, 1e-9);
  EXPECT_FALSE(check_plausibility(&prev, off, kT, l, 4.01));
  EXPECT_EQ(check_plausibility(&prev, off, kT, l, 3.99)->rule, ImplausibleRule::kPositionJump);
  EXPECT_DOUBLE_EQ(refilled_jump_budget_m(1.0, 30.0, l), 3.5);
  EXPECT_DOUBLE_EQ(refilled_jump_budget_m(1.0, 600.0, l), 5.0);  // never above the full allowance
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
  const auto r = check_plausibility(&prev, at(0, 500), kT, PlausibilityLimits{}, 5.0);
  ASSERT_TRUE(r);
  EXPECT_STREQ(to_string(r->rule), "position_jump");
  EXPECT_NE(r->detail.find("499"), std::string::npos) << r->detail;  // 500 m off the track, 1 m of current
  EXPECT_NE(r->detail.find("allowance left is 5 m"), std::string::npos) << r->detail;
}
