// The consumers of auv_bridge's STATUS_IMPLAUSIBLE flag: guidance and the MPC never take a flagged
// state as valid (and count it as rejected), whatever else the state holds.
#include <gtest/gtest.h>

#include "auv/common/mission_config.hpp"
#include "guidance_logic.hpp"
#include "mpc_logic.hpp"

using namespace auv;

namespace {

MissionConfig mission() {
  return load_mission(std::string(AUV_SOURCE_DIR) + "/config/missions/cable_tracking_paper.yaml");
}

msg::VehicleState state(std::uint32_t status) {
  msg::VehicleState s;
  s.vehicle_id(1);
  s.seq(3);
  s.x(10);
  s.y(200);
  s.psi(0.1);
  s.u(1.5);
  s.r(0.01);
  s.rudder(0.02);
  s.status(status);
  return s;
}

}  // namespace

TEST(ImplausibleFlag, GuidanceRejectsAFlaggedStateAndCountsIt) {
  guidance::GuidanceLogic g(mission());
  EXPECT_TRUE(g.valid(state(msg::STATUS_HARDWARE)));
  EXPECT_TRUE(g.valid(state(msg::STATUS_HARDWARE | msg::STATUS_FAILSAFE_RUDDER | msg::STATUS_LINK_LOST)));
  EXPECT_FALSE(g.valid(state(msg::STATUS_HARDWARE | msg::STATUS_IMPLAUSIBLE)));
  EXPECT_EQ(g.rejected(), 1u);
}

TEST(ImplausibleFlag, MpcRejectsAFlaggedStateAndCountsIt) {
  mpc::MpcLogic m(mission());
  EXPECT_TRUE(m.valid(state(msg::STATUS_HARDWARE)));
  EXPECT_FALSE(m.valid(state(msg::STATUS_IMPLAUSIBLE)));
  EXPECT_EQ(m.rejected(), 1u);
}
