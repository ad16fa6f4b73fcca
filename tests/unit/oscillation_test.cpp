// The limit-cycle watch: sustained oscillations are seen, with amplitude and period; decaying
// transients, noise and manoeuvres are not. And what it does to a mission's outcome.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "auv/common/angles.hpp"
#include "auv/common/json.hpp"
#include "mission_log.hpp"
#include "oscillation.hpp"

using namespace auv;
using namespace auv::recorder;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;
constexpr double kT = 0.5;  // the missions' sample period [s]

OscillationParams rudder_params() {
  OscillationParams p;
  p.min_swing = 10;  // deg peak to peak
  p.min_periods = 3;
  p.max_period_s = 60;
  return p;
}
}  // namespace

TEST(Oscillation, ASineIsSustainedWithItsAmplitudeAndPeriod) {
  OscillationDetector d(rudder_params());
  bool seen_before_three_periods = false;
  for (int k = 0; k <= 200; ++k) {  // 100 s of a 15 s period, +/-20 deg
    const double t = k * kT;
    d.add(t, 20 * std::sin(2 * kPi * t / 15.0));
    if (t < 3 * 15.0 && d.sustained()) seen_before_three_periods = true;
  }
  EXPECT_FALSE(seen_before_three_periods);
  ASSERT_TRUE(d.sustained());
  EXPECT_NEAR(d.amplitude(), 20.0, 0.5);
  EXPECT_NEAR(d.period_s(), 15.0, 0.5);
}

TEST(Oscillation, ARudderBetweenItsLimitsIsSustained) {
  OscillationDetector d(rudder_params());
  for (int k = 0; k <= 200; ++k) {  // a square wave at +/-25 deg, 14 s period: the saturated limit cycle
    const double t = k * kT;
    d.add(t, std::fmod(t, 14.0) < 7.0 ? 25.0 : -25.0);
  }
  ASSERT_TRUE(d.sustained());
  EXPECT_NEAR(d.amplitude(), 25.0, 1e-9);
  EXPECT_NEAR(d.period_s(), 14.0, 0.5);
}

TEST(Oscillation, ADecayingTransientIsNot) {
  // Table 1's loop on the nominal vehicle: damping about 0.06, the rudder starting at 25 deg. Its
  // half cycles shrink by exp(-pi zeta / sqrt(1 - zeta^2)) = 0.83 each: never steady.
  OscillationDetector d(rudder_params());
  const double zeta = 0.06, wn = 2 * kPi / 15.0, wd = wn * std::sqrt(1 - zeta * zeta);
  for (int k = 0; k <= 600; ++k) {
    const double t = k * kT;
    d.add(t, 25 * std::exp(-zeta * wn * t) * std::cos(wd * t));
    EXPECT_FALSE(d.sustained()) << "at t = " << t;
  }
}

TEST(Oscillation, NoiseAndWaypointTurnsAreNot) {
  OscillationDetector noise(rudder_params()), turns(rudder_params());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.5);  // a noisy but calm rudder, 1.5 deg std
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * kT;
    noise.add(t, n(rng));
    // A hard turn every 140 s (a leg of 210 m at 1.5 m/s): 25 deg for 10 s, then straight.
    turns.add(t, std::fmod(t, 140.0) < 10.0 ? ((k / 280) % 2 ? -25.0 : 25.0) : 0.0);
    ASSERT_FALSE(noise.sustained()) << "noise at t = " << t;
    ASSERT_FALSE(turns.sustained()) << "turns at t = " << t;
  }
}

TEST(Oscillation, EndsWhenTheSwingingStops) {
  OscillationDetector d(rudder_params());
  double t = 0;
  for (int k = 0; k <= 120; ++k, t += kT) d.add(t, 20 * std::sin(2 * kPi * t / 12.0));
  ASSERT_TRUE(d.sustained());
  double stopped_at = -1;
  for (int k = 0; k <= 120; ++k, t += kT) {
    d.add(t, 0.0);
    if (!d.sustained() && stopped_at < 0) stopped_at = t;
  }
  ASSERT_GT(stopped_at, 0);
  EXPECT_LE(stopped_at - 60.0, 30.0 + kT);  // within half of max_period_s of the last turning point
}

namespace {
TickRecord tick(std::uint64_t seq, double rudder_deg, double heading_error_deg, std::uint32_t mode, double xte) {
  TickRecord t;
  t.state.seq(seq);
  t.state.stamp(kT * static_cast<double>(seq));
  t.state.psi(deg2rad(heading_error_deg));
  t.ref.psi_ref(0.0);
  t.rudder.delta(deg2rad(rudder_deg));
  t.rudder.optimal_cost(std::nan(""));
  t.ref.mode(mode);
  t.ref.cross_track_error(xte);
  return t;
}
constexpr std::uint32_t kBiased = 1, kWaypoint = 2;
}  // namespace

TEST(CalmGoal, ACableHeldOnALimitCycleIsNotTheGoal) {
  // The fault of issue 16: on the offset line within the tolerance, the rudder swinging +/-25 deg.
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  m.goal.hold_s = 50.0;
  Metrics calm(m), cycling(m);
  std::vector<Metrics::Note> notes;
  for (std::uint64_t k = 0; k < 600; ++k) {
    const double t = kT * static_cast<double>(k);
    calm.add(tick(k, 0.5 * std::sin(t), 0.2 * std::sin(t), kBiased, 0.3), {});
    const double rudder = k < 300 ? 0.0 : (std::fmod(t, 15.0) < 7.5 ? 25.0 : -25.0);
    cycling.add(tick(k, rudder, 0.3 * rudder / 25.0, kBiased, 0.3), {});
    for (auto& n : cycling.take_limit_cycle_notes()) notes.push_back(n);
  }
  EXPECT_EQ(calm.judge_end().outcome, Outcome::kGoalReached) << calm.judge_end().reason;
  const MissionOutcome o = cycling.judge_end();
  EXPECT_EQ(o.outcome, Outcome::kTickLimit) << o.reason;
  EXPECT_NE(o.reason.find("limit cycle"), std::string::npos) << o.reason;
  EXPECT_NE(o.reason.find("+/-25.0 deg, period 15.0 s"), std::string::npos) << o.reason;
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].code, "limit_cycle");
  const std::string j = cycling.json(o, 0);
  const auv::Json parsed = auv::Json::parse(j);
  EXPECT_EQ(parsed["limit_cycle"]["seen"], true) << j;
  EXPECT_EQ(parsed["completed"], false);
}

TEST(CalmGoal, EveryWaypointOnALimitCycleIsGoalMissed) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/waypoints.yaml");
  const auto total = static_cast<std::uint32_t>(m.guidance.waypoints.size());
  Metrics cycling(m);
  for (std::uint64_t k = 0; k < 400; ++k) {
    const double t = kT * static_cast<double>(k);
    TickRecord r = tick(k, 20 * std::sin(2 * kPi * t / 16.0), 0, kWaypoint, 0);
    r.ref.waypoints_reached(k == 399 ? total : 3);
    cycling.add(r, {});
  }
  const MissionOutcome o = cycling.judge_end();
  EXPECT_EQ(o.outcome, Outcome::kGoalMissed) << o.reason;
  EXPECT_EQ(exit_code(o.outcome), 3);
  EXPECT_STREQ(to_string(o.outcome), "goal_missed");
  EXPECT_NE(o.reason.find("waypoints reached"), std::string::npos) << o.reason;
  EXPECT_NE(o.reason.find("not calm"), std::string::npos) << o.reason;
}

TEST(CalmGoal, ARudderSwingBeyondTheGoalsIsNotCalm) {
  // No limit cycle, but one 12 deg swing of the rudder in the hold window (the goal allows 10).
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  m.goal.hold_s = 10.0;
  m.goal.rudder_swing_max_rad = deg2rad(10.0);
  Metrics a(m), b(m);
  for (std::uint64_t k = 0; k < 100; ++k) {
    a.add(tick(k, k == 95 ? 12.0 : 0.0, 0, kBiased, 0.1), {});
    b.add(tick(k, k == 75 ? 12.0 : 0.0, 0, kBiased, 0.1), {});  // before the last 10 s: calm since
  }
  const MissionOutcome o = a.judge_end();
  EXPECT_EQ(o.outcome, Outcome::kTickLimit);
  EXPECT_NE(o.reason.find("the rudder swung 12.0 deg"), std::string::npos) << o.reason;
  EXPECT_EQ(b.judge_end().outcome, Outcome::kGoalReached) << b.judge_end().reason;
}

TEST(CalmGoal, ASteadyCrabAngleIsNoHeadingSwing) {
  // In a current the offset-free MPC holds the heading off the reference: a steady 30 deg is calm.
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  m.goal.hold_s = 10.0;
  Metrics crab(m), weave(m);
  for (std::uint64_t k = 0; k < 100; ++k) {
    crab.add(tick(k, 0, 30.0, kBiased, 0.1), {});
    weave.add(tick(k, 0, k < 90 ? -4.0 : 4.0, kBiased, 0.1), {});  // one swing, in the window
  }
  EXPECT_EQ(crab.judge_end().outcome, Outcome::kGoalReached) << crab.judge_end().reason;
  const MissionOutcome o = weave.judge_end();
  EXPECT_EQ(o.outcome, Outcome::kTickLimit);
  EXPECT_NE(o.reason.find("heading error swung 8.0 deg"), std::string::npos) << o.reason;
}
