// Guidance on a seabed cable: the cable direction estimated from the echoes, the bias
// perpendicular to it (a cable at 30 deg: the vehicle settles at the bias, measured
// perpendicular), and the echo-lost warning and abort at the right ticks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/random.hpp"
#include "cable_line_estimate.hpp"
#include "guidance_core.hpp"
#include "guidance_logic.hpp"
#include "seabed_cable.hpp"

using namespace auv;
using namespace auv::guidance;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;
const double kCableDir = deg2rad(30.0);

// Echoes along a line through the origin at 30 deg, one every `spacing` metres.
void feed_line(CableLineEstimate& e, int n, double spacing, double noise_m = 0, std::uint64_t seed = 1) {
  Random rng(seed);
  for (int i = 0; i < n; ++i) {
    const double s = spacing * i;
    e.add_echo(s * std::cos(kCableDir) + noise_m * rng.normal(), s * std::sin(kCableDir) + noise_m * rng.normal());
  }
}

// Signed perpendicular distance from the line through the origin at 30 deg, starboard positive.
double starboard_of_cable(double x, double y) { return -x * std::sin(kCableDir) + y * std::cos(kCableDir); }

GuidanceParams cable_params() {
  GuidanceParams p;
  p.law = GuidanceLaw::kPurePursuit;
  p.target_kind = TargetKind::kCable;
  p.navigation_constant = 1.0;
  p.bias_m = 10.0;
  p.bias_after_samples = 40;
  return p;
}

TargetParams sonar_on_30_deg_cable() {
  TargetParams t;
  t.enabled = true;
  t.kind = TargetKind::kCable;
  t.cable = {{0, 0}, {3000 * std::cos(kCableDir), 3000 * std::sin(kCableDir)}};
  t.sonar_range_m = 300;
  t.lookahead_m = 20;
  t.echo_noise_m = 0.2;
  t.miss_probability = 0.1;
  t.seed = 3;
  return t;
}

struct Flown {
  double final_offset_m;        // true perpendicular distance from the cable, starboard positive
  double rms_reported_error_m;  // cross_track over the last 200 ticks
  double direction_rad;         // guidance's estimate at the end
  Mode final_mode;
};

// A vehicle at 1.5 m/s through the water that turns towards psi_ref at most 6 deg/s (a heading
// loop), pinged by the sonar of a 30 deg cable, steered by guidance with these parameters, in a
// current of (current_north, current_east) m/s.
Flown fly_30_deg_cable(const GuidanceParams& p, double x0, double y0, int ticks, double current_north = 0,
                       double current_east = 0) {
  const double T = 0.5, U = 1.5, max_turn = deg2rad(6.0) * T;
  plant::CableSonar sonar(sonar_on_30_deg_cable());
  Guidance g(p, static_cast<std::uint64_t>(ticks) + 1, T);
  double x = x0, y = y0, psi = 0, sq = 0;
  int n = 0;
  GuidanceOutput out;
  for (int k = 0; k < ticks; ++k) {
    const plant::Contact c = sonar.ping(static_cast<std::uint64_t>(k), x, y, x, y);
    GuidanceInput in;
    in.seq = static_cast<std::uint64_t>(k);
    in.x = x;
    in.y = y;
    in.psi = psi;
    in.target_valid = c.valid;
    in.target_x = c.x;
    in.target_y = c.y;
    out = g.step(in);
    if (k >= ticks - 200) {
      sq += out.cross_track * out.cross_track;
      ++n;
    }
    psi = wrap_pi(psi + std::clamp(angle_diff(out.psi_ref, psi), -max_turn, max_turn));
    x += (U * std::cos(psi) + current_north) * T;
    y += (U * std::sin(psi) + current_east) * T;
  }
  return {starboard_of_cable(x, y), std::sqrt(sq / n), g.cable_line().direction(), out.mode};
}

}  // namespace

TEST(CableLineEstimate, NoLineUntilTheEchoesSpanTheBaseline) {
  CableLineEstimate e(15.0, 0.1);
  // The echo standing still (the vehicle closing on the cable head-on): never a direction.
  Random rng(9);
  for (int i = 0; i < 300; ++i) e.add_echo(50 + 0.3 * rng.normal(), 0.3 * rng.normal());
  EXPECT_FALSE(e.has_line());
  CableLineEstimate moving(15.0, 0.1);
  feed_line(moving, 20, 0.75);  // 14.25 m
  EXPECT_FALSE(moving.has_line());
  moving.add_echo(15.0 * std::cos(kCableDir), 15.0 * std::sin(kCableDir));
  EXPECT_TRUE(moving.has_line());
}

TEST(CableLineEstimate, DirectionAndStarboardOffsetOfAStraightCableAt30Deg) {
  CableLineEstimate e(15.0, 0.1);
  feed_line(e, 100, 0.75);
  ASSERT_TRUE(e.has_line());
  EXPECT_NEAR(e.direction(), kCableDir, 1e-9);
  // Starboard of the direction (cos, sin) is (-sin, cos): 10 m that way from the cable's point 40 m along.
  const double sx = 40 * std::cos(kCableDir) - 10 * std::sin(kCableDir);
  const double sy = 40 * std::sin(kCableDir) + 10 * std::cos(kCableDir);
  EXPECT_NEAR(e.offset_of(sx, sy), 10.0, 1e-9);
  EXPECT_NEAR(e.offset_of(40 * std::cos(kCableDir) + 10 * std::sin(kCableDir),
                          40 * std::sin(kCableDir) - 10 * std::cos(kCableDir)),
              -10.0, 1e-9);
  double px = 0, py = 0;
  e.project(sx, sy, px, py);
  EXPECT_NEAR(px, 40 * std::cos(kCableDir), 1e-9);
  EXPECT_NEAR(py, 40 * std::sin(kCableDir), 1e-9);
}

TEST(CableLineEstimate, NoisyEchoesGiveADirectionWithinADegree) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CableLineEstimate e(15.0, 0.1);
    feed_line(e, 400, 0.75, 0.2, seed);
    ASSERT_TRUE(e.has_line());
    EXPECT_NEAR(e.direction(), kCableDir, deg2rad(1.0)) << seed;
    // The line through the echoes: a point on the cable 300 m along is within 0.3 m of it.
    EXPECT_NEAR(e.offset_of(300 * std::cos(kCableDir), 300 * std::sin(kCableDir)), 0.0, 0.3) << seed;
  }
}

TEST(CableLineEstimate, FollowsABendWithinTheFilterLag) {
  CableLineEstimate e(15.0, 0.1);
  feed_line(e, 200, 0.75);  // to s = 149.25 at 30 deg
  const double bx = 149.25 * std::cos(kCableDir), by = 149.25 * std::sin(kCableDir);
  const double after = kCableDir - deg2rad(60.0);  // a 60 deg bend to port
  for (int i = 1; i <= 100; ++i) e.add_echo(bx + 0.75 * i * std::cos(after), by + 0.75 * i * std::sin(after));
  // 75 m past the bend: the baseline is all on the new leg and the filter has settled.
  EXPECT_NEAR(e.direction(), after, deg2rad(0.1));
}

TEST(CableGuidance, BiasIsPerpendicularToA30DegCable) {
  // From 60 m to port of the cable: the vehicle settles 10 m to its starboard, measured
  // perpendicular, and guidance's offset error says so (about 0).
  const Flown f = fly_30_deg_cable(cable_params(), 100, -60, 1600);
  EXPECT_EQ(f.final_mode, Mode::kPursuitBiased);
  EXPECT_NEAR(f.final_offset_m, 10.0, 0.3);
  EXPECT_LT(f.rms_reported_error_m, 0.3);
  EXPECT_NEAR(f.direction_rad, kCableDir, deg2rad(1.0));
}

TEST(CableGuidance, IlosLearnsTheCrabOfACurrentAcrossTheCable) {
  // 0.5 m/s across the 30 deg cable, towards its port side (towards -60 deg). Pursuit of the
  // biased echo is LOS with the echo's 20 m as lookahead: it settles lookahead * tan(crab) short,
  // 20 * tan(asin(0.5 / 1.5)) = 7.1 m. Integral LOS on the same geometry settles on the bias; with
  // kappa 0 it is the pursuit exactly.
  const double cn = 0.5 * std::cos(kCableDir - kPi / 2), ce = 0.5 * std::sin(kCableDir - kPi / 2);
  const Flown pursuit = fly_30_deg_cable(cable_params(), 100, -60, 2400, cn, ce);
  EXPECT_NEAR(pursuit.final_offset_m, 10.0 - 7.07, 0.4);
  GuidanceParams p = cable_params();
  p.steering = Steering::kIlos;
  p.ilos_kappa = 1.0;
  const Flown ilos = fly_30_deg_cable(p, 100, -60, 2400, cn, ce);
  EXPECT_EQ(ilos.final_mode, Mode::kPursuitBiased);
  EXPECT_NEAR(ilos.final_offset_m, 10.0, 0.3);
  EXPECT_LT(ilos.rms_reported_error_m, 0.3);
  p.ilos_kappa = 0.0;
  const Flown no_integral = fly_30_deg_cable(p, 100, -60, 2400, cn, ce);
  EXPECT_NEAR(no_integral.final_offset_m, pursuit.final_offset_m, 0.05);
}

TEST(CableGuidance, ThePapersBiasOnYWouldSettleElsewhere) {
  // The same flight with the paper's formulas (bias added to y): the vehicle settles at
  // 10 cos 30 deg = 8.66 m from the cable, 1.3 m short of the bias. Why kind cable needs its own.
  GuidanceParams p = cable_params();
  p.target_kind = TargetKind::kFleeingPoint;
  const Flown f = fly_30_deg_cable(p, 100, -60, 1600);
  EXPECT_NEAR(f.final_offset_m, 10.0 * std::cos(kCableDir), 0.3);
}

TEST(CableGuidance, BiasDueWithoutADirectionHoldsTheHeadingThenPursuesTheEcho) {
  // One echo, the same every tick: no direction to put the bias across. Guidance holds the heading
  // (the vehicle moving along the cable brings the line within a baseline), but for 20 s at most:
  // held for ever, it never ended when a current set the vehicle back (cable_tracking with 1 m/s
  // towards 135 deg and the offset-free MPC: all 1000 ticks, across the cable and on). Then it
  // pursues the echo, which leads along the cable.
  GuidanceParams p = cable_params();
  p.bias_after_samples = 0;
  Guidance g(p, 100, 0.5);
  GuidanceInput in;
  in.psi = 0.4;
  in.target_valid = true;
  in.target_x = 20;
  in.target_y = 0;
  in.y = 10;
  for (std::uint64_t k = 0; k < 40; ++k) {  // 0 .. 19.5 s
    in.seq = k;
    const GuidanceOutput out = g.step(in);
    ASSERT_EQ(out.mode, Mode::kHold) << "tick " << k;
    ASSERT_DOUBLE_EQ(out.psi_ref, 0.4);
  }
  in.seq = 40;
  const GuidanceOutput out = g.step(in);
  EXPECT_EQ(out.mode, Mode::kPursuit);
  EXPECT_DOUBLE_EQ(out.psi_ref, std::atan2(-10.0, 20.0));
}

TEST(CableGuidance, AMissedPingKeepsFollowingTheLineEstimate) {
  GuidanceParams p = cable_params();
  p.bias_after_samples = 0;
  Guidance g(p, 1000, 0.5);
  GuidanceInput in;
  in.target_valid = true;
  GuidanceOutput out;
  // The vehicle 12 m to starboard of a cable along +x (its echoes 20 m ahead), moving along.
  for (std::uint64_t k = 0; k < 40; ++k) {
    in.seq = k;
    in.x = 0.75 * static_cast<double>(k);
    in.y = 12;
    in.target_x = in.x + 20;
    in.target_y = 0;
    out = g.step(in);
  }
  ASSERT_EQ(out.mode, Mode::kPursuitBiased);
  EXPECT_NEAR(out.cross_track, 2.0, 1e-9);
  const double ref = out.psi_ref;
  in.seq = 40;
  in.target_valid = false;
  out = g.step(in);
  EXPECT_EQ(out.mode, Mode::kPursuitBiased);  // the recorder's goal still counts the tick
  EXPECT_DOUBLE_EQ(out.psi_ref, ref);         // the reference held
  EXPECT_NEAR(out.cross_track, 2.0, 1e-9);
  // Lost longer than echo_lost_warn_s (5 s): holding, no longer following.
  in.seq = 51;
  out = g.step(in);
  EXPECT_EQ(out.mode, Mode::kHold);
}

namespace {
msg::TargetContact contact(std::uint64_t seq, bool valid, double x = 0, double y = 0) {
  msg::TargetContact c;
  c.seq(seq);
  c.valid(valid);
  c.x(x);
  c.y(y);
  return c;
}
}  // namespace

TEST(EchoLostWatch, WarnsThenAbortsAtTheRightTicks) {
  EchoLostWatch w(5.0, 30.0, 0.5);  // more than 10 ticks lost: warning; more than 60: abort
  for (std::uint64_t k = 0; k < 10; ++k)
    EXPECT_EQ(w.update(k, contact(k, true, 100 + k, 10), 0, 0).kind, Verdict::Kind::kNone);
  // The last echo at tick 9. Tick 19 is 10 ticks (5 s) later: not yet longer than 5 s.
  for (std::uint64_t k = 10; k < 20; ++k) EXPECT_EQ(w.update(k, contact(k, false), 0, 0).kind, Verdict::Kind::kNone);
  const Verdict warn = w.update(20, contact(20, false), 50, 60);
  ASSERT_EQ(warn.kind, Verdict::Kind::kWarning);
  EXPECT_NE(warn.text.find("5.5 s"), std::string::npos) << warn.text;
  EXPECT_NE(warn.text.find("since tick 9"), std::string::npos) << warn.text;
  EXPECT_NE(warn.text.find("(109.0, 10.0)"), std::string::npos) << warn.text;  // where the last echo was
  EXPECT_NE(warn.text.find("(50.0, 60.0)"), std::string::npos) << warn.text;   // where the vehicle is
  for (std::uint64_t k = 21; k < 70; ++k)
    EXPECT_EQ(w.update(k, contact(k, false), 0, 0).kind, Verdict::Kind::kNone) << k;
  const Verdict abort = w.update(70, contact(70, false), 50, 60);
  ASSERT_EQ(abort.kind, Verdict::Kind::kAbort);
  EXPECT_NE(abort.text.find("30.5 s"), std::string::npos) << abort.text;
  EXPECT_EQ(w.update(71, contact(71, false), 0, 0).kind, Verdict::Kind::kNone);  // said once
}

TEST(EchoLostWatch, NoEchoSinceTheStartCountsFromTheFirstTick) {
  EchoLostWatch w(5.0, 30.0, 0.5);
  for (std::uint64_t k = 0; k < 10; ++k) EXPECT_EQ(w.update(k, contact(k, false), 0, 0).kind, Verdict::Kind::kNone);
  EXPECT_EQ(w.update(10, contact(10, false), 0, 0).kind, Verdict::Kind::kWarning);
  for (std::uint64_t k = 11; k < 60; ++k) EXPECT_EQ(w.update(k, contact(k, false), 0, 0).kind, Verdict::Kind::kNone);
  const Verdict abort = w.update(60, contact(60, false), 0, 0);
  ASSERT_EQ(abort.kind, Verdict::Kind::kAbort);
  EXPECT_NE(abort.text.find("none since tick 0"), std::string::npos) << abort.text;
}

TEST(EchoLostWatch, EachLossIsWarnedOfAndAnEchoEndsIt) {
  EchoLostWatch w(5.0, 30.0, 0.5);
  int warnings = 0;
  std::uint64_t k = 0;
  for (int loss = 0; loss < 3; ++loss) {
    EXPECT_EQ(w.update(k, contact(k, true), 0, 0).kind, Verdict::Kind::kNone);
    ++k;
    for (int i = 0; i < 40; ++i, ++k) {  // 20 s without an echo: more than 5, less than 30
      const Verdict v = w.update(k, contact(k, false), 0, 0);
      EXPECT_NE(v.kind, Verdict::Kind::kAbort);
      warnings += v.kind == Verdict::Kind::kWarning;
    }
  }
  EXPECT_EQ(warnings, 3);
}

TEST(EchoLostWatch, TenPercentMissedPingsNeverTriggerTheDefaults) {
  // A warning needs 11 missed pings in a row: 0.1^11 per tick, never in a mission. Checked on
  // the sonar itself over 100 000 pings (14 hours of flight).
  const GuidanceParams defaults;
  EchoLostWatch w(defaults.echo_lost_warn_s, defaults.echo_lost_abort_s, 0.5);
  TargetParams t = sonar_on_30_deg_cable();
  plant::CableSonar sonar(t);
  int missed = 0;
  for (std::uint64_t k = 0; k < 100000; ++k) {
    const plant::Contact c = sonar.ping(k, 100, 0, 100, 0);
    missed += c.valid ? 0 : 1;
    ASSERT_EQ(w.update(k, contact(k, c.valid, c.x, c.y), 100, 0).kind, Verdict::Kind::kNone) << k;
  }
  EXPECT_GT(missed, 9000);  // the pings were being missed all along
}

TEST(GuidanceLogic, VerdictFromTheMissionsKeys) {
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  m.guidance.echo_lost_warn_s = 2.0;   // more than 4 ticks
  m.guidance.echo_lost_abort_s = 4.0;  // more than 8 ticks
  GuidanceLogic g(m);
  msg::VehicleState s;
  s.vehicle_id(m.vehicle_id);
  std::vector<Verdict::Kind> kinds;
  for (std::uint64_t k = 0; k < 12; ++k) {
    s.seq(k);
    msg::TargetContact c = contact(k, k == 0, 20, 10);
    c.vehicle_id(m.vehicle_id);
    g.step(s, &c);
    kinds.push_back(g.verdict().kind);
  }
  for (std::uint64_t k = 0; k < 12; ++k) {
    const auto expected = k == 5 ? Verdict::Kind::kWarning : k == 9 ? Verdict::Kind::kAbort : Verdict::Kind::kNone;
    EXPECT_EQ(kinds[k], expected) << k;
  }
}
