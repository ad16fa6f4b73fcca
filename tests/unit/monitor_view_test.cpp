// auv_monitor's core: per-vehicle aggregation of the samples (track, cable, heading against
// reference, rudder, flags, cost ratio, tick rate, silence, a new flight) and the snapshot the page
// draws. Receive times are arguments, so every rule is checked without a clock.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auv/common/json.hpp"
#include "fleet_view.hpp"

namespace mon = auv::monitor;

namespace {
auv::msg::VehicleState state(std::uint32_t id, std::uint64_t seq, double x, double y, std::uint32_t status = 0) {
  auv::msg::VehicleState s;
  s.vehicle_id(id);
  s.seq(seq);
  s.stamp(0.5 * static_cast<double>(seq));
  s.x(x);
  s.y(y);
  s.psi(0.1);
  s.status(status);
  return s;
}
auv::msg::RudderCommand rudder(std::uint32_t id, std::uint64_t seq, double cost, double optimal) {
  auv::msg::RudderCommand r;
  r.vehicle_id(id);
  r.seq(seq);
  r.delta(0.2);
  r.cost(cost);
  r.optimal_cost(optimal);
  return r;
}
// The snapshot, parsed (it must be valid JSON), and one vehicle of it by id.
auv::Json snapshot(const mon::FleetView& view, double now_s) { return auv::Json::parse(view.snapshot_json(now_s)); }
auv::Json vehicle(const auv::Json& snap, std::uint32_t id) {
  for (const auto& v : snap["vehicles"])
    if (v["id"] == id) return v;
  ADD_FAILURE() << "no vehicle " << id << " in " << snap.dump();
  return auv::Json::object();
}
}  // namespace

TEST(MonitorView, VehiclesAreKeptApartByTheirId) {
  mon::FleetView view;
  view.on_state(state(1, 0, 0, 200), 10.0);
  view.on_state(state(2, 0, 50, -50), 10.0);
  view.on_state(state(1, 1, 0.75, 200), 10.5);
  ASSERT_NE(view.vehicle(1), nullptr);
  ASSERT_NE(view.vehicle(2), nullptr);
  EXPECT_EQ(view.vehicle(1)->track.points().size(), 2u);
  EXPECT_EQ(view.vehicle(2)->track.points().size(), 1u);
  EXPECT_EQ(view.vehicle(1)->state->seq(), 1u);
  const auv::Json j = snapshot(view, 10.6);
  ASSERT_EQ(j["vehicles"].size(), 2u) << j.dump();
  EXPECT_EQ(j["vehicles"][0].begin().key(), "id");  // the keys in the order they are written
  EXPECT_EQ(j["vehicles"][0]["id"], 1);
  EXPECT_EQ(j["vehicles"][0]["silent"], false);
  EXPECT_EQ(j["vehicles"][1]["id"], 2);
  EXPECT_EQ(vehicle(j, 1)["track"], auv::Json::parse("[[0, 200], [0.75, 200]]")) << j.dump();
}

TEST(MonitorView, TickRateFromReceiveTimes) {
  mon::FleetView view;
  for (int k = 0; k <= 10; ++k) view.on_state(state(1, k, k, 0), 100.0 + 0.5 * k);  // realtime: 2 Hz
  EXPECT_NEAR(view.tick_rate_hz(*view.vehicle(1)), 2.0, 1e-9);
  mon::FleetView fast;
  for (int k = 0; k <= 100; ++k) fast.on_state(state(1, k, k, 0), 100.0 + 0.0005 * k);  // lockstep
  EXPECT_NEAR(fast.tick_rate_hz(*fast.vehicle(1)), 2000.0, 1e-6);
  mon::FleetView one;
  one.on_state(state(1, 0, 0, 0), 1.0);
  EXPECT_EQ(one.tick_rate_hz(*one.vehicle(1)), 0.0);
}

TEST(MonitorView, ASilentVehicleIsShownSilent) {
  mon::MonitorParams p;
  p.silence_s = 2.0;
  mon::FleetView view(p);
  view.on_state(state(3, 5, 0, 0), 50.0);
  EXPECT_FALSE(view.silent(*view.vehicle(3), 51.9));
  EXPECT_TRUE(view.silent(*view.vehicle(3), 52.1));
  EXPECT_EQ(vehicle(snapshot(view, 53.0), 3)["silent"], true);
  EXPECT_EQ(vehicle(snapshot(view, 53.0), 3)["age_s"], 3.0);
  // A vehicle heard of only by its rudder commands has no state: silent, no position.
  view.on_rudder(rudder(4, 0, 1, 1), 53.0);
  EXPECT_TRUE(view.silent(*view.vehicle(4), 53.0));
  EXPECT_EQ(vehicle(snapshot(view, 53.0), 4)["silent"], true);
  EXPECT_TRUE(vehicle(snapshot(view, 53.0), 4)["age_s"].is_null());
}

TEST(MonitorView, HeadingAgainstReferenceAndRudderAgainstLimits) {
  mon::FleetView view;
  view.on_state(state(1, 7, 0, 0), 1.0);
  auv::msg::HeadingReference ref;
  ref.vehicle_id(1);
  ref.seq(7);
  ref.psi_ref(-3.1);  // the error wraps: -3.1 - 0.1 = -3.2 rad is +3.08 rad the short way
  ref.mode(auv::msg::MODE_PURSUIT_BIASED);
  view.on_ref(ref, 1.0);
  view.on_rudder(rudder(1, 7, 2.5, 2.0), 1.0);
  const auto* v = view.vehicle(1);
  ASSERT_EQ(v->history.size(), 1u);
  EXPECT_DOUBLE_EQ(v->history.back().psi_ref, -3.1);
  EXPECT_DOUBLE_EQ(v->history.back().delta, 0.2);
  const auv::Json j = vehicle(snapshot(view, 1.0), 1);
  const double wrapped = (-3.1 - 0.1 + 2 * M_PI) * 180 / M_PI;
  EXPECT_EQ(j["heading_error_deg"].get<double>(), wrapped);  // exact
  EXPECT_EQ(j["mode"], "pursuit_biased");
  EXPECT_DOUBLE_EQ(j["rudder_limit_deg"].get<double>(), 25);  // no mission: the paper's limit
  EXPECT_EQ(j["cost_ratio"], 1.25);
  EXPECT_EQ(j["cost_ratio_p50"], 1.25);
  // With a mission overlay: its limit and its waypoints.
  mon::MissionOverlay o;
  o.waypoints = {{0, 0}, {100, 50}};
  o.acceptance_radius_m = 10.6;
  o.rudder_limit_rad = 20 * M_PI / 180;
  o.mission = "waypoints";
  view.set_overlay(1, o);
  const auv::Json k = vehicle(snapshot(view, 1.0), 1);
  EXPECT_EQ(k["waypoints"], auv::Json::parse("[[0, 0], [100, 50]]")) << k.dump();
  EXPECT_EQ(k["acceptance_m"], 10.6);
  EXPECT_DOUBLE_EQ(k["rudder_limit_deg"].get<double>(), 20);
}

TEST(MonitorView, CostRatioNeedsAnOptimum) {
  EXPECT_FALSE(mon::cost_ratio(rudder(1, 0, 2, std::numeric_limits<double>::quiet_NaN())));  // solver: qp
  EXPECT_FALSE(mon::cost_ratio(rudder(1, 0, 2, 0)));
  EXPECT_DOUBLE_EQ(*mon::cost_ratio(rudder(1, 0, 3, 2)), 1.5);
  mon::FleetView view;
  view.on_rudder(rudder(1, 0, 1, 1), 0);
  view.on_rudder(rudder(1, 1, 3, 1), 0);
  view.on_rudder(rudder(1, 2, 2, 1), 0);
  EXPECT_EQ(vehicle(snapshot(view, 0), 1)["cost_ratio"], 2.0);
  EXPECT_EQ(vehicle(snapshot(view, 0), 1)["cost_ratio_p50"], 2.0);
}

TEST(MonitorView, StatusFlagsAndFailsafe) {
  EXPECT_EQ(mon::status_flags(auv::msg::STATUS_FAILSAFE_RUDDER | auv::msg::STATUS_LINK_LOST),
            (std::vector<std::string>{"failsafe_rudder", "link_lost"}));
  mon::FleetView view;
  view.on_state(state(1, 0, 0, 0, auv::msg::STATUS_FAILSAFE_RUDDER | auv::msg::STATUS_RUDDER_SATURATED), 0);
  auto r = rudder(1, 0, 1, 1);
  r.failsafe(true);
  view.on_rudder(r, 0);
  const auv::Json j = vehicle(snapshot(view, 0), 1);
  EXPECT_EQ(j["flags"], auv::Json::parse(R"(["failsafe_rudder", "rudder_saturated"])"));
  EXPECT_EQ(j["command_failsafe"], true);
}

TEST(MonitorView, CableFromValidEchoesOnly) {
  mon::FleetView view;
  auv::msg::TargetContact t;
  t.vehicle_id(1);
  t.x(5);
  t.y(10);
  t.valid(true);
  view.on_target(t, 0);
  t.x(6);
  t.valid(false);  // no echo this tick: x, y are the last echo, not a new point
  view.on_target(t, 0);
  EXPECT_EQ(view.vehicle(1)->cable.points().size(), 1u);
}

TEST(MonitorView, ANewFlightRestartsTheDrawingAndRepeatsAreIgnored) {
  mon::FleetView view;
  for (int k = 0; k < 5; ++k) view.on_state(state(1, k, k, 0), k);
  view.on_state(state(1, 4, 4, 0), 5);  // the same tick again (a transient-local repeat)
  EXPECT_EQ(view.vehicle(1)->track.points().size(), 5u);
  view.on_state(state(1, 0, 100, 100), 6);  // tick 0 again: a new flight
  EXPECT_EQ(view.vehicle(1)->track.points().size(), 1u);
  EXPECT_EQ(view.vehicle(1)->restarts, 1u);
}

TEST(MonitorView, LongTracksAreThinnedNotCut) {
  mon::ThinnedTrack t(100);
  for (int k = 0; k < 10000; ++k) t.add(k, 0);
  EXPECT_LT(t.points().size(), 100u);
  EXPECT_GT(t.points().size(), 25u);
  EXPECT_EQ(t.points().front().first, 0.0);                                           // the start is kept
  EXPECT_GT(t.points().back().first, 10000 - 2.0 * static_cast<double>(t.stride()));  // and the recent end
}

TEST(MonitorView, EventsAreKeptLastFew) {
  mon::FleetView view;
  for (int k = 0; k < 20; ++k) {
    auv::msg::MissionEvent e;
    e.vehicle_id(1);
    e.seq(k);
    e.source("auv_plant");
    e.severity(k == 19 ? auv::msg::EVENT_ABORT : auv::msg::EVENT_WARNING);
    e.code("stall");
    e.text("waits");
    view.on_event(e, 0);
  }
  EXPECT_EQ(view.vehicle(1)->events.size(), 8u);
  EXPECT_EQ(view.vehicle(1)->events.back().seq(), 19u);
  const auv::Json last = vehicle(snapshot(view, 0), 1)["events"].back();
  EXPECT_EQ(last["severity"], "abort");
  EXPECT_EQ(last["code"], "stall");
}
