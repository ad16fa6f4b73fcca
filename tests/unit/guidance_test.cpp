// The guidance core: LOS geometry, pure pursuit with the bias, waypoints and the acceptance circle.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "guidance_core.hpp"

using namespace auv;
using namespace auv::guidance;

TEST(LosAngle, AllFourQuadrants) {
  EXPECT_NEAR(los_angle(1, 1, 9), kPi / 4, 1e-12);
  EXPECT_NEAR(los_angle(-1, 1, 9), 3 * kPi / 4, 1e-12);
  EXPECT_NEAR(los_angle(-1, -1, 9), -3 * kPi / 4, 1e-12);
  EXPECT_NEAR(los_angle(1, -1, 9), -kPi / 4, 1e-12);
  EXPECT_NEAR(los_angle(0, 5, 9), kPi / 2, 1e-12);
  EXPECT_NEAR(los_angle(-5, 0, 9), kPi, 1e-12);
}

TEST(LosAngle, ZeroRangeGivesTheFallback) {
  EXPECT_DOUBLE_EQ(los_angle(0, 0, 0.3), 0.3);
  EXPECT_DOUBLE_EQ(los_angle(1e-12, -1e-12, -0.7), -0.7);
}

TEST(CrossTrack, PositiveToStarboardOfTheLeg) {
  // Leg northwards along x: a point east (+y) is to starboard.
  EXPECT_NEAR(cross_track_error(0, 0, 100, 0, 50, 3), 3.0, 1e-12);
  EXPECT_NEAR(cross_track_error(0, 0, 100, 0, 50, -3), -3.0, 1e-12);
  // Leg eastwards along y: starboard is south (-x).
  EXPECT_NEAR(cross_track_error(0, 0, 0, 100, -4, 50), 4.0, 1e-12);
}

namespace {
GuidanceParams pursuit_params() {
  GuidanceParams p;
  p.law = GuidanceLaw::kPurePursuit;
  p.navigation_constant = 1.0;
  p.bias_m = 10.0;
  p.bias_after_samples = 40;
  return p;
}
GuidanceInput at(std::uint64_t seq, double x, double y, double tx, double ty) {
  GuidanceInput in;
  in.seq = seq;
  in.x = x;
  in.y = y;
  in.target_valid = true;
  in.target_x = tx;
  in.target_y = ty;
  return in;
}
}  // namespace

TEST(PurePursuit, AimsAtTheTargetBeforeTheBias) {
  Guidance g(pursuit_params(), 300, 0.5);
  const GuidanceOutput out = g.step(at(0, 0, 200, 0, 10));  // the target lies due west (-y)
  EXPECT_EQ(out.mode, Mode::kPursuit);
  EXPECT_NEAR(out.psi_ref, -kPi / 2, 1e-12);
  EXPECT_NEAR(out.los_angle, -kPi / 2, 1e-12);
}

TEST(PurePursuit, BiasStartsAtSample40AndShiftsTheAimPoint) {
  Guidance g(pursuit_params(), 300, 0.5);
  for (std::uint64_t k = 0; k < 40; ++k) EXPECT_EQ(g.step(at(k, 0, 20, 10, 10)).mode, Mode::kPursuit);
  const GuidanceOutput out = g.step(at(40, 0, 20, 10, 10));
  EXPECT_EQ(out.mode, Mode::kPursuitBiased);
  // With the bias the aim point is (10, 20): straight ahead, and the vehicle is on the offset line.
  EXPECT_NEAR(out.psi_ref, 0.0, 1e-12);
  EXPECT_NEAR(out.cross_track, 0.0, 1e-12);
}

TEST(PurePursuit, NavigationConstantScalesTheLosAngle) {
  GuidanceParams p = pursuit_params();
  p.navigation_constant = 0.5;
  Guidance g(p, 300, 0.5);
  EXPECT_NEAR(g.step(at(0, 0, 0, 10, 10)).psi_ref, kPi / 8, 1e-12);
}

TEST(PurePursuit, HoldsTheHeadingWithoutContact) {
  Guidance g(pursuit_params(), 300, 0.5);
  const double first = g.step(at(0, 0, 0, 10, 10)).psi_ref;
  GuidanceInput lost = at(1, 5, 5, 0, 0);
  lost.target_valid = false;
  const GuidanceOutput out = g.step(lost);
  EXPECT_EQ(out.mode, Mode::kHold);
  EXPECT_DOUBLE_EQ(out.psi_ref, first);
}

TEST(PurePursuit, ZeroRangeHoldsTheLastReference) {
  Guidance g(pursuit_params(), 300, 0.5);
  const double first = g.step(at(0, 0, 0, 10, -10)).psi_ref;
  EXPECT_DOUBLE_EQ(g.step(at(1, 10, -10, 10, -10)).psi_ref, first);
}

TEST(Guidance, MissionCompleteOnTheLastSample) {
  Guidance g(pursuit_params(), 3, 0.5);
  EXPECT_FALSE(g.step(at(0, 0, 0, 10, 10)).mission_complete);
  EXPECT_FALSE(g.step(at(1, 0, 0, 10, 10)).mission_complete);
  EXPECT_TRUE(g.step(at(2, 0, 0, 10, 10)).mission_complete);
}

namespace {
GuidanceParams waypoint_params() {
  GuidanceParams p;
  p.law = GuidanceLaw::kWaypoints;
  p.waypoints = {{0, 0}, {100, 0}, {100, 100}};
  p.acceptance_radius_m = 10;
  return p;
}
GuidanceInput pos(std::uint64_t seq, double x, double y) {
  GuidanceInput in;
  in.seq = seq;
  in.x = x;
  in.y = y;
  return in;
}
}  // namespace

TEST(Waypoints, AcceptsInsideTheCircleAndSteersToTheNext) {
  Guidance g(waypoint_params(), 1000, 0.5);
  GuidanceOutput out = g.step(pos(0, 0, 0));  // on waypoint 0: accepted at once
  EXPECT_EQ(out.accepted_waypoint, 0);
  EXPECT_EQ(out.waypoint_index, 1);
  EXPECT_EQ(out.waypoints_reached, 1);
  EXPECT_NEAR(out.psi_ref, 0.0, 1e-12);
  out = g.step(pos(1, 89, 2));  // 11 m short: not yet
  EXPECT_EQ(out.waypoint_index, 1);
  EXPECT_NEAR(out.cross_track, 2.0, 1e-12);
  out = g.step(pos(2, 91, 2));  // 9.2 m: inside the 10 m circle
  EXPECT_EQ(out.accepted_waypoint, 1);
  EXPECT_NEAR(out.accepted_distance, std::hypot(9, 2), 1e-12);
  EXPECT_EQ(out.waypoint_index, 2);
  EXPECT_NEAR(out.psi_ref, std::atan2(98, 9), 1e-12);
  EXPECT_FALSE(out.mission_complete);
}

TEST(Waypoints, MissionCompleteAfterTheLastWaypoint) {
  Guidance g(waypoint_params(), 1000, 0.5);
  g.step(pos(0, 0, 0));
  g.step(pos(1, 100, 0));
  const GuidanceOutput out = g.step(pos(2, 100, 95));
  EXPECT_TRUE(out.mission_complete);
  EXPECT_EQ(out.waypoints_reached, 3);
  EXPECT_TRUE(g.step(pos(3, 100, 95)).mission_complete);  // stays complete
}

TEST(Waypoints, SeveralWaypointsInsideOneCircleAreAllAccepted) {
  GuidanceParams p = waypoint_params();
  p.waypoints = {{0, 0}, {3, 0}, {6, 0}, {200, 0}};
  Guidance g(p, 1000, 0.5);
  const GuidanceOutput out = g.step(pos(0, 0, 0));
  EXPECT_EQ(out.waypoints_reached, 3);
  EXPECT_EQ(out.waypoint_index, 3);
}
