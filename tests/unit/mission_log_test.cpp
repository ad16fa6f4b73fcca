// The recorder's metrics: rudder statistics, cross-track MSE, offset error, waypoints, percentiles.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "mission_log.hpp"

using namespace auv;
using namespace auv::recorder;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;

TickRecord tick(std::uint64_t seq, double rudder_deg, std::uint32_t mode, double xte) {
  TickRecord t;
  t.state.seq(seq);
  t.state.stamp(0.5 * static_cast<double>(seq));
  t.rudder.delta(deg2rad(rudder_deg));
  t.rudder.optimal_cost(std::nan(""));
  t.ref.mode(mode);
  t.ref.cross_track_error(xte);
  return t;
}

double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(json.substr(at + key.size() + 4));
}
}  // namespace

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2}, 50), 2.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 100), 4.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0), 1.0);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

TEST(Metrics, RudderStatisticsAndOffsetError) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  Metrics metrics(m);
  // 50 unbiased ticks, then 200 biased ones whose offset error decays to 0.5 m.
  for (std::uint64_t k = 0; k < 50; ++k) metrics.add(tick(k, k % 2 ? 10 : -10, 0, 100), {});
  for (std::uint64_t k = 50; k < 250; ++k) metrics.add(tick(k, k % 2 ? 10 : -10, 1, k < 150 ? 3.0 : 0.5), {});
  const std::string j = metrics.json(true, 0);
  EXPECT_EQ(metrics.ticks(), 250u);
  EXPECT_NEAR(json_number(j, "mean"), 0.0, 1e-9);
  EXPECT_NEAR(json_number(j, "max_abs"), 10.0, 1e-9);
  EXPECT_NEAR(json_number(j, "std"), 10.0 * std::sqrt(250.0 / 249.0), 1e-6);  // sample std
  EXPECT_NEAR(json_number(j, "final"), 0.5, 1e-12);
  EXPECT_NEAR(json_number(j, "rms_last_100"), 0.5, 1e-12);
  // MSE over the biased ticks only: (100 * 9 + 100 * 0.25) / 200
  EXPECT_NEAR(json_number(j, "cross_track_mse_m2"), (900 + 25) / 200.0, 1e-9);
  EXPECT_NE(j.find("\"completed\": true"), std::string::npos);
  EXPECT_NEAR(json_number(j, "mission_time_s"), 125.0, 1e-12);
}

TEST(Metrics, CountsFailsafeTicks) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  Metrics metrics(m);
  TickRecord t = tick(0, 0, 0, 0);
  metrics.add(t, {});
  t.rudder.failsafe(true);
  metrics.add(t, {});
  t.rudder.failsafe(false);
  t.state.status(msg::STATUS_FAILSAFE_RUDDER);
  metrics.add(t, {});
  EXPECT_NEAR(json_number(metrics.json(false, 0), "failsafe_ticks"), 2, 0);
}
