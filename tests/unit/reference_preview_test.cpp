// The reference previewed over the horizon (mpc.reference_preview): the cost and the exact QP
// against the foreseen reference, guidance foreseeing a waypoint's turn, and what a mission or a
// peer may not ask of it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "guidance_core.hpp"
#include "mpc_controller.hpp"
#include "mpc_logic.hpp"
#include "mpc_problem.hpp"
#include "qp_solver.hpp"
#include "support/temp_mission.hpp"

using namespace auv;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;

mpc::MpcProblem problem() {
  const MissionConfig m = load_mission(kRepo + "/config/missions/waypoints.yaml");
  mpc::MpcProblem p = mpc::make_problem(mpc::discretise_zoh(m.mpc.model, 0.5), 15, 3, 1.0, 0.5, deg2rad(25.0), 0.1,
                                        0.01, 0.0, deg2rad(2.0));
  p.du_max = deg2rad(10.0);
  return p;
}
}  // namespace

TEST(ReferencePreview, AConstantPreviewIsTheReferenceShifted) {
  mpc::MpcProblem held = problem(), previewed = problem();
  held.psi_ref += 0.2;
  held.psi0 = held.psi_ref + wrap_pi(0.1 - held.psi_ref);
  previewed.ref_preview.assign(15, 0.2);
  const double u[3] = {0.05, -0.1, 0.02};
  EXPECT_NEAR(mpc::cost(previewed, u), mpc::cost(held, u), 1e-12);
  EXPECT_NEAR(mpc::solve_exact(previewed).cost, mpc::solve_exact(held).cost, 1e-12);
}

TEST(ReferencePreview, TheExactOptimumTurnsEarlyForATurnAhead) {
  mpc::MpcProblem flat = problem(), turn = problem();
  flat.psi0 = flat.psi_ref;  // on the reference
  turn.psi0 = turn.psi_ref;
  turn.ref_preview.assign(15, 0.0);
  for (int i = 8; i < 15; ++i)
    turn.ref_preview[static_cast<std::size_t>(i)] = deg2rad(-40.0);  // a turn to port in 4.5 s
  const mpc::QpResult q = mpc::solve_exact(turn);
  EXPECT_NEAR(q.cost, mpc::cost(turn, q.u.data()), 1e-9);  // the QP's cost is the problem's
  // A turn to port is a positive rudder (the vehicle's convention); none without the preview.
  EXPECT_GT(q.u(0), deg2rad(0.5));
  EXPECT_LT(std::abs(mpc::solve_exact(flat).u(0) - flat.u_prev), deg2rad(0.5));
}

TEST(ReferencePreview, GuidanceForeseesTheTurnAtTheCircleAndNothingOnTheLastLeg) {
  GuidanceParams p;
  p.law = GuidanceLaw::kWaypoints;
  p.waypoints = {{0, 0}, {100, 0}, {100, 100}};  // north, then east
  p.acceptance_radius_m = 10;
  p.steering = Steering::kLos;
  p.lookahead_m = 20;
  p.speed_through_water_mps = 1.5;
  p.preview_ticks = 15;
  guidance::Guidance g(p, 1000, 0.5);
  guidance::GuidanceInput in;
  in.seq = 0, in.psi = 0, in.u = 1.5;
  g.step(in);               // on waypoint 0: accepted
  in.seq = 1, in.x = 80.5;  // 9.5 m from the circle of waypoint 1 at 1.5 m/s: 12.7 ticks
  const guidance::GuidanceOutput out = g.step(in);
  ASSERT_EQ(out.preview.size(), 15u);
  for (std::size_t j = 0; j < 12; ++j) EXPECT_DOUBLE_EQ(out.preview[j], out.psi_ref) << j;  // k+1 .. k+12
  for (std::size_t j = 12; j < 15; ++j) EXPECT_NEAR(out.preview[j], kPi / 2, 1e-12) << j;   // the next leg's course
  in.seq = 2, in.x = 95, in.y = 0;  // waypoint 1 accepted: the last leg
  EXPECT_TRUE(g.step(in).preview.empty());
}

TEST(ReferencePreview, OnlyForWaypointLegsByLosAndAtMost32Ticks) {
  const auto error_of = [](const std::string& mission, const std::string& from, const std::string& to) {
    const auv::test::TempFile f(
        auv::test::absolute_references(auv::test::replaced(auv::test::mission_text(mission), from, to)));
    try {
      load_mission(f.path());
    } catch (const ConfigError& e) {
      return e.key_path() + ": " + e.reason();
    }
    return std::string("loaded");
  };
  EXPECT_NE(error_of("cable_tracking", "  rudder_rate_limit_deg_per_s: 20.0\n",
                     "  rudder_rate_limit_deg_per_s: 20.0\n  reference_preview: true\n")
                .find("mpc.reference_preview: guidance previews the reference of waypoint legs"),
            std::string::npos);
  EXPECT_NE(error_of("waypoints", "  prediction_horizon: 15 ", "  prediction_horizon: 40 ").find("at most 32 ticks"),
            std::string::npos);
  EXPECT_EQ(error_of("waypoints", "", ""), "loaded");
}

TEST(ReferencePreview, APeersNonFinitePreviewIsRejected) {
  mpc::MpcLogic logic(load_mission(kRepo + "/config/missions/waypoints.yaml"));
  msg::HeadingReference r;
  r.vehicle_id(1);
  r.psi_ref(0.1);
  r.psi_ref_preview({0.1, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(logic.why_rejected(r), "psi_ref_preview holds NaN or inf");
  r.psi_ref_preview({0.1, 0.2});
  EXPECT_EQ(logic.why_rejected(r), "");
}
