// auv_monitor's rules besides the view (monitor_logic.hpp): when a snapshot goes out, and what a
// mission file adds to its vehicle.
#include <gtest/gtest.h>

#include "monitor_logic.hpp"

using namespace auv;
using namespace auv::monitor;

TEST(PublishCadence, AChangeAfterTheUpdatePeriodAndEverySecondAnyway) {
  PublishCadence c(0.25, 7, 100.0);
  EXPECT_FALSE(c.due(7, 100.5));  // nothing new, under a second
  EXPECT_FALSE(c.due(8, 100.2));  // new, but within the update period
  EXPECT_TRUE(c.due(8, 100.25));
  EXPECT_TRUE(c.due(7, 101.0));  // a second: the silence of a vehicle shows
  c.published(8, 101.0);
  EXPECT_FALSE(c.due(8, 101.5));
  EXPECT_TRUE(c.due(9, 101.3));
}

TEST(MissionOverlay, TheWaypointsRadiusRudderLimitAndName) {
  const MissionConfig m = load_mission(std::string(AUV_SOURCE_DIR) + "/config/missions/waypoints.yaml");
  const MissionOverlay o = mission_overlay(m);
  ASSERT_EQ(o.waypoints.size(), m.guidance.waypoints.size());
  ASSERT_FALSE(o.waypoints.empty());
  EXPECT_EQ(o.waypoints.front().first, m.guidance.waypoints.front().x_m);
  EXPECT_EQ(o.waypoints.back().second, m.guidance.waypoints.back().y_m);
  EXPECT_EQ(o.acceptance_radius_m, m.guidance.acceptance_radius_m);
  EXPECT_EQ(o.rudder_limit_rad, m.mpc.rudder_limit_rad);
  EXPECT_EQ(o.mission, m.name);
}
