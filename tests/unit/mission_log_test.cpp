// The recorder's metrics: rudder statistics, cross-track MSE, offset error, waypoints, percentiles.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/json.hpp"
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

// The first value named key anywhere in metrics.json (depth first, in the order of the file).
const Json* find_key(const Json& j, const std::string& key) {
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == key) return &it.value();
      if (const Json* inner = find_key(it.value(), key)) return inner;
    }
  if (j.is_array())
    for (const Json& e : j)
      if (const Json* inner = find_key(e, key)) return inner;
  return nullptr;
}
double json_number(const std::string& json, const std::string& key) {
  const Json parsed = Json::parse(json);
  const Json* v = find_key(parsed, key);
  EXPECT_TRUE(v && v->is_number()) << key << " in " << json;
  return v && v->is_number() ? v->get<double>() : std::nan("");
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
  const std::string j = metrics.json({Outcome::kGoalReached, "test"}, 0);
  EXPECT_EQ(metrics.ticks(), 250u);
  EXPECT_NEAR(json_number(j, "mean"), 0.0, 1e-9);
  EXPECT_NEAR(json_number(j, "max_abs"), 10.0, 1e-9);
  EXPECT_NEAR(json_number(j, "std"), 10.0 * std::sqrt(250.0 / 249.0), 1e-6);  // sample std
  EXPECT_NEAR(json_number(j, "final"), 0.5, 1e-12);
  EXPECT_NEAR(json_number(j, "rms_last_100"), 0.5, 1e-12);
  // MSE over the biased ticks only: (100 * 9 + 100 * 0.25) / 200
  EXPECT_NEAR(json_number(j, "cross_track_mse_m2"), (900 + 25) / 200.0, 1e-9);
  EXPECT_EQ(Json::parse(j)["completed"], true);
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
  EXPECT_NEAR(json_number(metrics.json({}, 0), "failsafe_ticks"), 2, 0);
}

TEST(Outcome, CableGoalIsTheOffsetHeldOverTheLastHoldSeconds) {
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  m.goal.offset_tolerance_m = 1.0;
  m.goal.hold_s = 10.0;  // 20 ticks at T = 0.5 s
  Metrics held(m), late(m), lost(m);
  for (std::uint64_t k = 0; k < 100; ++k) {
    held.add(tick(k, 0, 1, k < 80 ? 5.0 : 0.9), {});  // within 1 m for the last 20 ticks
    late.add(tick(k, 0, 1, k < 81 ? 5.0 : 0.9), {});  // only for the last 19
    lost.add(tick(k, 0, k == 90 ? 3 : 1, 0.1), {});   // the target lost (hold mode) at tick 90
  }
  const MissionOutcome a = held.judge_end();
  EXPECT_EQ(a.outcome, Outcome::kGoalReached) << a.reason;
  const MissionOutcome b = late.judge_end();
  EXPECT_EQ(b.outcome, Outcome::kTickLimit) << b.reason;
  EXPECT_NE(b.reason.find("9.5 s"), std::string::npos) << b.reason;
  EXPECT_EQ(lost.judge_end().outcome, Outcome::kTickLimit);
  const std::string j = b.reason.empty() ? "" : late.json(b, 0);
  EXPECT_EQ(Json::parse(j)["outcome"], "tick_limit");
  EXPECT_EQ(Json::parse(j)["completed"], false);
}

TEST(Outcome, TicksAFloodCostAreInTheReason) {
  // The goal is judged as ever, and the reason says what a flood cost: the vehicle side's "flood"
  // events (one per tick lost), not another source's claim of one.
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  m.goal.hold_s = 10.0;
  Metrics metrics(m);
  for (std::uint64_t k = 0; k < 100; ++k) metrics.add(tick(k, 0, 1, 0.5), {});
  EXPECT_EQ(metrics.judge_end().reason.find("flood"), std::string::npos);
  msg::MissionEvent e;
  e.code("flood");
  e.severity(msg::EVENT_WARNING);
  e.source("auv_guidance");  // not the vehicle side: it does not say what reached the vehicle
  metrics.add_event(e);
  EXPECT_EQ(metrics.judge_end().reason.find("flood"), std::string::npos);
  e.source("auv_plant");
  metrics.add_event(e);
  metrics.add_event(e);
  const MissionOutcome o = metrics.judge_end();
  EXPECT_EQ(o.outcome, Outcome::kGoalReached) << o.reason;
  EXPECT_NE(o.reason.find("; 2 ticks lost to a flood"), std::string::npos) << o.reason;
  // The warnings are rate-limited: the plant's counter says how many ticks.
  msg::ProcessCounters c;
  c.source("auv_plant");
  msg::Counter k;
  k.name("flooded_ticks");
  k.value(5);
  c.counters().push_back(k);
  metrics.set_process_counters(c);
  EXPECT_NE(metrics.judge_end().reason.find("; 5 ticks lost to a flood"), std::string::npos);
}

TEST(Outcome, ATickWithoutAReferenceKeepsTheHoldOnlyIfTheVehicleCouldNotHaveLeftTheTolerance) {
  // Under packet loss a tick can end with no guidance answer at the recorder (FaultLossNetns: tick
  // 58 of 100, the vehicle 0.16 m off before and 0.09 m after). The tick says nothing about the
  // offset; it keeps the hold only if the last known |offset error| plus the distance the vehicle
  // moved since stays within the tolerance. The vehicle moves 0.75 m per tick here.
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  m.goal.offset_tolerance_m = 1.0;
  m.goal.hold_s = 25.0;  // 50 ticks
  auto fly = [&](double xte, std::vector<std::uint64_t> without_ref) {
    Metrics metrics(m);
    for (std::uint64_t k = 0; k < 100; ++k) {
      TickRecord t = tick(k, 0, 1, xte);
      t.state.x(0.75 * static_cast<double>(k));
      if (std::find(without_ref.begin(), without_ref.end(), k) != without_ref.end()) {
        t.missing = kMissingRef;
        t.ref.mode(3);
        t.ref.cross_track_error(std::nan(""));
      }
      metrics.add(t, {});
    }
    return metrics.judge_end();
  };
  const MissionOutcome bridged = fly(0.1, {58});  // 0.1 + 0.75 <= 1: it cannot have left
  EXPECT_EQ(bridged.outcome, Outcome::kGoalReached) << bridged.reason;
  EXPECT_NE(bridged.reason.find("1 tick without a reference"), std::string::npos) << bridged.reason;
  const MissionOutcome far = fly(0.5, {58});  // 0.5 + 0.75 > 1: it may have
  EXPECT_EQ(far.outcome, Outcome::kTickLimit) << far.reason;
  const MissionOutcome two = fly(0.1, {58, 59});  // 0.1 + 1.5 > 1
  EXPECT_EQ(two.outcome, Outcome::kTickLimit) << two.reason;
  const MissionOutcome last = fly(0.1, {99});  // the last tick without one: the same rule
  EXPECT_EQ(last.outcome, Outcome::kGoalReached) << last.reason;
  EXPECT_EQ(fly(0.1, {}).reason.find("without a reference"), std::string::npos);
}
TEST(Outcome, WaypointGoalIsEveryWaypoint) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/waypoints.yaml");
  const auto total = static_cast<std::uint32_t>(m.guidance.waypoints.size());
  Metrics all(m), some(m);
  for (std::uint64_t k = 0; k < 10; ++k) {
    TickRecord t = tick(k, 0, 2, 0);
    t.ref.waypoints_reached(k == 9 ? total : 2);
    all.add(t, {});
    t.ref.waypoints_reached(total - 1);
    some.add(t, {});
  }
  EXPECT_EQ(all.judge_end().outcome, Outcome::kGoalReached);
  const MissionOutcome o = some.judge_end();
  EXPECT_EQ(o.outcome, Outcome::kTickLimit);
  EXPECT_NE(o.reason.find(std::to_string(total - 1) + "/" + std::to_string(total) + " waypoints"), std::string::npos)
      << o.reason;
}

TEST(Outcome, ExitCodesAreDocumented) {
  EXPECT_EQ(exit_code(Outcome::kGoalReached), 0);
  EXPECT_EQ(exit_code(Outcome::kTickLimit), 3);
  EXPECT_EQ(exit_code(Outcome::kAborted), 4);
  EXPECT_STREQ(to_string(Outcome::kAborted), "aborted");
}

TEST(Metrics, EventsAndProcessCountersReachTheJson) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  Metrics metrics(m);
  msg::MissionEvent e;
  e.source("auv_plant");
  e.code("stall");
  e.severity(msg::EVENT_ABORT);
  e.text("no \"rudder\"");
  metrics.add_event(e);
  msg::ProcessCounters c;
  c.source("auv_mpc");
  c.seq(12);
  msg::Counter k;
  k.name("failsafe_commands");
  k.value(3);
  c.counters().push_back(k);
  metrics.set_process_counters(c);
  const std::string j = metrics.json({Outcome::kAborted, "auv_plant: no \"rudder\""}, 0);
  const Json parsed = Json::parse(j);
  EXPECT_EQ(parsed["events"]["auv_plant.stall"], 1) << j;
  EXPECT_EQ(parsed["processes"]["auv_mpc"], Json::parse(R"({"seq": 12, "final": false, "failsafe_commands": 3})")) << j;
  EXPECT_EQ(parsed["processes"]["auv_mpc"].dump(), R"({"seq":12,"final":false,"failsafe_commands":3})");  // in order
  EXPECT_EQ(parsed["reason"], "auv_plant: no \"rudder\"") << j;
}

namespace {
msg::ProcessCounters counters_of(const char* source, std::uint64_t seq, bool final_figures) {
  msg::ProcessCounters c;
  c.source(source);
  c.seq(seq);
  c.final_figures(final_figures);
  return c;
}
}  // namespace

// The figures a process publishes once a second carry the tick in hand, which it may not have
// answered yet (auv_bridge at the last tick of a realtime flight: ticks_answered one short). Only
// its final figures settle it; the recorder waits for those before it writes metrics.json.
TEST(Metrics, PeriodicCountersAtTheLastTickAreNotTheFinalFigures) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  Metrics metrics(m);
  metrics.set_process_counters(counters_of("auv_bridge", 23, false));
  metrics.set_process_counters(counters_of("auv_guidance", 23, true));
  EXPECT_EQ(metrics.counters_not_final(23, false), std::vector<std::string>{"auv_bridge"});
  metrics.set_process_counters(counters_of("auv_bridge", 23, true));
  EXPECT_TRUE(metrics.counters_not_final(23, false).empty());
  const std::string j = metrics.json({Outcome::kTickLimit, "ticks ran out"}, 0);
  EXPECT_EQ(Json::parse(j)["processes"]["auv_bridge"], Json::parse(R"({"seq": 23, "final": true})")) << j;
}

// After an abort the processes still flying publish no final figures: theirs at the last tick are
// the best there are. Behind it, they are not.
TEST(Metrics, AfterAnAbortCountersAtTheLastTickWillDo) {
  const MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  Metrics metrics(m);
  metrics.set_process_counters(counters_of("auv_mpc", 40, false));
  metrics.set_process_counters(counters_of("auv_plant", 39, false));
  EXPECT_EQ(metrics.counters_not_final(40, true), std::vector<std::string>{"auv_plant"});
  EXPECT_EQ(metrics.counters_not_final(40, false), (std::vector<std::string>{"auv_mpc", "auv_plant"}));
  const std::string j = metrics.json({Outcome::kAborted, "stall"}, 0);
  EXPECT_EQ(Json::parse(j)["processes"]["auv_plant"], Json::parse(R"({"seq": 39, "final": false})")) << j;
}

// A mission name and a reason with a quote, a backslash, a control character and bytes that are not
// UTF-8 (a name from a file): metrics.json is still valid JSON, the bad bytes replaced by U+FFFD.
TEST(Metrics, AnyNameGivesValidJson) {
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  m.name = "a\"b\\c\x01d\xff";
  Metrics metrics(m);
  metrics.add(tick(0, 1, 0, 1), {});
  const std::string j = metrics.json({Outcome::kAborted, "why \x80\n"}, 0);
  Json parsed;
  ASSERT_NO_THROW(parsed = Json::parse(j)) << j;
  EXPECT_EQ(parsed["mission"], "a\"b\\c\x01d\xef\xbf\xbd");
  EXPECT_EQ(parsed["reason"], "why \xef\xbf\xbd\n");
  EXPECT_EQ(parsed.begin().key(), "mission");          // the keys in the order they are written
  EXPECT_TRUE(parsed["rudder_deg"]["std"].is_null());  // one tick: no standard deviation, null
}
