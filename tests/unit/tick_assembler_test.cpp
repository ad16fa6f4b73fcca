// The recorder's rules (TickAssembler), rule by rule, with time as an argument.
#include <gtest/gtest.h>

#include "auv/common/angles.hpp"
#include "tick_assembler.hpp"

using namespace auv;
using namespace auv::recorder;

namespace {

AssemblerParams params() {
  AssemblerParams p;
  p.vehicle_id = 1;
  p.sample_period_s = 0.5;
  p.grace_s = 1.0;
  p.skip_after = 50;
  p.stall_timeout_s = 10;
  p.startup_timeout_s = 30;
  p.max_speed_mps = 5;
  p.max_turn_rate_radps = deg2rad(60);
  return p;
}

msg::VehicleState state(std::uint64_t seq, double x = 0, std::uint32_t vehicle = 1) {
  msg::VehicleState s;
  s.vehicle_id(vehicle);
  s.seq(seq);
  s.stamp(0.5 * static_cast<double>(seq));
  s.x(x);
  return s;
}

// All four samples of tick seq from writer 7, at time t; the vehicle 0.75 m further each tick.
void feed_tick(TickAssembler& a, std::uint64_t seq, double t, bool complete = false, bool with_rudder = true) {
  a.on_state(state(seq, 0.75 * static_cast<double>(seq)), 7, t, 0);
  msg::TargetContact c;
  c.vehicle_id(1);
  c.seq(seq);
  a.on_contact(c);
  msg::HeadingReference r;
  r.vehicle_id(1);
  r.seq(seq);
  r.mission_complete(complete);
  a.on_ref(r);
  if (with_rudder) {
    msg::RudderCommand u;
    u.vehicle_id(1);
    u.seq(seq);
    a.on_rudder(u, 0);
  }
}

}  // namespace

TEST(TickAssembler, ATickIsWrittenOnceTheNextStateIsIn) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0);
  EXPECT_TRUE(a.take_final_rows(0.0).empty());  // tick 0 may still change: the plant has not moved on
  feed_tick(a, 1, 0.001);
  const auto rows = a.take_final_rows(0.001);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].record.state.seq(), 0u);
  EXPECT_EQ(rows[0].record.missing, 0u);
  feed_tick(a, 2, 0.002, true);
  const auto end = a.take_final_rows(0.002);
  ASSERT_EQ(end.size(), 2u);  // tick 1, and the last tick (mission_complete) at once
  EXPECT_TRUE(a.complete());
}

TEST(TickAssembler, AMissingSampleIsFlaggedAfterTheGrace) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0, false, false);  // no rudder for tick 0
  feed_tick(a, 1, 0.1);
  EXPECT_TRUE(a.take_final_rows(0.5).empty());  // within the grace: it may still come
  const auto rows = a.take_final_rows(1.2);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].record.missing, kMissingRudder);
}

TEST(TickAssembler, ATickWithAStateIsWrittenNotSkippedWhenLaterTicksRunAhead) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0, false, false);  // rudder lost with its writer
  for (std::uint64_t k = 1; k <= 51; ++k) feed_tick(a, k, 0.001 * static_cast<double>(k));
  const auto rows = a.take_final_rows(0.06);  // long before the grace
  ASSERT_GE(rows.size(), 1u);
  EXPECT_EQ(rows[0].record.state.seq(), 0u);
  EXPECT_EQ(rows[0].record.missing, kMissingRudder);
  EXPECT_EQ(a.skipped(), 0u);
}

TEST(TickAssembler, ATickWhoseStateNeverCameIsSkipped) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0);
  feed_tick(a, 1, 0.0);
  a.take_final_rows(0.0);
  // tick 2's state never comes; ticks 3..53 do
  for (std::uint64_t k = 3; k <= 53; ++k) feed_tick(a, k, 0.001 * static_cast<double>(k));
  const auto rows = a.take_final_rows(0.1);
  EXPECT_EQ(a.skipped(), 1u);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[1].record.state.seq(), 3u);  // 1, then 3: 2 is announced as skipped
  EXPECT_EQ(a.take_skipped_announcements(), std::vector<std::uint64_t>{2});
}

TEST(TickAssembler, AStateGoingBackEndsTheLog) {
  TickAssembler a(params());
  for (std::uint64_t k = 0; k < 5; ++k) feed_tick(a, k, 0.0);
  a.take_final_rows(0.0);
  a.on_state(state(0), 7, 0.1, 0);  // the same writer starts over at tick 0
  EXPECT_NE(a.failure().find("went back from tick 3 to tick 0"), std::string::npos) << a.failure();
  EXPECT_TRUE(a.take_final_rows(0.2).empty());
}

TEST(TickAssembler, TheLastWrittenTickResentUnchangedIsNotAFlightStartingOver) {
  // Under packet loss the plant's repeated state of the tick in hand can arrive after the next
  // one: the same sample again, not a new flight. A changed one still is.
  TickAssembler a(params());
  for (std::uint64_t k = 0; k < 5; ++k) feed_tick(a, k, 0.0);
  ASSERT_EQ(a.take_final_rows(0.0).size(), 4u);  // ticks 0..3
  a.on_state(state(3, 0.75 * 3), 7, 0.1, 0);
  EXPECT_EQ(a.failure(), "");
  feed_tick(a, 5, 0.2);
  EXPECT_EQ(a.take_final_rows(0.2).size(), 1u);  // tick 4, once
  a.on_state(state(4, 99.0), 7, 0.3, 0);         // tick 4 again, but another state
  EXPECT_NE(a.failure().find("went back from tick 4 to tick 4"), std::string::npos) << a.failure();
}

TEST(TickAssembler, ASampleOfALaterTickBeforeTheFirstStateDoesNotStartTheLogThere) {
  // Under packet loss at the start (FaultLossNetns): the MPC, with no state since tick 0, sends its
  // vehicle-missing failsafe for tick 1 while the plant still repeats tick 0. The log starts at the
  // vehicle's first state, not at the first sample of any topic: tick 0 is the flight's start.
  TickAssembler a(params());
  msg::RudderCommand failsafe;
  failsafe.vehicle_id(1);
  failsafe.seq(1);
  failsafe.failsafe(true);
  a.on_rudder(failsafe, 0);
  EXPECT_TRUE(a.take_final_rows(0.0).empty());
  feed_tick(a, 0, 0.1);
  EXPECT_EQ(a.failure(), "");
  feed_tick(a, 1, 0.2);
  const auto rows = a.take_final_rows(0.2);
  EXPECT_EQ(a.failure(), "");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].record.state.seq(), 0u);
}
TEST(TickAssembler, ANewSourceIsFlaggedOnceAndTwoSourcesEndTheLog) {
  TickAssembler a(params());
  for (std::uint64_t k = 0; k < 3; ++k) feed_tick(a, k, 0.0);
  a.take_final_rows(0.0);
  a.on_state(state(3, 2.25), 9, 0.1, 0);  // a restarted vehicle side goes on from tick 3
  const auto rows = a.take_final_rows(0.1);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(a.discontinuities(), 1u);
  EXPECT_TRUE(a.failure().empty());
  a.on_state(state(4, 3.0), 7, 0.2, 0);  // and the first writer is back: two sources
  EXPECT_NE(a.failure().find("more than one writer"), std::string::npos) << a.failure();
}

TEST(TickAssembler, AJumpNoVehicleCanMakeIsFlagged) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0);
  a.on_state(state(1, 500.0), 7, 0.1, 0);  // 500 m in half a second
  feed_tick(a, 2, 0.2);
  feed_tick(a, 3, 0.3);
  const auto rows = a.take_final_rows(2.0);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].record.discontinuity & kJump, kJump);
  EXPECT_EQ(a.take_discontinuity_notes().size(), 2u);  // there, and back
}

TEST(TickAssembler, StallAndStartUpTimeouts) {
  TickAssembler quiet(params());
  quiet.check_stall(0.0);
  quiet.check_stall(39.0);
  EXPECT_TRUE(quiet.failure().empty());  // 30 s start-up + 10 s stall not yet over
  quiet.check_stall(40.5);
  EXPECT_NE(quiet.failure().find("no auv/state of vehicle 1 within 40 s"), std::string::npos) << quiet.failure();

  TickAssembler stalled(params());
  feed_tick(stalled, 0, 0.0);
  stalled.check_stall(11.0);
  EXPECT_TRUE(stalled.failure().empty());  // the vehicle side's own 10 s go first
  stalled.check_stall(12.5);
  EXPECT_NE(stalled.failure().find("no new auv/state for 12 s after tick 0"), std::string::npos) << stalled.failure();
}

TEST(TickAssembler, OtherVehiclesAndFlaggedStatesDoNotGetIn) {
  TickAssembler a(params());
  a.on_state(state(0, 0.0, 2), 7, 0.0, 0);  // vehicle 2
  EXPECT_EQ(a.foreign_samples(), 1u);
  feed_tick(a, 0, 0.0);
  msg::VehicleState forged = state(0, 99.0);
  forged.status(msg::STATUS_IMPLAUSIBLE);
  a.on_state(forged, 7, 0.0, 0);  // flagged by the bridge: never displaces the valid one
  feed_tick(a, 1, 0.0);
  const auto rows = a.take_final_rows(0.0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].record.state.x(), 0.0);
}

TEST(TickAssembler, TheRowShowsTheCommandTheVehicleSideApplied) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0, false, false);
  msg::RudderCommand first, second;
  first.vehicle_id(1);
  first.seq(0);
  first.delta(0.1);
  second = first;
  second.delta(-0.2);
  a.on_rudder(first, 10, /*writer=*/7);
  a.on_rudder(second, 20, /*writer=*/9);  // a second MPC's, later
  msg::VehicleState next = state(1, 0.75);
  next.applied_seq(0);
  next.applied_writer(9);  // the vehicle side says writer 9's flew
  a.on_state(next, 7, 0.1, 0);
  const auto rows = a.take_final_rows(0.1);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].record.rudder.delta(), -0.2);
  EXPECT_EQ(rows[0].timing.rudder_writer, 9u);
  EXPECT_EQ(rows[0].timing.rudder_rx_ns, 20);
}

TEST(TickAssembler, AnAppliedCommandThatNeverReachedTheRecorderIsMissing) {
  TickAssembler a(params());
  feed_tick(a, 0, 0.0);  // writer 1's command
  msg::VehicleState next = state(1, 0.75);
  next.applied_seq(0);
  next.applied_writer(42);  // applied: a writer whose sample the recorder never got
  a.on_state(next, 7, 0.1, 0);
  const auto rows = a.take_final_rows(1.5);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].record.missing, kMissingRudder);
}
