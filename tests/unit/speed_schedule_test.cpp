// The MPC's yaw model scheduled by speed (mpc.model_schedule): the interpolation, the shipped
// schedule read from the default missions, and a controller that answers at the measured speed
// with the model of that speed.
#include <gtest/gtest.h>

#include <string>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "mpc_controller.hpp"
#include "support/temp_mission.hpp"

using namespace auv;
using namespace auv::mpc;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;

YawModelParams at(double speed, double d, double f) {
  YawModelParams y;
  y.speed_mps = speed, y.d = d, y.f = f;
  return y;
}
}  // namespace

TEST(SpeedSchedule, LinearBetweenEntriesHeldBeyondTheEnds) {
  const std::vector<YawModelParams> s = {at(1.0, -0.2, -0.04), at(1.5, -0.26, -0.08), at(2.0, -0.33, -0.14)};
  const YawModelParams mid = scheduled_model(s, 1.25);
  EXPECT_DOUBLE_EQ(mid.d, -0.23);
  EXPECT_DOUBLE_EQ(mid.f, -0.06);
  EXPECT_DOUBLE_EQ(mid.b, 1.0);
  EXPECT_DOUBLE_EQ(scheduled_model(s, 1.5).d, -0.26);
  EXPECT_DOUBLE_EQ(scheduled_model(s, 0.4).d, -0.2);   // slower than the schedule: its first entry
  EXPECT_DOUBLE_EQ(scheduled_model(s, 2.6).f, -0.14);  // faster: its last
}

TEST(SpeedSchedule, TheDefaultMissionsScheduleFiveIdentifiedModels) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/waypoints.yaml");
  ASSERT_EQ(m.mpc.schedule.size(), 5u);
  for (std::size_t i = 0; i < m.mpc.schedule.size(); ++i)
    EXPECT_DOUBLE_EQ(m.mpc.schedule[i].speed_mps, 1.0 + 0.25 * static_cast<double>(i));
  // Identified, each at its own speed: faster is more rudder authority (|f| grows about as U^2).
  for (std::size_t i = 1; i < m.mpc.schedule.size(); ++i) EXPECT_LT(m.mpc.schedule[i].f, m.mpc.schedule[i - 1].f);
  EXPECT_DOUBLE_EQ(scheduled_model(m.mpc.schedule, 1.5).d, m.mpc.model.d);
  EXPECT_TRUE(load_mission(kRepo + "/config/missions/waypoints_paper.yaml").mpc.schedule.empty());
}

TEST(SpeedSchedule, TheControllerAnswersWithTheModelOfTheMeasuredSpeed) {
  MpcParams p = load_mission(kRepo + "/config/missions/waypoints.yaml").mpc;
  p.solver = SolverKind::kQp;
  MpcParams fixed_slow = p;
  fixed_slow.schedule.clear();
  fixed_slow.model = p.schedule.front();  // the 1.0 m/s model, no schedule
  MpcController scheduled(p, 0.5), slow(fixed_slow, 0.5),
      nominal(
          [&] {
            MpcParams n = p;
            n.schedule.clear();
            return n;
          }(),
          0.5);
  MpcInput in;
  in.psi = 0.0;
  in.psi_ref = deg2rad(20.0);
  in.u = 1.0;
  const double at_1 = scheduled.step(in).delta;
  EXPECT_DOUBLE_EQ(at_1, slow.step(in).delta);
  in.u = 1.5;
  const double at_15 = scheduled.step(in).delta;
  EXPECT_DOUBLE_EQ(at_15, nominal.step(in).delta);
  // Less authority at 1 m/s: more rudder for the same heading error.
  EXPECT_GT(std::abs(at_1), std::abs(at_15));
}

TEST(SpeedSchedule, ASpeedTwiceInTheScheduleIsAnError) {
  const auv::test::TempFile twice(auv::test::absolute_references(auv::test::replaced(
      auv::test::mission_text("waypoints"), "nps_auv_u1_0_nonlinear.yaml", "nps_auv_u1_5_nonlinear.yaml")));
  try {
    load_mission(twice.path());
    ADD_FAILURE() << "a schedule with 1.5 m/s twice loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.reason().find("a speed the schedule (with mpc.model) already has"), std::string::npos) << e.what();
    EXPECT_NE(e.key_path().find("model_schedule"), std::string::npos) << e.key_path();
  }
}
