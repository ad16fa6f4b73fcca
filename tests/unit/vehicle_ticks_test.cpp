// The vehicle side's tick protocol (VehicleTicks, AnswerWait) and the plant's command rules
// (PlantLogic::take): each rule of auv_plant, the emulator and auv_bridge, with time as an argument.
#include <gtest/gtest.h>

#include <string>

#include "auv/common/mission_config.hpp"
#include "plant_logic.hpp"
#include "vehicle_ticks.hpp"

using namespace auv;
using namespace auv::plant;

namespace {

TickRules lockstep(std::uint64_t ticks = 10) {
  TickRules r;
  r.realtime = false;
  r.period_s = 0.5;
  r.ticks = ticks;
  r.stall_timeout_s = 5.0;
  r.startup_timeout_s = 3.0;
  return r;
}

TickRules realtime(std::uint64_t ticks = 10) {
  TickRules r = lockstep(ticks);
  r.realtime = true;
  return r;
}

bool has_note(const TickActions& a, const std::string& code) {
  for (const Note& n : a.notes)
    if (n.code == code) return true;
  return false;
}

// Through the handshake (tick 0 out and answered at t0): the mission clock starts at t0.
VehicleTicks started(const TickRules& rules, double t0 = 10.0) {
  VehicleTicks t(rules, [] { return std::string("links"); });
  t.start(t0 - 0.1);
  t.answered(t0);
  return t;
}

}  // namespace

TEST(VehicleTicks, HandshakeSendsTickZeroAndResendsItEveryResendPeriod) {
  VehicleTicks t(lockstep());
  const TickActions a = t.start(0.0);
  EXPECT_TRUE(a.publish);
  EXPECT_FALSE(a.resend);
  EXPECT_EQ(t.phase(), VehicleTicks::Phase::kHandshake);
  EXPECT_FALSE(t.on_time(0.2).publish);
  const TickActions again = t.on_time(0.26);
  EXPECT_TRUE(again.publish && again.resend);
  EXPECT_FALSE(t.on_time(0.4).publish);  // the next re-send is 0.25 s after this one
  EXPECT_TRUE(t.on_time(0.52).resend);
  EXPECT_FALSE(t.mission_start_s());
}

TEST(VehicleTicks, HandshakeNotClosedWithinTheStartupTimeoutAbortsTheMission) {
  VehicleTicks t(lockstep(), [] { return std::string("auv/state readers: none"); });
  t.start(0.0);
  EXPECT_TRUE(t.on_time(2.9).notes.empty());
  const TickActions a = t.on_time(3.0);
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_TRUE(a.notes[0].abort());
  EXPECT_EQ(a.notes[0].code, "startup");
  EXPECT_NE(a.notes[0].text.find("auv/state readers: none"), std::string::npos);
  EXPECT_TRUE(a.done);
  EXPECT_EQ(t.phase(), VehicleTicks::Phase::kAborted);
}

TEST(VehicleTicks, PlantStartsTickZeroAfreshOnTheMissionClockOnceTheLoopCloses) {
  VehicleTicks t(lockstep());
  t.start(0.0);
  const TickActions a = t.answered(1.0);
  EXPECT_FALSE(a.fly);  // the handshake's answer is not flown: tick 0 starts again
  EXPECT_TRUE(a.publish && !a.resend);
  EXPECT_EQ(t.tick(), 0u);
  ASSERT_TRUE(t.mission_start_s());
  EXPECT_DOUBLE_EQ(*t.mission_start_s(), 1.0);
}

TEST(VehicleTicks, EmulatorFliesTheHandshakesAnswerAndPacesFromThere) {
  TickRules r = realtime();
  r.fly_handshake_answer = true;
  VehicleTicks t(r);
  t.start(0.0);
  const TickActions a = t.answered(1.0);
  EXPECT_TRUE(a.fly);
  EXPECT_FALSE(a.publish);  // tick 1 is due one period after the handshake closed
  EXPECT_EQ(t.tick(), 1u);
  EXPECT_DOUBLE_EQ(t.next_event_s(), 1.5);
  EXPECT_TRUE(t.on_time(1.5).publish);
}

TEST(VehicleTicks, LockstepFliesEachAnswerAndPublishesTheNextTickAtOnce) {
  VehicleTicks t = started(lockstep(3));
  TickActions a = t.answered(10.01);
  EXPECT_TRUE(a.fly && a.publish && !a.resend);
  EXPECT_EQ(t.tick(), 1u);
  a = t.answered(10.02);
  EXPECT_EQ(t.tick(), 2u);
  a = t.answered(10.03);  // the last tick
  EXPECT_TRUE(a.fly && a.done && !a.publish);
  EXPECT_TRUE(t.done());
  EXPECT_FALSE(t.answered(10.04).fly);  // nothing is flown after the end
}

TEST(VehicleTicks, LockstepWaitsResendingAndReportingUntilTheStall) {
  VehicleTicks t = started(lockstep());
  EXPECT_TRUE(t.on_time(10.25).resend);
  const TickActions report = t.on_time(11.0);
  ASSERT_TRUE(has_note(report, "waiting"));
  EXPECT_NE(report.notes[0].text.find("for 1 s (lockstep waits); links"), std::string::npos);
  EXPECT_FALSE(has_note(t.on_time(11.5), "waiting"));  // once per report period
  EXPECT_TRUE(has_note(t.on_time(12.0), "waiting"));
  EXPECT_TRUE(t.on_time(14.9).notes.empty() || !t.done());
  const TickActions stall = t.on_time(15.0);
  ASSERT_FALSE(stall.notes.empty());
  EXPECT_EQ(stall.notes.back().code, "stall");
  EXPECT_TRUE(stall.notes.back().abort());
  EXPECT_NE(stall.notes.back().text.find("mission.stall_timeout_s = 5 s (lockstep)"), std::string::npos);
  EXPECT_TRUE(stall.done);
}

TEST(VehicleTicks, LockstepNeverFliesATickWithoutItsAnswer) {
  VehicleTicks t = started(lockstep());
  for (double now = 10.0; now < 14.9; now += 0.01) EXPECT_FALSE(t.on_time(now).fly_missing);
  EXPECT_EQ(t.tick(), 0u);
  EXPECT_EQ(t.missed(), 0u);
}

TEST(VehicleTicks, RealtimePublishesEachTickAtItsTimeOnTheMissionClock) {
  VehicleTicks t = started(realtime());
  const TickActions a = t.answered(10.1);
  EXPECT_TRUE(a.fly);
  EXPECT_FALSE(a.publish);  // tick 1 is due at 10.5
  EXPECT_EQ(t.phase(), VehicleTicks::Phase::kPaced);
  EXPECT_DOUBLE_EQ(t.next_event_s(), 10.5);
  EXPECT_FALSE(t.on_time(10.49).publish);
  EXPECT_TRUE(t.on_time(10.503).publish);
  EXPECT_NEAR(t.max_lateness_s(), 0.003, 1e-9);
}

TEST(VehicleTicks, RealtimeTickWithoutAnswerByItsDeadlineFliesMissing) {
  VehicleTicks t = started(realtime());
  t.failsafe_offered(0);
  EXPECT_FALSE(t.on_time(10.497).fly_missing);  // the deadline is 2 ms before the next tick
  const TickActions a = t.on_time(10.498);
  EXPECT_TRUE(a.fly_missing);
  EXPECT_FALSE(a.fly);
  ASSERT_TRUE(has_note(a, "missed"));
  EXPECT_NE(a.notes[0].text.find("only the MPC's failsafe command"), std::string::npos);
  EXPECT_EQ(t.missed(), 1u);
  EXPECT_EQ(t.tick(), 1u);
}

TEST(VehicleTicks, ARealtimeTickLostWhileCommandsWereDroppedIsNamedAFlood) {
  // 37 commands the plant does not take (a writer not admitted, other ticks) came while tick 0
  // waited, and its own answer did not: the tick is lost to the flood, and said so.
  VehicleTicks t = started(realtime());
  t.command_dropped(30);
  t.command_dropped(7);
  TickActions a = t.on_time(10.498);
  ASSERT_TRUE(a.fly_missing);
  ASSERT_TRUE(has_note(a, "missed"));
  ASSERT_TRUE(has_note(a, "flood"));
  EXPECT_NE(a.notes[1].text.find("tick 0 had no command in time while 37 commands"), std::string::npos)
      << a.notes[1].text;
  EXPECT_EQ(t.flooded_ticks(), 1u);
  // Tick 1 lost without a dropped command: missed, not a flood.
  t.on_time(10.5);
  a = t.on_time(10.998);
  ASSERT_TRUE(has_note(a, "missed"));
  EXPECT_FALSE(has_note(a, "flood"));
  EXPECT_EQ(t.flooded_ticks(), 1u);
}

TEST(VehicleTicks, DroppedCommandsInATickThatWasAnsweredAreNoFlood) {
  VehicleTicks t = started(realtime());
  t.command_dropped(50);
  EXPECT_TRUE(t.answered(10.2).fly);  // the flood cost nothing: tick 0 was answered
  t.on_time(10.5);
  const TickActions a = t.on_time(10.998);  // tick 1 lost, nothing dropped since tick 0 closed
  ASSERT_TRUE(has_note(a, "missed"));
  EXPECT_FALSE(has_note(a, "flood"));
  EXPECT_EQ(t.flooded_ticks(), 0u);
}

TEST(VehicleTicks, RealtimeWithNoValidCommandForTheStallTimeoutAbortsTheMission) {
  VehicleTicks t = started(realtime(100));
  double now = 10.0;
  TickActions a;
  while (!a.done && now < 30) {
    now += 0.001;
    a = t.on_time(now);
  }
  ASSERT_TRUE(a.done);
  EXPECT_EQ(a.notes.back().code, "stall");
  EXPECT_NE(a.notes.back().text.find("realtime, rudder neutral"), std::string::npos);
  EXPECT_TRUE(has_note(a, "missed"));
  EXPECT_GT(now, 15.0);  // no answer since 10.0, stall timeout 5 s
  EXPECT_LT(now, 15.6);
}

TEST(VehicleTicks, AnAnswerResetsTheRealtimeStallClock) {
  VehicleTicks t = started(realtime(100));
  double now = 10.0;
  for (int k = 0; k < 30; ++k) {  // every third tick answered: no stall
    now = 10.0 + 0.5 * k;
    t.on_time(now);
    if (k % 3 == 0 && t.awaiting_answer()) t.answered(now + 0.1);
    t.on_time(now + 0.499);
  }
  EXPECT_FALSE(t.done());
  EXPECT_GT(t.missed(), 10u);
}

TEST(VehicleTicks, RealtimeFallenBehindSkipsTheMissedPeriodsInsteadOfBursting) {
  // The process stopped 3 s (SIGSTOP, a starved machine): the ticks due meanwhile are not flown in
  // a burst on resume (they were: 10 ticks in one millisecond). The schedule slides to the resume
  // (the next tick a whole period later), said once, the periods missed counted.
  VehicleTicks paced = started(realtime(100));
  paced.answered(10.1);  // tick 0 flown; tick 1 due at 10.5
  const TickActions resumed = paced.on_time(13.3);
  EXPECT_TRUE(resumed.publish);  // tick 1, 2.8 s late: 5 periods skipped, the schedule now from 13.3
  ASSERT_TRUE(has_note(resumed, "behind"));
  EXPECT_NE(resumed.notes.back().text.find("5 periods"), std::string::npos) << resumed.notes.back().text;
  EXPECT_EQ(paced.periods_skipped(), 5u);
  EXPECT_NEAR(paced.max_lateness_s(), 2.8, 1e-9);  // the real lateness, before the slide
  const TickActions next = paced.answered(13.35);
  EXPECT_TRUE(next.fly);
  EXPECT_FALSE(next.publish);  // tick 2 a period after tick 1, not at once
  EXPECT_DOUBLE_EQ(paced.next_event_s(), 13.8);

  VehicleTicks waiting = started(realtime(100));  // stopped while it waited for tick 0's answer
  const TickActions late = waiting.on_time(13.3);
  EXPECT_TRUE(late.fly_missing);  // tick 0: its deadline passed, once
  EXPECT_TRUE(late.publish);      // tick 1 now, the schedule slid
  EXPECT_TRUE(has_note(late, "missed") && has_note(late, "behind"));
  EXPECT_FALSE(waiting.on_time(13.31).fly_missing);  // no burst of missed ticks
  EXPECT_EQ(waiting.missed(), 1u);
}

TEST(VehicleTicks, TheFlightEndsAfterTheTickGuidanceMarkedComplete) {
  VehicleTicks t = started(lockstep(100));
  t.answered(10.1);  // tick 0 flown
  t.complete_at(2);
  EXPECT_FALSE(t.answered(10.2).done);
  const TickActions a = t.answered(10.3);  // tick 2 flown
  EXPECT_TRUE(a.fly && a.done && !a.publish);
  EXPECT_EQ(t.tick(), 3u);
  t.complete_at(5);  // a later mark does not move the end
  EXPECT_EQ(*t.completed_at(), 2u);
}

TEST(VehicleTicks, RealtimeCompletionWhilePacedEndsTheFlightBeforeTheNextTick) {
  VehicleTicks t = started(realtime(100));
  t.answered(10.1);  // tick 0 flown, tick 1 due at 10.5
  t.complete_at(0);
  EXPECT_TRUE(t.done());
  EXPECT_FALSE(t.on_time(10.6).publish);
}

TEST(AnswerWait, SaysEachReportPeriodAndStallsAtTheTimeout) {
  AnswerWait w(kForever, 1.0, 5.0);
  EXPECT_FALSE(w.report_due(100));
  w.begin(10.0);
  EXPECT_FALSE(w.resend_due(1e9));  // no re-sends (the bridge's vehicle re-sends)
  EXPECT_FALSE(w.report_due(10.9));
  EXPECT_TRUE(w.report_due(11.0));
  EXPECT_FALSE(w.report_due(11.5));
  EXPECT_FALSE(w.stalled(14.99));
  EXPECT_TRUE(w.stalled(15.0));
  EXPECT_DOUBLE_EQ(w.next_event_s(), 12.0);
  w.end();
  EXPECT_FALSE(w.stalled(20.0));
}

// PlantLogic::take: every rejected command is counted by kind and said, except the repeat of the
// tick just flown (normal: the MPC answering a re-sent state).
class PlantTake : public ::testing::Test {
 protected:
  PlantTake()
      : mission_(load_mission(std::string(AUV_SOURCE_DIR) + "/config/missions/cable_tracking_paper.yaml")),
        plant_(mission_, 0.75) {}
  msg::RudderCommand command(std::uint64_t seq, double delta = 0.01) const {
    msg::RudderCommand c;
    c.vehicle_id(mission_.vehicle_id);
    c.seq(seq);
    c.delta(delta);
    return c;
  }
  std::uint64_t counter(const std::string& name) const {
    for (const auto& [n, v] : plant_.counters(0))
      if (n == name) return v;
    ADD_FAILURE() << "no counter " << name;
    return 0;
  }
  TakenCommand take(const msg::RudderCommand& c, std::uint64_t writer = 1) { return plant_.take(c, writer, names_); }
  MissionConfig mission_;
  PlantLogic plant_;
  WriterNames names_ = [](std::uint64_t w) { return "writer " + std::to_string(w); };
};

TEST_F(PlantTake, AnswerIsAcceptedAndSaysNothing) {
  const TakenCommand t = take(command(0));
  EXPECT_EQ(t.verdict, CommandVerdict::kAccepted);
  EXPECT_FALSE(t.note);
}

TEST_F(PlantTake, RepeatOfTheLastTickIsCountedSilentlyAnOlderOneIsSaid) {
  for (int k = 0; k < 3; ++k) {
    take(command(k));
    plant_.advance(nullptr);
  }
  EXPECT_FALSE(take(command(2)).note);  // the tick just flown, answered again
  const TakenCommand old = take(command(0));
  EXPECT_EQ(old.verdict, CommandVerdict::kPastTick);
  ASSERT_TRUE(old.note);
  EXPECT_EQ(old.note->code, "stale_command");
  EXPECT_EQ(counter("stale_commands"), 2u);
}

TEST_F(PlantTake, FutureOtherVehicleInvalidAndFailsafeCommandsAreNamedForTheirCause) {
  EXPECT_EQ(take(command(5)).note->code, "future_command");
  msg::RudderCommand other = command(0);
  other.vehicle_id(mission_.vehicle_id + 1);
  EXPECT_EQ(take(other).note->code, "foreign_command");
  EXPECT_EQ(take(command(0, std::nan(""))).note->code, "invalid_command");
  msg::RudderCommand fs = command(0, 0.0);
  fs.failsafe(true);
  const TakenCommand f = take(fs);
  EXPECT_EQ(f.verdict, CommandVerdict::kFailsafeCommand);
  EXPECT_EQ(f.note->code, "failsafe_command");
  EXPECT_EQ(counter("future_commands"), 1u);
  EXPECT_EQ(counter("foreign_commands"), 1u);
  EXPECT_EQ(counter("rejected_invalid_commands"), 1u);
  EXPECT_EQ(counter("mpc_failsafe_commands"), 1u);
}

TEST_F(PlantTake, WhatAFloodIsMadeOfIsNotTheLoopsOwnTraffic) {
  // The MPC's answer, its failsafe, a repeat of the tick just flown, a value it should not send:
  // the loop's own. Another writer's, another vehicle's, an older or a future tick's: intruders.
  take(command(0), 7);
  plant_.advance(nullptr);
  plant_.advance(nullptr);  // tick 2 in hand
  EXPECT_FALSE(take(command(2), 7).intruder);
  EXPECT_FALSE(take(command(1), 7).intruder);  // the tick just flown, answered again
  msg::RudderCommand fs = command(2, 0.0);
  fs.failsafe(true);
  EXPECT_FALSE(take(fs, 7).intruder);
  EXPECT_FALSE(take(command(2, std::nan("")), 7).intruder);
  EXPECT_TRUE(take(command(2), 9).intruder);  // a second writer
  EXPECT_TRUE(take(command(0), 7).intruder);  // two ticks old
  EXPECT_TRUE(take(command(9), 7).intruder);  // not yet started
  msg::RudderCommand other = command(2);
  other.vehicle_id(mission_.vehicle_id + 1);
  EXPECT_TRUE(take(other, 7).intruder);
}

TEST_F(PlantTake, SecondWriterIsNamedBesideTheCommandingOneUntilThatOneIsGone) {
  take(command(0), 7);
  const TakenCommand second = take(command(0), 9);
  EXPECT_EQ(second.verdict, CommandVerdict::kSecondWriter);
  ASSERT_TRUE(second.note);
  EXPECT_NE(second.note->text.find("(writer 9)"), std::string::npos);
  EXPECT_NE(second.note->text.find("commanded by writer 7"), std::string::npos);
  EXPECT_FALSE(plant_.check_commanding_writer(true));
  const auto gone = plant_.check_commanding_writer(false);
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->code, "commanding_writer_gone");
  EXPECT_EQ(take(command(0), 9).verdict, CommandVerdict::kAccepted);  // the next to answer takes over
  EXPECT_EQ(counter("commanding_writer_changes"), 1u);
  EXPECT_EQ(counter("second_writer_commands"), 1u);
}
