// The linear analysis of the heading loop: the unconstrained Table 1 MPC as a feedback law, and the
// poles of the loop it closes (the figures of issue 16, measured on the QP flight).
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/mission_config.hpp"
#include "loop_analysis.hpp"

using namespace auv;
using namespace auv::analysis;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;
MissionConfig paper() { return load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml"); }
}  // namespace

TEST(LoopAnalysis, PolesOfKnownDiscretePoles) {
  const Pole real = make_pole({0.9, 0.0}, 0.5);
  EXPECT_NEAR(real.damping, 1.0, 1e-12);
  EXPECT_EQ(real.period_s, 0.0);
  // z = exp(s T) with s = -zeta wn +- i wn sqrt(1 - zeta^2): zeta 0.2, wn 0.5 rad/s, T 0.5 s.
  const double zeta = 0.2, wn = 0.5, T = 0.5, wd = wn * std::sqrt(1 - zeta * zeta);
  const Pole p = make_pole(std::exp(std::complex<double>(-zeta * wn, wd) * T), T);
  EXPECT_NEAR(p.damping, zeta, 1e-12);
  EXPECT_NEAR(p.period_s, 2 * M_PI / wd, 1e-9);
  EXPECT_LT(make_pole({1.01, 0.0}, T).damping, 0.0);  // growing
}

TEST(LoopAnalysis, TableOneIsTheFeedbackMeasuredOnTheQpFlight) {
  // Issue 16: on the QP flight the logged command equals u = 0.738 e + 1.188 r + 0.901 u_prev.
  const FeedbackGains g = unconstrained_gains(paper().mpc, 0.5);
  EXPECT_NEAR(g.k_psi, 0.738, 0.001);
  EXPECT_NEAR(g.k_r, 1.188, 0.001);
  EXPECT_NEAR(g.k_u, 0.901, 0.001);
}

TEST(LoopAnalysis, TableOneIsLightlyDampedOnTheVehicleAndUnstableOnItsOwnModel) {
  const LoopAnalysis a = analyse_loop(paper());
  EXPECT_TRUE(a.stable);
  EXPECT_NEAR(a.dominant.damping, 0.06, 0.01);
  EXPECT_NEAR(a.dominant.period_s, 11.8, 0.2);  // the limit cycles seen fly about 12 s
  EXPECT_NEAR(a.least_damped.damping, a.dominant.damping, 1e-12);
  EXPECT_NEAR(a.model_dominant.magnitude, 1.009, 0.001);
  EXPECT_GT(a.model_dominant.magnitude, 1.0);
}

TEST(LoopAnalysis, TableOneAtOneMetrePerSecondIsUnstableWithTheMatchedModel) {
  // The Nomoto model scales with speed: d with U, f with U^2 (vehicle-models.md 2b).
  MissionConfig m = paper();
  const double s = 1.0 / m.vehicle.speed_mps;
  m.vehicle.speed_mps = 1.0;
  m.mpc.model.d *= s;
  m.mpc.model.f *= s * s;
  m.mpc.model.speed_mps = 1.0;
  const LoopAnalysis a = analyse_loop(m);
  EXPECT_FALSE(a.stable) << "|z| = " << a.dominant.magnitude;
}

TEST(LoopAnalysis, ALongerHorizonDampsTheLoop) {
  // Issue 17: outside Table 1, Hp 10 gives a damping of about 0.95.
  MissionConfig m = paper();
  m.mpc.prediction_horizon = 10;
  const LoopAnalysis a = analyse_loop(m);
  EXPECT_TRUE(a.stable);
  EXPECT_GT(a.least_damped.damping, 0.5);
}
