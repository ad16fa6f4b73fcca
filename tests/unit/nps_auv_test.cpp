// The nonlinear NPS AUV plant (services/plant/nps_auv_dynamics.hpp): forces and derivatives against
// values worked out by hand from the published equations (MSS npsauv.m @736a3d1, Healey & Lienard
// 1993), its linearisation against the linear Eq. 17 model, a turning circle, and the mission keys.
// Cross-check (not a test): npsauv.m itself, run in GNU Octave at the same states (w = q = 0, shaft
// 1193.7 rpm), gives tau = M nudot with the same X and K to 4 decimals, and the same Y and N but for
// its cross-flow sum (11 points over 1.1 L): Y -463.555 in pure sway, N -1018.752 in pure yaw.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/lateral_model.hpp"
#include "auv/common/mission_config.hpp"
#include "nps_auv_dynamics.hpp"
#include "plant_core.hpp"
#include "plant_logic.hpp"
#include "support/temp_mission.hpp"

using namespace auv;
using namespace auv::plant;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

// The paper's mission (which stays linear) gives the vehicle; the tests pick the plant themselves.
MissionConfig paper_mission() { return load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml"); }
NpsAuvModel nps_model() { return build_nps_auv_model(paper_mission().vehicle); }

NpsState state(double u, double v, double p, double r, double phi = 0, double psi = 0) {
  NpsState s = NpsState::Zero();
  s(nps::kU) = u;
  s(nps::kV) = v;
  s(nps::kP) = p;
  s(nps::kR) = r;
  s(nps::kPhi) = phi;
  s(nps::kPsi) = psi;
  return s;
}

// Hand numbers: rho = 1025, L = 5.3: r2 = (rho/2) L^2 = 14396.13, r3 = 76299.46, r4 = 404387.15;
// m = 53400 / 9.81 = 5443.43 kg, m zG = 332.05 kg m, W zG = 3257.4 N m; shaft speed
// n = 1.5 / 0.012 = 125 rad/s. Forces below in N, moments in N m.
void expect_forces(const Eigen::Vector4d& f, double X, double Y, double K, double N) {
  EXPECT_NEAR(f(0), X, 0.01 + 1e-4 * std::abs(X)) << "X";
  EXPECT_NEAR(f(1), Y, 0.01 + 1e-4 * std::abs(Y)) << "Y";
  EXPECT_NEAR(f(2), K, 0.01 + 1e-4 * std::abs(K)) << "K";
  EXPECT_NEAR(f(3), N, 0.01 + 1e-4 * std::abs(N)) << "N";
}

// The accelerations solve M a = tau. Checked with the mass matrix of vehicle-models.md section 2a
// (its E on v, r, p, typed in here) and M(u,u) = m - Xudot' r3 = 5443.43 + 0.0076 * 76299.46 = 6023.30 kg.
void expect_accelerations(const NpsState& d, const Eigen::Vector4d& tau) {
  EXPECT_NEAR(d(nps::kU) * 6023.30, tau(0), 0.01 + 1e-4 * std::abs(tau(0)));
  const double vd = d(nps::kV), pd = d(nps::kP), rd = d(nps::kR);
  EXPECT_NEAR(9639.90 * vd - 485.26 * rd - 380.58 * pd, tau(1), 0.05 + 1e-4 * std::abs(tau(1)));
  EXPECT_NEAR(-485.26 * vd + 20874.06 * rd + 86.45 * pd, tau(3), 0.05 + 1e-4 * std::abs(tau(3)));
  EXPECT_NEAR(-380.58 * vd + 86.45 * rd + 4181.25 * pd, tau(2), 0.05 + 1e-4 * std::abs(tau(2)));
}

}  // namespace

TEST(NpsAuvDynamics, StraightFlightAtTheDesignSpeedIsAnEquilibrium) {
  // u = 1.5 m/s, heading 30 deg: eta = 0.012 * 125 / 1.5 = 1, so Xprop' = Cd0 (1 - 1) = 0 and
  // epsilon = 0; every other term has a factor v, p, r, phi or delta. Kinematics:
  // x' = 1.5 cos 30 deg = 1.299038, y' = 1.5 sin 30 deg = 0.75.
  const NpsAuvModel m = nps_model();
  EXPECT_NEAR(m.shaft_speed_radps, 125.0, 1e-9);
  const NpsState s = state(1.5, 0, 0, 0, 0, deg2rad(30));
  const Eigen::Vector4d f = nps_auv_forces(m, s, 0.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f(i), 0.0, 1e-9) << i;
  const NpsState d = nps_auv_derivative(m, s, 0.0, 0, 0);
  for (int i : {nps::kU, nps::kV, nps::kP, nps::kR, nps::kPhi, nps::kPsi}) EXPECT_NEAR(d(i), 0.0, 1e-12) << i;
  EXPECT_NEAR(d(nps::kX), 1.299038, 1e-6);
  EXPECT_NEAR(d(nps::kY), 0.75, 1e-9);
  EXPECT_NEAR(propeller_epsilon(m, 1.0), 0.0, 1e-12);
}

TEST(NpsAuvDynamics, PureSwayVelocity) {
  // u = 1.5, v = 0.2 m/s:
  // X = r2 Xvv' v^2 = 14396.13 * 0.053 * 0.04 = 30.520
  // Y = r2 Yv' u v + cross-flow = 14396.13 * -0.1 * 0.3 - (rho/2) Cdy Hx L v|v|
  //   = -431.884 - 512.5 * 0.5 * 0.53 * 5.3 * 0.04 = -431.884 - 28.792 = -460.676
  //   (the midpoint rule on 10 strips integrates a uniform load exactly over L)
  // K = r3 Kv' u v = 76299.46 * 0.0031 * 0.3 = 70.959
  // N = r3 Nv' u v = 76299.46 * -0.0074 * 0.3 = -169.385 (the cross-flow load is even in x: no moment)
  const NpsAuvModel m = nps_model();
  const NpsState s = state(1.5, 0.2, 0, 0);
  const Eigen::Vector4d f = nps_auv_forces(m, s, 0.0);
  expect_forces(f, 30.520, -460.676, 70.959, -169.385);
  expect_accelerations(nps_auv_derivative(m, s, 0.0, 0, 0), f);
  // Sway through the water seen over ground: y' = v.
  EXPECT_NEAR(nps_auv_derivative(m, s, 0.0, 0, 0)(nps::kY), 0.2, 1e-12);
}

TEST(NpsAuvDynamics, PureYawRate) {
  // u = 1.5, r = 0.1 rad/s:
  // X = r4 Xrr' r^2 = 404387.15 * 0.004 * 0.01 = 16.175
  // Y = r3 Yr' u r - m u r = 76299.46 * 0.03 * 0.15 - 5443.43 * 0.15 = 343.348 - 816.514 = -473.166
  //   (the cross-flow load x r |x r| is odd in x: no side force)
  // K = r4 Kr' u r + m zG u r - Iyz r^2 = 404387.15 * -0.00084 * 0.15 + 332.05 * 0.15 + 13.58 * 0.01
  //   = -50.953 + 49.808 + 0.136 = -1.010
  // N = r4 Nr' u r + cross-flow = 404387.15 * -0.016 * 0.15 - (rho/2) Cdy Hx r|r| sum(|x|^3 dx)
  //   = -970.529 - 135.8125 * 0.01 * 24.1646 = -970.529 - 32.819 = -1003.348, with the strips at
  //   |x| = 0.265, 0.795, 1.325, 1.855, 2.385 m, dx = 0.53 m: sum |x|^3 dx = 2 * 0.53 * 22.7968 = 24.1646
  //   (the exact integral (L/2)^4 / 2 = 24.658)
  const NpsAuvModel m = nps_model();
  const NpsState s = state(1.5, 0, 0, 0.1);
  const Eigen::Vector4d f = nps_auv_forces(m, s, 0.0);
  expect_forces(f, 16.175, -473.166, -1.010, -1003.348);
  expect_accelerations(nps_auv_derivative(m, s, 0.0, 0, 0), f);
  EXPECT_NEAR(nps_auv_derivative(m, s, 0.0, 0, 0)(nps::kPsi), 0.1, 1e-12);
}

TEST(NpsAuvDynamics, SwayAndYawTogether) {
  // u = 1.5, v = 0.2, r = 0.1: the two above plus their products.
  // X = 30.520 + 16.175 + (m + r3 Xvr') v r = 46.695 + (5443.43 + 1525.99) * 0.02 = 46.695 + 139.388 = 186.083
  // Cross-flow: the strips (x = -2.385 .. 2.385 m, dx = 0.53) see v + x r = -0.0385, 0.0145, 0.0675,
  //   0.1205, 0.1735, 0.2265, 0.2795, 0.3325, 0.3855, 0.4385 m/s (the bow strip sways the other way):
  //   sum s|s| = 0.628778, sum s|s| x = 0.934040 m; times -(rho/2) Cdy Hx dx = -135.8125 * 0.53:
  //   Y_cf = -45.260, N_cf = -67.233
  // Y = -431.884 + 343.348 - 816.514 - 45.260 = -950.310
  // K = 70.959 - 1.010 = 69.949
  // N = -169.385 - 970.529 - 67.233 = -1207.147
  const NpsAuvModel m = nps_model();
  const NpsState s = state(1.5, 0.2, 0, 0.1);
  const Eigen::Vector4d f = nps_auv_forces(m, s, 0.0);
  expect_forces(f, 186.083, -950.310, 69.949, -1207.147);
  expect_accelerations(nps_auv_derivative(m, s, 0.0, 0, 0), f);
}

TEST(NpsAuvDynamics, RollAngleRestoresAndTiltsTheKinematics) {
  // phi = 10 deg: K = -W zG sin(phi) = -53400 * 0.061 * 0.173648 = -565.642; nothing else.
  const NpsAuvModel m = nps_model();
  const NpsState rolled = state(1.5, 0, 0, 0, deg2rad(10));
  const Eigen::Vector4d f = nps_auv_forces(m, rolled, 0.0);
  expect_forces(f, 0, 0, -565.642, 0);
  expect_accelerations(nps_auv_derivative(m, rolled, 0.0, 0, 0), f);
  // Kinematics with the roll (theta = 0): psi' = r cos(phi), the sway's earth component v cos(phi),
  // phi' = p. v = 0.2, r = 0.1, p = 0.05, psi = 0: y' = 0.2 * 0.984808 = 0.196962,
  // psi' = 0.1 * 0.984808 = 0.0984808, x' = u = 1.5. A current of (0.3, -0.4) m/s adds to x', y'.
  const NpsState s = state(1.5, 0.2, 0.05, 0.1, deg2rad(10));
  const NpsState d = nps_auv_derivative(m, s, 0.0, 0.3, -0.4);
  EXPECT_NEAR(d(nps::kX), 1.5 + 0.3, 1e-12);
  EXPECT_NEAR(d(nps::kY), 0.196962 - 0.4, 1e-6);
  EXPECT_NEAR(d(nps::kPsi), 0.0984808, 1e-7);
  EXPECT_NEAR(d(nps::kPhi), 0.05, 1e-12);
}

TEST(NpsAuvDynamics, RudderDeflected) {
  // delta = +10 deg = 0.174533 rad at u = 1.5 (u^2 = 2.25):
  // X = r2 Xdrdr' u^2 delta^2 = 14396.13 * -0.01 * 2.25 * 0.0304617 = -9.867 (rudder drag)
  // Y = r2 Ydr' u^2 delta = 14396.13 * 0.027 * 2.25 * 0.174533 = 152.640
  // K = 0 (kdr' = 0)
  // N = r3 Ndr' u^2 delta = 76299.46 * -0.013 * 2.25 * 0.174533 = -389.516: a turn to port
  const NpsAuvModel m = nps_model();
  const NpsState s = state(1.5, 0, 0, 0);
  const Eigen::Vector4d f = nps_auv_forces(m, s, deg2rad(10));
  expect_forces(f, -9.867, 152.640, 0.0, -389.516);
  expect_accelerations(nps_auv_derivative(m, s, deg2rad(10), 0, 0), f);
  EXPECT_LT(nps_auv_derivative(m, s, deg2rad(10), 0, 0)(nps::kR), 0.0);
}

TEST(NpsAuvDynamics, SlowerThanTheShaftSpeedWithARollRate) {
  // u = 1.2 m/s, p = 0.1 rad/s, shaft at 125 rad/s: eta = 0.012 * 125 / 1.2 = 1.25.
  // Xprop: r2 u^2 Cd0 (eta^2 - 1) = 14396.13 * 1.44 * 0.00385 * 0.5625 = 44.895; X_h: r4 Xpp' p^2
  //   = 404387.15 * 0.007 * 0.01 = 28.307; X = 73.201
  // Y = r3 Yp' u p = 76299.46 * 0.003 * 0.12 = 27.468
  // epsilon: Ct = 0.008 * 5.3^2 * 1.5625 / 2 = 0.175562, Ct1 = 0.11236:
  //   epsilon = -1 + (sqrt(1.175562) - 1) / (sqrt(1.11236) - 1) = -1 + 0.084233 / 0.054685 = 0.540348
  // K = r4 Kp' u p + r4 Kpn' u p epsilon = 404387.15 * 0.12 * (-0.011 - 0.00057 * 0.540348)
  //   = -533.791 - 14.946 = -548.737
  // N = r4 Np' u p + Ixy p^2 = 404387.15 * -0.00084 * 0.12 - 13.58 * 0.01 = -40.762 - 0.136 = -40.898
  const NpsAuvModel m = nps_model();
  EXPECT_NEAR(propeller_epsilon(m, 1.25), 0.540348, 1e-5);
  const NpsState s = state(1.2, 0, 0.1, 0);
  const Eigen::Vector4d f = nps_auv_forces(m, s, 0.0);
  expect_forces(f, 73.201, 27.468, -548.737, -40.898);
  expect_accelerations(nps_auv_derivative(m, s, 0.0, 0, 0), f);
}

TEST(NpsAuvDynamics, LinearisedAtStraightFlightIsTheLinearModel) {
  // Central differences of the nonlinear derivative at straight flight, 1.5 m/s, against A and B of
  // build_lateral_model (paper Eq. 17) on the rows v, r, psi, p, phi. The cross-flow drag, Ixy p^2,
  // Iyz r^2 and the rudder's surge terms are quadratic and vanish there; epsilon is 0 at eta = 1.
  const MissionConfig mis = paper_mission();
  const NpsAuvModel m = build_nps_auv_model(mis.vehicle);
  const LateralModel lin = build_lateral_model(mis.vehicle, 1.5);
  const int to_nps[5] = {nps::kV, nps::kR, nps::kPsi, nps::kP, nps::kPhi};  // [v r psi p phi]
  const NpsState x0 = state(1.5, 0, 0, 0);
  const double h = 1e-6;
  auto f = [&](const NpsState& s, double delta) { return nps_auv_derivative(m, s, delta, 0, 0); };
  for (int col = 0; col < 5; ++col) {
    NpsState up = x0, down = x0;
    up(to_nps[col]) += h;
    down(to_nps[col]) -= h;
    const NpsState dcol = (f(up, 0) - f(down, 0)) / (2 * h);
    for (int row = 0; row < 5; ++row)
      EXPECT_NEAR(dcol(to_nps[row]), lin.A(row, col), 1e-6 + 1e-6 * std::abs(lin.A(row, col)))
          << "A(" << row << ", " << col << ")";
    EXPECT_NEAR(dcol(nps::kU), 0.0, 1e-7) << "surge couples to column " << col;
  }
  const NpsState db = (f(x0, h) - f(x0, -h)) / (2 * h);
  for (int row = 0; row < 5; ++row)
    EXPECT_NEAR(db(to_nps[row]), lin.B(row), 1e-7 + 1e-6 * std::abs(lin.B(row))) << "B(" << row << ")";
  EXPECT_NEAR(db(nps::kU), 0.0, 1e-7);
  // Surge: d(Xprop)/du = -2 r2 Cd0' U = -2 * 14396.13 * 0.00385 * 1.5 = -166.275 N s/m, over
  // M(u,u) = 6023.30 kg: u' = -0.027605 (u - 1.5), a 36 s time constant; no coupling to v, r, p, phi.
  NpsState up = x0, down = x0;
  up(nps::kU) += h;
  down(nps::kU) -= h;
  const NpsState du = (f(up, 0) - f(down, 0)) / (2 * h);
  EXPECT_NEAR(du(nps::kU), -0.027605, 2e-6);
  for (int row = 0; row < 5; ++row) EXPECT_NEAR(du(to_nps[row]), 0.0, 1e-7) << row;
}

namespace {

struct TurningCircle {
  double tactical_diameter_m = 0;  // lateral displacement when the heading has changed 180 deg
  double advance_m = 0;            // forward travel at 90 deg of heading change
  double steady_r_radps = 0;
  double steady_u_mps = 0;
  double steady_phi_rad = 0;
  double steady_diameter_m = 0;  // 2 u / |r| in the steady turn
};

// Full rudder from straight flight at 1.5 m/s heading +x, flown 400 s.
TurningCircle turning_circle(double rudder_rad, PlantModel model = PlantModel::kNonlinear) {
  MissionConfig mis = paper_mission();
  mis.plant.model = model;
  mis.plant.x0_m = mis.plant.y0_m = mis.plant.psi0_rad = 0;
  mis.plant.current.speed_mps = 0;
  VehicleSimulator sim(mis.vehicle, mis.plant);
  TurningCircle out;
  const double T = 0.1;
  double prev_turned = 0, prev_x = 0, prev_y = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step(rudder_rad, T);
    const VehicleTruth& t = sim.truth();
    const double turned = std::abs(t.lateral(kPsi));
    // Linear interpolation at the crossing of 90 and 180 deg.
    for (const double mark : {kPi / 2, kPi}) {
      if (prev_turned < mark && turned >= mark) {
        const double a = (mark - prev_turned) / (turned - prev_turned);
        if (mark == kPi) out.tactical_diameter_m = std::abs(prev_y + a * (t.y - prev_y));
        else out.advance_m = prev_x + a * (t.x - prev_x);
      }
    }
    prev_turned = turned;
    prev_x = t.x;
    prev_y = t.y;
  }
  const VehicleTruth& t = sim.truth();
  out.steady_r_radps = t.lateral(kR);
  out.steady_u_mps = t.u;
  out.steady_phi_rad = t.lateral(kPhi);
  out.steady_diameter_m = 2 * t.u / std::abs(t.lateral(kR));
  return out;
}

}  // namespace

// The figures docs/architecture.md quotes ("What each part computes", Vehicle): run this test with
// --gtest_filter and read its output line.
TEST(NpsAuvPlant, TurningCircleAtFullRudder) {
  const TurningCircle port = turning_circle(deg2rad(25));
  const TurningCircle starboard = turning_circle(deg2rad(-25));
  const TurningCircle linear = turning_circle(deg2rad(25), PlantModel::kLinear);
  std::printf(
      "turning circle, 25 deg rudder at 1.5 m/s: tactical diameter %.1f m, advance %.1f m, steady "
      "turn rate %.2f deg/s, steady speed %.3f m/s (%.0f %% loss), steady diameter %.1f m, heel %.2f deg; "
      "starboard: tactical diameter %.1f m, r %.2f deg/s, u %.3f m/s; linear plant: tactical diameter "
      "%.1f m, r %.2f deg/s\n",
      port.tactical_diameter_m, port.advance_m, rad2deg(port.steady_r_radps), port.steady_u_mps,
      100 * (1 - port.steady_u_mps / 1.5), port.steady_diameter_m, rad2deg(port.steady_phi_rad),
      starboard.tactical_diameter_m, rad2deg(starboard.steady_r_radps), starboard.steady_u_mps,
      linear.tactical_diameter_m, rad2deg(linear.steady_r_radps));
  // Bounds around the measured figures (docs/architecture.md: 26.1 m, 20.4 m, -4.01 deg/s,
  // 0.891 m/s): a sign or scaling error in a term moves them out. Positive rudder turns to port:
  // the yaw rate negative.
  EXPECT_NEAR(port.tactical_diameter_m, 26.1, 2.0);
  EXPECT_NEAR(port.advance_m, 20.4, 2.0);
  EXPECT_NEAR(rad2deg(port.steady_r_radps), -4.01, 0.3);
  // Speed loss in the turn (about 40 %): the point of the surge dynamics.
  EXPECT_NEAR(port.steady_u_mps, 0.891, 0.03);
  EXPECT_LT(std::abs(port.steady_phi_rad), deg2rad(5));
  // The linear model's turning diameter does not depend on the speed (r scales with U): the nonlinear
  // one is wider through the cross-flow drag, and turns slower as it slows down.
  EXPECT_GT(port.tactical_diameter_m, linear.tactical_diameter_m + 1.0);  // 26.1 against 24.0 m
  EXPECT_LT(std::abs(port.steady_r_radps), 0.7 * std::abs(linear.steady_r_radps));
  // The products of inertia Ixy, Iyz are the only terms not mirror-symmetric: the two sides agree closely.
  EXPECT_NEAR(starboard.tactical_diameter_m, port.tactical_diameter_m, 0.01 * port.tactical_diameter_m);
  EXPECT_NEAR(starboard.steady_r_radps, -port.steady_r_radps, 0.01 * std::abs(port.steady_r_radps));
  EXPECT_NEAR(starboard.steady_u_mps, port.steady_u_mps, 1e-3);
}

TEST(NpsAuvPlant, StraightFlightStaysAtTheDesignSpeed) {
  // The shaft speed is set for eta = 1 at speed_mps: with the rudder neutral nothing moves but x.
  MissionConfig mis = paper_mission();
  mis.plant.model = PlantModel::kNonlinear;
  mis.plant.x0_m = mis.plant.y0_m = mis.plant.psi0_rad = 0;
  VehicleSimulator sim(mis.vehicle, mis.plant);
  for (int k = 0; k < 100; ++k) sim.step(0.0, 0.5);
  const VehicleTruth& t = sim.truth();
  EXPECT_NEAR(t.u, 1.5, 1e-9);
  EXPECT_NEAR(t.x, 75.0, 1e-6);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(t.lateral(i), 0.0, 1e-12) << i;
}

TEST(NpsAuvPlant, PublishesTheDynamicSpeedAndReportsADivergedIntegration) {
  MissionConfig mis = paper_mission();
  mis.plant.model = PlantModel::kNonlinear;
  {
    PlantLogic p(mis, 1.5 * mis.sample_period_s);
    msg::RudderCommand c;
    c.vehicle_id(mis.vehicle_id);
    c.delta(deg2rad(25));
    for (std::uint64_t k = 0; k < 120; ++k) {  // 60 s of a hard turn
      c.seq(k);
      ASSERT_TRUE(p.advance(&c).empty());
    }
    EXPECT_LT(p.state().u(), 1.2);  // slowed in the turn (the linear plant would publish 1.5)
    EXPECT_GT(p.state().u(), 0.8);
  }
  // One RK4 step of 10 s is far outside its stability region for the roll and sway-yaw modes: the
  // state blows up and the plant says so instead of publishing it.
  mis.sample_period_s = 10.0;
  mis.plant.inner_steps = 1;
  PlantLogic p(mis, 1.5 * mis.sample_period_s);
  msg::RudderCommand c;
  c.vehicle_id(mis.vehicle_id);
  c.delta(deg2rad(25));
  std::string fault;
  for (std::uint64_t k = 0; k < 50 && fault.empty(); ++k) {
    c.seq(k);
    fault = p.advance(&c);
  }
  EXPECT_NE(fault.find("the simulated state is"), std::string::npos) << fault;
}

namespace {

using auv::test::read_text;
using auv::test::replaced;
using auv::test::TempFile;

// The paper mission with plant.model set as given, its vehicle and model paths made absolute.
std::string paper_mission_text(const std::string& model_line) {
  return auv::test::absolute_references(
      replaced(auv::test::mission_text("cable_tracking_paper"), "  model: linear ", model_line));
}

}  // namespace

TEST(NpsAuvConfig, PlantModelIsReadAndRequired) {
  EXPECT_EQ(paper_mission().plant.model, PlantModel::kLinear);
  const TempFile nonlinear(paper_mission_text("  model: nonlinear "));
  const MissionConfig m = load_mission(nonlinear.path());
  EXPECT_EQ(m.plant.model, PlantModel::kNonlinear);
  ASSERT_TRUE(m.vehicle.nonlinear.has_value());
  EXPECT_DOUBLE_EQ(m.vehicle.nonlinear->xudot, -7.6e-3);
  EXPECT_DOUBLE_EQ(m.vehicle.nonlinear->cd0, 0.00385);
  EXPECT_DOUBLE_EQ(m.vehicle.nonlinear->advance_m_per_rad, 0.012);
  EXPECT_DOUBLE_EQ(m.vehicle.nonlinear->iyz_kgm2, -13.58);

  const TempFile missing(paper_mission_text("  # model: linear "));
  try {
    load_mission(missing.path());
    ADD_FAILURE() << "a mission without plant.model loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "plant.model");
  }
  const TempFile wrong(paper_mission_text("  model: nonlinar "));
  try {
    load_mission(wrong.path());
    ADD_FAILURE() << "plant.model: nonlinar loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "plant.model");
  }
}

TEST(NpsAuvConfig, NonlinearPlantNeedsTheVehiclesNonlinearSection) {
  // The vehicle file without its nonlinear section still loads (linear plant only)...
  const std::string vehicle = read_text(kRepo + "/config/vehicles/nps_auv.yaml");
  const auto at = vehicle.find("\nnonlinear:");
  ASSERT_NE(at, std::string::npos);
  const TempFile linear_only(vehicle.substr(0, at + 1));
  EXPECT_FALSE(load_vehicle(linear_only.path()).nonlinear.has_value());
  const TempFile linear_mission(
      replaced(paper_mission_text("  model: linear "), kRepo + "/config/vehicles/nps_auv.yaml", linear_only.path()));
  EXPECT_FALSE(load_mission(linear_mission.path()).vehicle.nonlinear.has_value());
  // ...but a mission asking for the nonlinear plant with it fails, naming the vehicle file and key.
  const TempFile mission(
      replaced(paper_mission_text("  model: nonlinear "), kRepo + "/config/vehicles/nps_auv.yaml", linear_only.path()));
  try {
    load_mission(mission.path());
    ADD_FAILURE() << "the nonlinear plant loaded without the vehicle's nonlinear coefficients";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), linear_only.path());
    EXPECT_EQ(e.key_path(), "nonlinear");
    EXPECT_NE(e.reason().find("plant.model: nonlinear"), std::string::npos) << e.what();
  }
  // A nonlinear section missing one coefficient names it.
  const TempFile partial(replaced(vehicle, "  cd0: 0.00385\n", ""));
  try {
    load_vehicle(partial.path());
    ADD_FAILURE() << "a nonlinear section without cd0 loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "nonlinear.cd0");
  }
}
