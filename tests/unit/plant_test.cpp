// The plant core: Eq. 17 built from the NPS AUV coefficients, the actuator, current, target, failsafe.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/lateral_model.hpp"
#include "auv/common/mission_config.hpp"
#include "plant_core.hpp"
#include "plant_logic.hpp"

using namespace auv;
using namespace auv::plant;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

MissionConfig mission() { return load_mission(kRepo + "/config/missions/cable_tracking.yaml"); }
// The tests of the linear Eq. 17 plant fly the paper's world, which stays linear (plant.model: linear)
// whatever model the default missions select.
MissionConfig paper_mission() { return load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml"); }

PlantParams straight_start() {
  PlantParams p = paper_mission().plant;
  p.x0_m = 0;
  p.y0_m = 0;
  p.psi0_rad = 0;
  return p;
}

}  // namespace

TEST(LateralModel, MatchesTheDimensionalNumbersOfTheReference) {
  // vehicle-models.md section 2a (DERIVED there from the same prime coefficients, rho 1025, L 5.3).
  const VehicleParams v = paper_mission().vehicle;
  const LateralModel m = build_lateral_model(v, 1.0);
  EXPECT_NEAR(m.E(0, 0), 9639.90, 0.05);
  EXPECT_NEAR(m.E(0, 1), -485.26, 0.05);
  EXPECT_NEAR(m.E(0, 3), -380.58, 0.05);
  EXPECT_NEAR(m.E(1, 1), 20874.06, 0.05);
  EXPECT_NEAR(m.E(1, 3), 86.45, 0.05);
  EXPECT_NEAR(m.E(3, 3), 4181.25, 0.05);
  EXPECT_NEAR(m.F(0, 0), -1439.61, 0.05);
  EXPECT_NEAR(m.F(0, 1), -3154.44, 0.05);
  EXPECT_NEAR(m.F(1, 1), -6470.19, 0.05);
  EXPECT_NEAR(m.F(3, 1), -7.64, 0.05);
  EXPECT_NEAR(m.F(3, 4), -3257.4, 0.1);
  EXPECT_NEAR(m.G(0), 388.70, 0.05);
  EXPECT_NEAR(m.G(1), -991.89, 0.05);
}

TEST(LateralModel, NomotoReductionMatchesTheReference) {
  // vehicle-models.md section 2b at 1.5 m/s: K = -0.32801 1/s, T = 4.545 s.
  const NomotoModel n = nomoto_from_sway_yaw(paper_mission().vehicle, 1.5);
  EXPECT_NEAR(n.K, -0.32801, 5e-4);
  EXPECT_NEAR(n.T, 4.545, 5e-3);
  EXPECT_NEAR(n.T1, 6.520, 5e-3);
  EXPECT_NEAR(n.T2, 1.819, 5e-3);
  EXPECT_NEAR(n.T3, 3.793, 5e-3);
}

TEST(LateralModel, IsStableAtTheOperatingSpeed) {
  const LateralModel m = build_lateral_model(paper_mission().vehicle, 1.5);
  const Eigen::VectorXcd poles = m.A.eigenvalues();
  int integrators = 0;
  for (int i = 0; i < 5; ++i) {
    if (std::abs(poles(i)) < 1e-9) ++integrators;  // heading: a pure integrator of yaw rate
    else EXPECT_LT(poles(i).real(), 0.0) << poles(i);
  }
  EXPECT_EQ(integrators, 1);
}

TEST(VehicleSimulator, StaysInEquilibriumWithNeutralRudder) {
  const MissionConfig m = paper_mission();
  VehicleSimulator sim(m.vehicle, straight_start());
  for (int k = 0; k < 100; ++k) sim.step(0.0, 0.5);
  const VehicleTruth& t = sim.truth();
  EXPECT_NEAR(t.x, 1.5 * 50.0, 1e-9);  // 50 s straight ahead at 1.5 m/s
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(t.lateral(i), 0.0, 1e-12);
}

TEST(VehicleSimulator, PositiveRudderTurnsToPort) {
  // The NPS sign convention: positive delta_r gives -N, yaw rate negative, heading decreasing.
  const MissionConfig m = paper_mission();
  VehicleSimulator sim(m.vehicle, straight_start());
  for (int k = 0; k < 20; ++k) sim.step(deg2rad(10), 0.5);
  EXPECT_LT(sim.truth().lateral(kR), -0.01);
  EXPECT_LT(sim.truth().psi(), -0.1);
  EXPECT_LT(sim.truth().y, 0.0);  // drifted west of its northward start line
  VehicleSimulator mirror(m.vehicle, straight_start());
  for (int k = 0; k < 20; ++k) mirror.step(deg2rad(-10), 0.5);
  EXPECT_NEAR(mirror.truth().psi(), -sim.truth().psi(), 1e-12);  // linear model: symmetric
}

TEST(VehicleSimulator, SteadyTurnRateMatchesTheNomotoGain) {
  // After many time constants the yaw rate per rad of rudder approaches K (roll couples a little).
  const MissionConfig m = paper_mission();
  VehicleSimulator sim(m.vehicle, straight_start());
  const double delta = deg2rad(5);
  for (int k = 0; k < 200; ++k) sim.step(delta, 0.5);
  const NomotoModel n = nomoto_from_sway_yaw(m.vehicle, 1.5);
  EXPECT_NEAR(sim.truth().lateral(kR) / delta, n.K, 0.05 * std::abs(n.K));
}

TEST(VehicleSimulator, SaturatesAtTheTravelLimit) {
  const MissionConfig m = paper_mission();
  VehicleSimulator sim(m.vehicle, straight_start());
  StepReport rep;
  for (int k = 0; k < 10; ++k) rep = sim.step(deg2rad(40), 0.5);
  EXPECT_TRUE(rep.saturated);
  EXPECT_NEAR(sim.truth().rudder, deg2rad(25), 1e-12);
}

TEST(VehicleSimulator, SlewsAtTheRateLimit) {
  // 20 deg/s over one 0.5 s period: at most 10 deg of travel.
  const MissionConfig m = paper_mission();
  VehicleSimulator sim(m.vehicle, straight_start());
  const StepReport rep = sim.step(deg2rad(25), 0.5);
  EXPECT_TRUE(rep.rate_limited);
  EXPECT_NEAR(sim.truth().rudder, deg2rad(10), 1e-12);
  sim.step(deg2rad(25), 0.5);
  EXPECT_NEAR(sim.truth().rudder, deg2rad(20), 1e-12);
  const StepReport done = sim.step(deg2rad(25), 0.5);
  EXPECT_FALSE(done.rate_limited);
  EXPECT_NEAR(sim.truth().rudder, deg2rad(25), 1e-12);
}

TEST(VehicleSimulator, CurrentDriftsTheVehicle) {
  // 1 m/s towards +y (east) for 10 s: 10 m east of the no-current track, heading unchanged.
  const MissionConfig m = paper_mission();
  PlantParams p = straight_start();
  p.current.speed_mps = 1.0;
  p.current.direction_rad = deg2rad(90);
  VehicleSimulator sim(m.vehicle, p);
  for (int k = 0; k < 20; ++k) sim.step(0.0, 0.5);
  EXPECT_NEAR(sim.truth().y, 10.0, 1e-9);
  EXPECT_NEAR(sim.truth().x, 15.0, 1e-9);
  EXPECT_NEAR(sim.truth().psi(), 0.0, 1e-12);
}

TEST(VehicleSimulator, InnerStepsConverge) {
  // RK4 at 10 inner steps per period agrees with 100 to far below anything that matters. The
  // actuator is made fast here: its slew is resolved per inner step, which is a different question.
  MissionConfig m = paper_mission();
  m.vehicle.rudder_rate_limit_radps = 1e6;
  PlantParams coarse = straight_start(), fine = straight_start();
  coarse.inner_steps = 10;
  fine.inner_steps = 100;
  VehicleSimulator a(m.vehicle, coarse), b(m.vehicle, fine);
  for (int k = 0; k < 60; ++k) {
    const double u = deg2rad(k % 20 < 10 ? 15 : -15);
    a.step(u, 0.5);
    b.step(u, 0.5);
  }
  EXPECT_NEAR(a.truth().x, b.truth().x, 1e-6);
  EXPECT_NEAR(a.truth().y, b.truth().y, 1e-6);
  EXPECT_NEAR(a.truth().psi(), b.truth().psi(), 1e-8);
}

TEST(TargetModel, MovesAsEquation21AndIsSeenWithinSonarRange) {
  TargetParams p;
  p.enabled = true;
  p.x0_m = 0;
  p.y0_m = 10;
  p.speed_mps = 1.5;
  p.heading_rad = 0;
  p.sonar_range_m = 100;
  TargetModel t(p);
  EXPECT_DOUBLE_EQ(t.x(20), 30.0);
  EXPECT_DOUBLE_EQ(t.y(20), 10.0);
  const Contact near = t.contact(20, 30, 60);  // vehicle 50 m east of the echo
  EXPECT_TRUE(near.valid);
  EXPECT_NEAR(near.range, 50.0, 1e-12);
  EXPECT_NEAR(near.bearing, -kPi / 2, 1e-12);  // the echo lies to the west (-y)
  const Contact far = t.contact(40, 0, 500);
  EXPECT_FALSE(far.valid);
  EXPECT_DOUBLE_EQ(far.x, 30.0);  // the last echo is kept
  EXPECT_DOUBLE_EQ(far.y, 10.0);
}

TEST(RudderFailsafe, HoldsOneTickThenNeutralThenResumes) {
  // Deadline 0.75 s at T = 0.5 s: the last command may be held while it is at most 0.75 s old.
  RudderFailsafe f(0.75, 0.5);
  auto d = f.decide(true, 0.2);
  EXPECT_DOUBLE_EQ(d.command, 0.2);
  EXPECT_FALSE(d.failsafe);
  d = f.decide(false, 0.0);
  EXPECT_DOUBLE_EQ(d.command, 0.2);
  EXPECT_FALSE(d.failsafe);
  d = f.decide(false, 0.0);
  EXPECT_DOUBLE_EQ(d.command, 0.0);
  EXPECT_TRUE(d.failsafe);
  d = f.decide(false, 0.0);
  EXPECT_TRUE(d.failsafe);
  EXPECT_EQ(f.failsafe_ticks(), 2u);
  d = f.decide(true, -0.1);
  EXPECT_DOUBLE_EQ(d.command, -0.1);
  EXPECT_FALSE(d.failsafe);
}

TEST(LateralModel, BothCanardsAreDrivenByTheOneCommand) {
  // Two surfaces, each half of the published derivative; one command deflects both.
  const VehicleParams v = paper_mission().vehicle;
  ASSERT_EQ(v.steering_surfaces, 2);
  const LateralModel m = build_lateral_model(v, 1.5);
  ASSERT_EQ(m.G_surfaces.cols(), 2);
  EXPECT_NEAR(m.G_surfaces(1, 0), 0.5 * m.G(1), 1e-9);
  EXPECT_NEAR(m.G_surfaces(1, 1), 0.5 * m.G(1), 1e-9);
  EXPECT_NEAR(m.G(1), -991.89 * 1.5 * 1.5, 0.05 * 2.25);
}

// One source of commands per vehicle: the first writer that answers commands it; another writer's
// commands are refused while it lives, and the state says which command flew (tick and writer).
TEST(PlantLogic, OneWriterCommandsAndTheStateSaysWhichCommandFlew) {
  const MissionConfig m = mission();
  plant::PlantLogic p(m, 1.5 * m.sample_period_s);
  EXPECT_EQ(p.state().applied_seq(), msg::APPLIED_NONE);  // nothing flew before tick 0
  msg::RudderCommand c;
  c.vehicle_id(m.vehicle_id);
  c.seq(0);
  c.delta(0.1);
  EXPECT_EQ(p.verdict(c, 7), plant::CommandVerdict::kAccepted);
  EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kSecondWriter);
  EXPECT_TRUE(p.advance(&c, 7).empty());
  EXPECT_EQ(p.state().applied_seq(), 0u);
  EXPECT_EQ(p.state().applied_writer(), 7u);
  c.seq(1);
  EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kSecondWriter);
  p.release_writer();  // writer 7 gone: the next to answer takes over
  EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kAccepted);
  EXPECT_TRUE(p.advance(&c, 9).empty());
  EXPECT_EQ(p.state().applied_writer(), 9u);
  // No command for two ticks: held once (tick 1's flies again), then neutral (none flew).
  EXPECT_TRUE(p.advance(nullptr).empty());
  EXPECT_EQ(p.state().applied_seq(), 1u);
  EXPECT_TRUE(p.advance(nullptr).empty());
  EXPECT_EQ(p.state().applied_seq(), msg::APPLIED_NONE);
  // Rejections name their cause.
  c.seq(0);
  EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kPastTick);
  c.seq(99);
  EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kFutureTick);
}

// The MPC's failsafe command (its watchdog: its inputs were late) is no answer, in either clock:
// the tick waits for the real answer, which may still come in time (a restarted MPC's first state
// arrives late, its watchdog fires, then its reference comes). Only when none has come by the
// deadline does the tick fly as missing.
TEST(PlantLogic, FailsafeCommandIsNoAnswerInEitherClock) {
  for (const ClockMode clock : {ClockMode::kLockstep, ClockMode::kRealtime}) {
    MissionConfig m = mission();
    m.clock = clock;
    plant::PlantLogic p(m, 1.5 * m.sample_period_s);
    msg::RudderCommand c;
    c.vehicle_id(m.vehicle_id);
    c.seq(0);
    c.delta(0.0);
    c.failsafe(true);
    // A failsafe command does not make its writer the one commanding the vehicle.
    EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kFailsafeCommand);
    EXPECT_EQ(p.verdict(c, 7), plant::CommandVerdict::kFailsafeCommand);
    c.failsafe(false);
    c.delta(0.2);
    EXPECT_EQ(p.verdict(c, 7), plant::CommandVerdict::kAccepted);
    // Once writer 7 commands, another writer's failsafe command is a second writer's, named so.
    c.failsafe(true);
    EXPECT_EQ(p.verdict(c, 9), plant::CommandVerdict::kSecondWriter);
    EXPECT_EQ(p.verdict(c, 7), plant::CommandVerdict::kFailsafeCommand);
  }
}
