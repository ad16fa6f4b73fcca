// Guidance's estimate of the sea current (track over the ground minus the speed through the
// water), the heading that makes a course good in it, waypoint legs flown with it, and a leg the
// current makes unreachable: said, held into the current, then the mission aborted.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/random.hpp"
#include "current_estimate.hpp"
#include "guidance_core.hpp"
#include "guidance_logic.hpp"

using namespace auv;
using namespace auv::guidance;

namespace {

// A vehicle at 1.5 m/s through the water, sway 0.1 m/s, weaving +/-30 deg, in a current; its
// navigated position drifts with 0.5 m of slow noise, its heading has 0.2 deg of white noise.
CurrentEstimate estimate_after(double seconds, double cn, double ce, std::uint64_t seed) {
  const double T = 0.5, u = 1.5, v = 0.1;
  CurrentEstimate e(30.0, T);
  Random rng(seed);
  double x = 0, y = 0, drift_x = 0, drift_y = 0;
  const int ticks = static_cast<int>(seconds / T);
  for (int k = 0; k <= ticks; ++k) {
    const double psi = deg2rad(30.0) * std::sin(0.05 * k * T);
    const double a = std::exp(-T / 300.0), b = 0.5 * std::sqrt(1 - a * a);
    drift_x = a * drift_x + b * rng.normal();
    drift_y = a * drift_y + b * rng.normal();
    e.update(static_cast<std::uint64_t>(k), x + drift_x, y + drift_y, psi + deg2rad(0.2) * rng.normal(), u, v);
    // Exact over the period for this slow weave to well under a centimetre per second.
    const double psi_next = deg2rad(30.0) * std::sin(0.05 * (k + 1) * T), pm = 0.5 * (psi + psi_next);
    x += (u * std::cos(pm) - v * std::sin(pm) + cn) * T;
    y += (u * std::sin(pm) + v * std::cos(pm) + ce) * T;
  }
  return e;
}

}  // namespace

TEST(CurrentEstimate, FindsTheCurrentWithinAFewCentimetresPerSecond) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CurrentEstimate e = estimate_after(120.0, 0.3, -0.8, seed);
    ASSERT_TRUE(e.settled());
    EXPECT_NEAR(e.north(), 0.3, 0.03) << seed;
    EXPECT_NEAR(e.east(), -0.8, 0.03) << seed;
  }
  const CurrentEstimate calm = estimate_after(120.0, 0, 0, 3);
  EXPECT_LT(calm.speed(), 0.03);
}

TEST(CurrentEstimate, UsableAfterTenSecondsSettledAfterOneTimeConstant) {
  EXPECT_FALSE(estimate_after(9.0, 1, 0, 1).usable());
  const CurrentEstimate early = estimate_after(10.5, 1, 0, 1);
  EXPECT_TRUE(early.usable());
  EXPECT_FALSE(early.settled());
  // The running-mean start has no zero to forget: already near the current after 10 s.
  EXPECT_NEAR(early.north(), 1.0, 0.1);
  EXPECT_TRUE(estimate_after(30.5, 1, 0, 1).settled());
}

TEST(CurrentEstimate, AGapInTheTicksRestartsTheDifferenceNotTheEstimate) {
  CurrentEstimate e(30.0, 0.5);
  for (std::uint64_t k = 0; k < 100; ++k) e.update(k, 0.5 * 0.5 * static_cast<double>(k), 0, 0, 0, 0);  // 0.5 m/s north
  const double before = e.north();
  EXPECT_NEAR(before, 0.5, 1e-9);
  e.update(150, 1000, 1000, 0, 0, 0);  // 50 ticks lost, and a jump: not a velocity
  EXPECT_DOUBLE_EQ(e.north(), before);
  EXPECT_DOUBLE_EQ(e.east(), 0.0);
}

TEST(SolveCourse, TheHeadingCancelsTheCurrentAcrossTheCourse) {
  // Course north, 1 m/s current towards the east, 1.5 m/s through the water: head
  // asin(1 / 1.5) = 41.8 deg to port, make good 1.5 cos(41.8 deg) = 1.118 m/s.
  const CourseSolution s = solve_course(0.0, 1.5, 0.0, 1.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.heading, -std::asin(1.0 / 1.5), 1e-12);
  EXPECT_NEAR(s.speed_made_good, std::sqrt(1.5 * 1.5 - 1.0), 1e-12);
  EXPECT_NEAR(s.cross, 1.0, 1e-12);
  // The ground velocity of that heading is along the course.
  EXPECT_NEAR(1.5 * std::sin(s.heading) + 1.0, 0.0, 1e-12);
  // Across faster than the vehicle: not feasible. Against it faster along: not feasible either.
  EXPECT_FALSE(solve_course(0.0, 1.5, 0.0, 1.6).feasible);
  EXPECT_FALSE(solve_course(0.0, 1.5, -1.6, 0.0).feasible);
  EXPECT_TRUE(solve_course(0.0, 1.5, -1.4, 0.0).feasible);
}

namespace {

GuidanceParams leg_north(double min_speed_made_good = 0.1) {
  GuidanceParams p;
  p.law = GuidanceLaw::kWaypoints;
  p.waypoints = {{0, 0}, {2000, 0}};
  p.acceptance_radius_m = 10.6;
  p.steering = Steering::kLos;
  p.lookahead_m = 20;
  p.current.enabled = true;
  p.current.filter_s = 30;
  p.current.compensate = true;
  p.current.min_speed_made_good_mps = min_speed_made_good;
  p.current.unreachable_abort_s = 60;
  p.speed_through_water_mps = 1.5;
  return p;
}

struct LegFlight {
  double final_cross_track = 0, max_late_cross_track = 0;
  double x = 0, y = 0;
  bool unreachable_seen = false;
  std::uint64_t unreachable_at = 0;
  GuidanceOutput last;
};

// Point-mass vehicle at 1.5 m/s through the water turning at most 6 deg/s towards psi_ref, in a
// current (cn, ce), guidance on the north leg.
LegFlight fly_leg(const GuidanceParams& p, double cn, double ce, int ticks) {
  const double T = 0.5, U = 1.5, max_turn = deg2rad(6.0) * T;
  Guidance g(p, static_cast<std::uint64_t>(ticks) + 1, T);
  double x = 0, y = 0, psi = 0;
  LegFlight f;
  for (int k = 0; k < ticks; ++k) {
    GuidanceInput in;
    in.seq = static_cast<std::uint64_t>(k);
    in.x = x, in.y = y, in.psi = psi, in.u = U, in.v = 0;
    f.last = g.step(in);
    if (f.last.leg_unreachable && !f.unreachable_seen) f.unreachable_seen = true, f.unreachable_at = in.seq;
    if (k > ticks / 2) f.max_late_cross_track = std::max(f.max_late_cross_track, std::abs(f.last.cross_track));
    const double turn = std::clamp(angle_diff(f.last.psi_ref, psi), -max_turn, max_turn);
    const double pm = psi + 0.5 * turn;  // the turn spread over the period
    psi = wrap_pi(psi + turn);
    x += (U * std::cos(pm) + cn) * T;
    y += (U * std::sin(pm) + ce) * T;
  }
  f.final_cross_track = f.last.cross_track;
  f.x = x, f.y = y;
  return f;
}

}  // namespace

TEST(CurrentInGuidance, LosWithTheEstimateHoldsTheLegInACrossCurrent) {
  // 1 m/s across the leg (towards the east): LOS alone settles where the line of sight's angle is
  // the crab, Delta * tan(crab) = 20 * tan(41.8 deg) = 17.9 m off; with the estimate, on the leg.
  GuidanceParams plain = leg_north();
  plain.current.enabled = false;
  const LegFlight los = fly_leg(plain, 0.0, 1.0, 1200);
  EXPECT_NEAR(los.final_cross_track, 20 * std::tan(std::asin(1.0 / 1.5)), 0.5);
  const LegFlight with = fly_leg(leg_north(), 0.0, 1.0, 1200);
  EXPECT_LT(with.max_late_cross_track, 0.2);
  EXPECT_FALSE(with.unreachable_seen);
  EXPECT_TRUE(with.last.current_settled);
  EXPECT_NEAR(with.last.current_east, 1.0, 0.02);
  EXPECT_NEAR(with.last.speed_made_good, std::sqrt(1.5 * 1.5 - 1.0), 0.02);
}

TEST(CurrentInGuidance, ACurrentAcrossFasterThanTheVehicleIsSaidAndTheHeadingHeldIntoIt) {
  const LegFlight f = fly_leg(leg_north(), 0.0, 1.8, 400);
  ASSERT_TRUE(f.unreachable_seen);
  // Said once the estimate has settled (one 30 s time constant), not before.
  EXPECT_GE(f.unreachable_at, 60u);
  EXPECT_LE(f.unreachable_at, 62u);
  EXPECT_TRUE(f.last.leg_unreachable);
  EXPECT_NEAR(f.last.current_cross, 1.8, 0.05);
  EXPECT_NEAR(std::abs(f.last.psi_ref), kPi / 2, 0.05);  // into the current: towards the west
  EXPECT_NEAR(f.last.psi_ref, -kPi / 2, 0.05);
}

TEST(CurrentInGuidance, AgainstTheLegFasterThanTheVehicleIsUnreachableToo) {
  EXPECT_TRUE(fly_leg(leg_north(), -1.6, 0.0, 400).unreachable_seen);
  EXPECT_FALSE(fly_leg(leg_north(), -1.3, 0.0, 400).unreachable_seen);    // 0.2 m/s made good
  EXPECT_TRUE(fly_leg(leg_north(0.3), -1.3, 0.0, 400).unreachable_seen);  // under the 0.3 asked
}

TEST(UnreachableLegWatch, WarnsOnceThenAbortsAfterItsTime) {
  UnreachableLegWatch w(60.0, 0.5, 1.5);
  GuidanceOutput out;
  out.waypoint_index = 1;
  out.current_north = 0;
  out.current_east = 2.0;
  out.current_cross = 2.0;
  const Waypoint wp{2000, 0};
  for (std::uint64_t k = 0; k < 10; ++k) EXPECT_EQ(w.update(k, out, wp, 0, 0).kind, Verdict::Kind::kNone);
  out.leg_unreachable = true;
  const Verdict warn = w.update(10, out, wp, 5, 6);
  ASSERT_EQ(warn.kind, Verdict::Kind::kWarning);
  EXPECT_EQ(warn.code, "waypoint_unreachable");
  EXPECT_NE(warn.text.find("waypoint 1 at (2000.0, 0.0) m unreachable"), std::string::npos) << warn.text;
  EXPECT_NE(warn.text.find("estimated 2.00 m/s towards 90 deg"), std::string::npos) << warn.text;
  EXPECT_NE(warn.text.find("at or above the vehicle's 1.50 m/s"), std::string::npos) << warn.text;
  EXPECT_NE(warn.text.find("holding the heading into the current"), std::string::npos) << warn.text;
  for (std::uint64_t k = 11; k <= 130; ++k) EXPECT_EQ(w.update(k, out, wp, 0, 0).kind, Verdict::Kind::kNone) << k;
  const Verdict abort = w.update(131, out, wp, 0, 0);
  ASSERT_EQ(abort.kind, Verdict::Kind::kAbort);
  EXPECT_NE(abort.text.find("for 60.5 s (since tick 10)"), std::string::npos) << abort.text;
  EXPECT_EQ(w.update(132, out, wp, 0, 0).kind, Verdict::Kind::kNone);  // said once
}

TEST(UnreachableLegWatch, ALegMadeGoodAgainEndsTheEpisode) {
  UnreachableLegWatch w(60.0, 0.5, 1.5);
  GuidanceOutput out;
  out.waypoint_index = 0;
  out.leg_unreachable = true;
  const Waypoint wp{0, 0};
  EXPECT_EQ(w.update(0, out, wp, 0, 0).kind, Verdict::Kind::kWarning);
  out.leg_unreachable = false;
  EXPECT_EQ(w.update(100, out, wp, 0, 0).kind, Verdict::Kind::kNone);
  out.leg_unreachable = true;
  EXPECT_EQ(w.update(101, out, wp, 0, 0).kind, Verdict::Kind::kWarning);  // a new episode, said anew
  EXPECT_EQ(w.update(200, out, wp, 0, 0).kind, Verdict::Kind::kNone);     // 49.5 s into it
  EXPECT_EQ(w.update(222, out, wp, 0, 0).kind, Verdict::Kind::kAbort);
}
