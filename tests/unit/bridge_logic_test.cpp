// auv_bridge's tick logic: sentences to topics, the plant's rudder failsafe, the link-silence
// failsafe, lockstep re-sends, the sequence window (past, future, repeated), unexpected input, the
// end of the mission.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/mission_config.hpp"
#include "bridge_logic.hpp"
#include "plant_logic.hpp"

using namespace auv;
using namespace auv::bridge;
using auv::link::ContactSentence;
using auv::link::DemandSentence;
using auv::link::NavSentence;

namespace {

constexpr double kT = 0.5;

BridgeParams params(bool realtime, std::uint64_t ticks = 100) {
  BridgeParams p;
  p.sample_period_s = kT;
  p.ticks = ticks;
  p.vehicle_id = 1;
  p.realtime = realtime;
  p.rudder_deadline_s = 1.5 * kT;
  p.silence_timeout_s = 1.5;
  p.demand_lead_s = 0.02;
  return p;
}

NavSentence nav(std::uint64_t k, std::uint32_t status = 0) {
  NavSentence n;
  n.seq = k;
  n.stamp_s = static_cast<double>(k) * kT;
  n.x_m = 1.0 + static_cast<double>(k);
  n.y_m = 200.0;
  n.u_mps = 1.5;
  n.rudder_rad = 0.01;
  n.status = status;
  return n;
}

ContactSentence contact(std::uint64_t k) {
  ContactSentence c;
  c.seq = k;
  c.stamp_s = static_cast<double>(k) * kT;
  c.x_m = 0.75 * static_cast<double>(k);
  c.y_m = 10;
  c.valid = true;
  c.range_m = 190;
  c.bearing_rad = -1.5;
  return c;
}

msg::RudderCommand rudder(std::uint64_t k, double delta, bool failsafe = false, std::uint32_t vehicle = 1) {
  msg::RudderCommand c;
  c.vehicle_id(vehicle);
  c.seq(k);
  c.stamp(static_cast<double>(k) * kT);
  c.delta(delta);
  c.failsafe(failsafe);
  return c;
}

}  // namespace

TEST(BridgeLogic, NavigationBecomesTheStateOfItsTickWithTheHardwareBit) {
  BridgeLogic b(params(false));
  Actions a = b.on_sentence(nav(0, msg::STATUS_RUDDER_SATURATED), 10.0);
  ASSERT_TRUE(a.state);
  EXPECT_FALSE(a.demand);
  EXPECT_EQ(a.state->seq(), 0u);
  EXPECT_EQ(a.state->vehicle_id(), 1u);
  EXPECT_EQ(a.state->x(), 1.0);
  EXPECT_EQ(a.state->status(), msg::STATUS_RUDDER_SATURATED | msg::STATUS_HARDWARE);
  a = b.on_sentence(contact(0), 10.0);
  ASSERT_TRUE(a.contact);
  EXPECT_EQ(a.contact->seq(), 0u);
  EXPECT_TRUE(a.contact->valid());
  EXPECT_EQ(a.contact->bearing(), -1.5);
}

TEST(BridgeLogic, RudderOfTheTickGoesToTheVehicleWithItsSeq) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 10.0);
  EXPECT_FALSE(b.on_rudder(rudder(1, 0.2)).demand);            // not this tick
  EXPECT_FALSE(b.on_rudder(rudder(0, 0.2, false, 2)).demand);  // another vehicle
  const Actions a = b.on_rudder(rudder(0, 0.2));
  ASSERT_TRUE(a.demand);
  EXPECT_EQ(a.demand->seq, 0u);
  EXPECT_EQ(a.demand->stamp_s, 0.0);
  EXPECT_EQ(a.demand->delta_rad, 0.2);
  EXPECT_FALSE(a.demand->failsafe);
  EXPECT_FALSE(b.on_rudder(rudder(0, 0.3)).demand);  // answered once; the MPC repeating itself changes nothing
  EXPECT_EQ(b.ticks_answered(), 1u);
}

TEST(BridgeLogic, NanInfAndBeyondNinetyDegreesNeverReachTheVehicle) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 10.0);
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL, 1.6, -1.6}) {
    const Actions a = b.on_rudder(rudder(0, bad));
    EXPECT_FALSE(a.demand) << bad;
    EXPECT_TRUE(a.rejected_command) << bad;
  }
  EXPECT_EQ(b.rejected_commands(), 5u);
  EXPECT_TRUE(b.on_rudder(rudder(0, 0.1)).demand);
}

TEST(BridgeLogic, RealtimeMissingRudderIsHeldOneTickThenNeutralWithTheFailsafeFlag) {
  BridgeLogic b(params(true));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  // Tick 1: no command. The demand leaves demand_lead_s before the vehicle's next tick.
  b.on_sentence(nav(1), 0.5);
  EXPECT_FALSE(b.on_time(0.97).demand);
  Actions a = b.on_time(0.99);
  ASSERT_TRUE(a.demand);
  EXPECT_TRUE(a.rudder_missed);
  EXPECT_EQ(a.demand->delta_rad, 0.1);  // 0.5 s old: within the 0.75 s deadline, held
  EXPECT_FALSE(a.demand->failsafe);
  // Tick 2: still none: neutral, flagged.
  a = b.on_sentence(nav(2), 1.0);
  EXPECT_EQ(a.state->status() & msg::STATUS_FAILSAFE_RUDDER, 0u);
  a = b.on_time(1.49);
  ASSERT_TRUE(a.demand);
  EXPECT_EQ(a.demand->delta_rad, 0.0);
  EXPECT_TRUE(a.demand->failsafe);
  // Tick 3: the state says so, as auv_plant's would; a command returns and clears it.
  a = b.on_sentence(nav(3), 1.5);
  EXPECT_NE(a.state->status() & msg::STATUS_FAILSAFE_RUDDER, 0u);
  EXPECT_FALSE(b.on_rudder(rudder(3, -0.2)).demand->failsafe);
  a = b.on_sentence(nav(4), 2.0);
  EXPECT_EQ(a.state->status() & msg::STATUS_FAILSAFE_RUDDER, 0u);
  EXPECT_EQ(b.failsafe_ticks(), 1u);
  EXPECT_EQ(b.missed_ticks(), 2u);
}

TEST(BridgeLogic, SameFailsafeDecisionsAsThePlant) {
  // The same pattern of missing commands through auv_plant's logic and the bridge's: the failsafe
  // bit of every state is the same.
  const MissionConfig m = load_mission(std::string(AUV_SOURCE_DIR) + "/config/missions/cable_tracking_paper.yaml");
  plant::PlantLogic plant(m, 1.5 * kT);
  BridgeLogic b(params(true, m.ticks));
  const std::string pattern = "xx..x...xxx.x....xx..";  // x: the command of the tick arrives
  double t = 0;
  for (std::size_t k = 0; k < pattern.size(); ++k, t += kT) {
    const Actions a = b.on_sentence(nav(k), t);
    ASSERT_TRUE(a.state);
    EXPECT_EQ(a.state->status() & msg::STATUS_FAILSAFE_RUDDER, plant.state().status() & msg::STATUS_FAILSAFE_RUDDER)
        << k;
    const msg::RudderCommand c = rudder(k, 0.05 * static_cast<double>(k % 3));
    if (pattern[k] == 'x') {
      ASSERT_TRUE(b.on_rudder(c).demand);
      plant.advance(&c);
    } else {
      ASSERT_TRUE(b.on_time(t + kT).demand);
      plant.advance(nullptr);
    }
  }
  EXPECT_EQ(b.failsafe_ticks(), plant.failsafe_ticks());
}

TEST(BridgeLogic, RealtimeFailsafeCommandIsNoAnswerTheRealOneFliesIfInTime) {
  // The MPC's failsafe command (its watchdog fired) does not end the tick: its real answer may still
  // come before the demand is due, and then it flies. With only the failsafe by then, the tick flies
  // as missing: held once, then neutral, as auv_plant does.
  BridgeLogic b(params(true));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  b.on_sentence(nav(1), 0.5);
  EXPECT_FALSE(b.on_rudder(rudder(1, 0.0, true)).demand);
  Actions a = b.on_rudder(rudder(1, 0.2));
  ASSERT_TRUE(a.demand);
  EXPECT_EQ(a.demand->delta_rad, 0.2);
  EXPECT_FALSE(a.demand->failsafe);
  b.on_sentence(nav(2), 1.0);
  EXPECT_FALSE(b.on_rudder(rudder(2, 0.0, true)).demand);
  a = b.on_time(1.49);
  ASSERT_TRUE(a.demand);
  EXPECT_EQ(a.demand->delta_rad, 0.2);  // held
  EXPECT_FALSE(a.demand->failsafe);
  b.on_sentence(nav(3), 1.5);
  EXPECT_FALSE(b.on_rudder(rudder(3, 0.0, true)).demand);
  a = b.on_time(1.99);
  ASSERT_TRUE(a.demand);
  EXPECT_TRUE(a.demand->failsafe);
  EXPECT_EQ(a.demand->delta_rad, 0.0);
}

TEST(BridgeLogic, OneWriterCommandsTheVehicleAndAFailsafeCommandDoesNotClaimIt) {
  BridgeLogic b(params(true));
  b.on_sentence(nav(0), 0.0);
  // A failsafe command from writer 9 first: no answer, and writer 9 does not become the commander.
  EXPECT_FALSE(b.on_rudder(rudder(0, 0.0, true), 9).demand);
  EXPECT_FALSE(b.on_rudder(rudder(0, 0.0, true), 9).second_writer);
  ASSERT_TRUE(b.on_rudder(rudder(0, 0.1), 7).demand);  // writer 7 answers: it commands
  b.on_sentence(nav(1), 0.5);
  Actions a = b.on_rudder(rudder(1, 0.3), 9);
  EXPECT_FALSE(a.demand);
  EXPECT_TRUE(a.second_writer);
  a = b.on_rudder(rudder(1, 0.0, true), 9);  // the second writer's failsafe is named as its too
  EXPECT_FALSE(a.demand);
  EXPECT_TRUE(a.second_writer);
  EXPECT_EQ(b.on_rudder(rudder(1, 0.2), 7).demand->delta_rad, 0.2);
  EXPECT_EQ(b.second_writer_commands(), 2u);
}

TEST(BridgeLogic, LockstepWaitsForTheRealAnswerPastAFailsafeCommand) {
  // In lockstep a failsafe command (the MPC's wall-clock watchdog, e.g. during a slow start-up) is
  // no answer: auv_plant waits for the real one, so the bridge does too.
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  EXPECT_FALSE(b.on_rudder(rudder(0, 0.0, true)).demand);
  const Actions a = b.on_rudder(rudder(0, 0.2));
  ASSERT_TRUE(a.demand);
  EXPECT_EQ(a.demand->delta_rad, 0.2);
  EXPECT_FALSE(a.demand->failsafe);
}

TEST(BridgeLogic, LockstepWaitsForTheCommandAndResendsTheState) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_sentence(contact(0), 0.0);
  EXPECT_DOUBLE_EQ(b.next_event_s(), 0.25);
  EXPECT_FALSE(b.on_time(0.2).state);
  // The vehicle repeats itself while it waits (the link is alive); the bridge re-sends on DDS.
  b.on_sentence(nav(0), 0.24);
  const Actions a = b.on_time(0.26);
  ASSERT_TRUE(a.state);
  ASSERT_TRUE(a.contact);
  EXPECT_EQ(a.state->seq(), 0u);
  EXPECT_FALSE(a.demand);
  EXPECT_FALSE(b.on_time(1.0).demand);  // no deadline in lockstep
}

TEST(BridgeLogic, RepeatedNavigationAfterTheAnswerRepeatsTheDemand) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  const Actions a = b.on_sentence(nav(0), 0.25);  // the demand was lost on its way
  ASSERT_TRUE(a.demand);
  EXPECT_EQ(a.demand->seq, 0u);
  EXPECT_EQ(a.demand->delta_rad, 0.1);
  EXPECT_EQ(b.ticks_answered(), 1u);
}

TEST(BridgeLogic, SilentLinkFlagsFailsafeAndLinkLostAndDemandsNeutral) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  EXPECT_FALSE(b.on_time(1.5).link_lost);
  Actions a = b.on_time(1.51);
  EXPECT_TRUE(a.link_lost);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->status(), msg::STATUS_HARDWARE | msg::STATUS_FAILSAFE_RUDDER | msg::STATUS_LINK_LOST);
  ASSERT_TRUE(a.demand);  // the tick in hand is answered: neutral, flagged
  EXPECT_EQ(a.demand->delta_rad, 0.0);
  EXPECT_TRUE(a.demand->failsafe);
  EXPECT_FALSE(b.on_time(3.0).link_lost);  // reported once
  EXPECT_TRUE(b.link_lost());
  // The vehicle speaks again: the link-lost bit goes, the failsafe bit stays for this tick as the
  // plant's does after a failsafe period.
  a = b.on_sentence(nav(1), 3.1);
  EXPECT_TRUE(a.link_restored);
  EXPECT_EQ(a.state->status(), msg::STATUS_HARDWARE | msg::STATUS_FAILSAFE_RUDDER);
  b.on_rudder(rudder(1, 0.1));
  a = b.on_sentence(nav(2), 3.2);
  EXPECT_EQ(a.state->status(), msg::STATUS_HARDWARE);
  EXPECT_EQ(b.link_lost_events(), 1u);
}

TEST(BridgeLogic, SilenceAfterTheAnswerFlagsTheStateWithoutASecondAnswer) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  const Actions a = b.on_time(2.0);
  EXPECT_TRUE(a.link_lost);
  EXPECT_NE(a.state->status() & msg::STATUS_LINK_LOST, 0u);
  EXPECT_FALSE(a.demand);
  EXPECT_EQ(b.ticks_answered(), 1u);
}

TEST(BridgeLogic, NothingIsLostOrFlaggedBeforeTheVehicleFirstSpeaks) {
  BridgeLogic b(params(false));
  EXPECT_TRUE(std::isinf(b.next_event_s()));
  const Actions a = b.on_time(1000.0);
  EXPECT_FALSE(a.link_lost || a.state || a.demand);
  EXPECT_FALSE(b.on_rudder(rudder(0, 0.1)).demand);
}

// Flies ticks 0 .. last (inclusive) in lockstep, each answered, one every 10 ms from t0.
double fly_to(BridgeLogic& b, std::uint64_t last, double t0 = 0.0) {
  double t = t0;
  for (std::uint64_t k = 0; k <= last; ++k, t += 0.01) {
    b.on_sentence(nav(k), t);
    b.on_sentence(contact(k), t);
    b.on_rudder(rudder(k, 0.01));
  }
  return t;
}

TEST(BridgeLogic, PastAndUnexpectedSentencesAreDroppedAndAreNoSignOfLife) {
  BridgeLogic b(params(false));
  fly_to(b, 4);
  b.on_sentence(nav(5), 0.1);
  Actions a = b.on_sentence(nav(4), 0.2);
  EXPECT_TRUE(a.past_seq);
  EXPECT_EQ(a.dropped_seq, 4u);
  EXPECT_FALSE(a.state || a.demand);
  a = b.on_sentence(contact(3), 0.3);
  EXPECT_TRUE(a.past_seq);
  EXPECT_FALSE(a.contact);
  // A demand seen on the bridge's side (an echoing line) is no sign of life from the vehicle.
  a = b.on_sentence(DemandSentence{5, 2.5, 0.0, false}, 1.0);
  EXPECT_TRUE(a.unexpected_sentence);
  // Neither is a past sentence (a replay): the link is lost 1.5 s after the last accepted one.
  EXPECT_TRUE(b.on_time(1.61).link_lost);
  EXPECT_EQ(b.past_seq_sentences(), 2u);
  EXPECT_EQ(b.unexpected_sentences(), 1u);
}

TEST(BridgeLogic, FarFutureSequenceNeitherAdvancesNorEndsTheMission) {
  // One well-formed $PAUVN far ahead used to end the mission ("mission done") and drop every real
  // sentence after it as stale.
  BridgeLogic b(params(false, 100));
  const double t = fly_to(b, 5);
  Actions a = b.on_sentence(nav(1000000), t);
  EXPECT_TRUE(a.future_seq);
  EXPECT_EQ(a.dropped_seq, 1000000u);
  EXPECT_FALSE(a.state || a.demand);
  EXPECT_FALSE(b.done());
  a = b.on_sentence(nav(50), t);  // inside the mission, far outside the window
  EXPECT_TRUE(a.future_seq);
  EXPECT_FALSE(a.state);
  EXPECT_TRUE(b.on_sentence(contact(99), t).future_seq);
  EXPECT_EQ(b.tick(), 5u);
  // The vehicle's real next tick is still taken.
  a = b.on_sentence(nav(6), t + 0.01);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->seq(), 6u);
  EXPECT_EQ(b.future_seq_sentences(), 3u);
  EXPECT_EQ(b.past_seq_sentences(), 0u);
}

TEST(BridgeLogic, WindowAcceptsAFewTicksAheadForAVehicleThatSkipped) {
  BridgeLogic b(params(false));  // window 3 ahead of the tick in hand
  fly_to(b, 2);
  EXPECT_TRUE(b.on_sentence(nav(6), 1.0).future_seq);  // 2 + 3 < 6
  const Actions a = b.on_sentence(nav(5), 1.0);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->seq(), 5u);
  EXPECT_EQ(b.tick(), 5u);
  EXPECT_TRUE(b.on_sentence(nav(3), 1.0).past_seq);  // the ticks skipped are past now
}

TEST(BridgeLogic, FirstSentenceMustBeTheStartOfTheMission) {
  BridgeLogic b(params(false));
  EXPECT_TRUE(b.on_sentence(nav(50), 0.0).future_seq);
  EXPECT_TRUE(b.on_sentence(contact(50), 0.0).future_seq);
  EXPECT_FALSE(b.heard_vehicle());
  const Actions a = b.on_sentence(nav(0), 0.1);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->seq(), 0u);
}

TEST(BridgeLogic, RepeatedContactIsCountedAndDropped) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  EXPECT_TRUE(b.on_sentence(contact(0), 0.0).contact);
  const Actions a = b.on_sentence(contact(0), 0.1);
  EXPECT_TRUE(a.repeated_seq);
  EXPECT_FALSE(a.contact);
  EXPECT_EQ(b.repeated_seq_sentences(), 1u);
}

TEST(BridgeLogic, RepeatedNavigationResendsTheDemandAtMostEveryTenthOfASecond) {
  // A replay of the tick's own $PAUVN must not turn into a flood of demands towards the vehicle.
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  EXPECT_TRUE(b.on_sentence(nav(0), 0.25).demand);
  EXPECT_FALSE(b.on_sentence(nav(0), 0.26).demand);
  EXPECT_FALSE(b.on_sentence(nav(0), 0.34).demand);
  EXPECT_TRUE(b.on_sentence(nav(0), 0.36).demand);
  EXPECT_EQ(b.repeated_navigation(), 4u);
  EXPECT_EQ(b.demand_resends(), 2u);
}

TEST(BridgeLogic, RealtimeWindowMovesWithTheClockAfterASilence) {
  // In realtime the vehicle ticks on its own clock: after 10 s of silence it is 20 ticks on.
  BridgeLogic b(params(true));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  EXPECT_TRUE(b.on_sentence(nav(30), 10.0).future_seq);  // 0 + 20 elapsed + 3 < 30
  NavSentence n = nav(20);
  n.x_m = 1.0 + 15.0;  // 10 s at 1.5 m/s
  const Actions a = b.on_sentence(n, 10.0);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->seq(), 20u);
  EXPECT_TRUE(b.on_sentence(nav(24), 10.0).future_seq);  // the window starts again from tick 20
}

TEST(BridgeLogic, ForgedInRangeTickDoesNotDropTheRealOnes) {
  // A forged $PAUVN of a later tick of the mission used to become the tick in hand, and the
  // vehicle's real sentences of the ticks between were then dropped as stale.
  BridgeLogic b(params(false, 100));
  const double t = fly_to(b, 5);
  EXPECT_FALSE(b.on_sentence(nav(60), t).state);
  for (std::uint64_t k = 6; k < 10; ++k) {
    const Actions a = b.on_sentence(nav(k), t + 0.01 * static_cast<double>(k));
    ASSERT_TRUE(a.state) << k;
    EXPECT_EQ(a.state->seq(), k);
    b.on_rudder(rudder(k, 0.0));
  }
  EXPECT_EQ(b.past_seq_sentences(), 0u);
}

TEST(BridgeLogic, ImplausibleStateIsPublishedFlaggedOnceAndNotTaken) {
  BridgeLogic b(params(false));
  const double t = fly_to(b, 5);
  NavSentence forged = nav(6);
  forged.x_m += 500;  // in range for the protocol, not for a vehicle in half a second
  Actions a = b.on_sentence(forged, t);
  ASSERT_TRUE(a.implausible);
  EXPECT_EQ(a.implausible->rule, link::ImplausibleRule::kPositionJump);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->seq(), 6u);
  EXPECT_EQ(a.state->status(), msg::STATUS_HARDWARE | msg::STATUS_IMPLAUSIBLE);
  EXPECT_EQ(b.tick(), 5u);       // not taken
  a = b.on_sentence(forged, t);  // again: counted, not published again
  EXPECT_TRUE(a.implausible);
  EXPECT_FALSE(a.state);
  // The vehicle's real sentence of that tick is still taken, and judged against tick 5, not the forgery.
  a = b.on_sentence(nav(6), t + 0.01);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->status(), msg::STATUS_HARDWARE);
  EXPECT_EQ(b.tick(), 6u);
  EXPECT_EQ(b.implausible_states(), 2u);
}

TEST(BridgeLogic, AForgeryDriftingFiveMetresATickGetsOneTickInNotTen) {
  // Without a key a forger sends each tick's state first, 5 m further east than the last one taken
  // (the forged one). Judged against the last taken state with a fix allowance each tick, all ten
  // passed (7.5 m a tick was reachable); judged against the dead-reckoned track with one allowance,
  // the first spends it and every later one is refused. The vehicle's own states are then refused
  // too (off the forged reference): the link-silence failsafe takes over, as for any nonsense.
  BridgeLogic b(params(false));
  double t = fly_to(b, 5);
  int forged_taken = 0;
  double taken_east_m = 200.0;
  for (std::uint64_t k = 6; k <= 15; ++k, t += 0.01) {
    NavSentence forged = nav(k);
    forged.y_m = taken_east_m + 5.0;
    const Actions a = b.on_sentence(forged, t);
    if (b.tick() == k) {
      ++forged_taken;
      taken_east_m = forged.y_m;
    } else if (a.implausible) {
      EXPECT_EQ(a.implausible->rule, link::ImplausibleRule::kPositionJump) << k;
    }
    b.on_sentence(nav(k), t + 0.001);  // the vehicle's own: a repeat when the forgery was taken
    if (b.tick() == k) b.on_rudder(rudder(k, 0.01));
  }
  EXPECT_EQ(forged_taken, 1);
  EXPECT_LE(taken_east_m - 200.0, 5.0);
}

TEST(BridgeLogic, TheFixAllowanceComesBackOverTime) {
  // A real navigation fix of 4 m, then another 80 s of states on track, then another 4 m fix: taken.
  BridgeLogic b(params(false, 300));
  double t = fly_to(b, 5);
  NavSentence fix = nav(6);
  fix.y_m += 4.0 + 1.0;  // 1 m of it the current may explain
  EXPECT_FALSE(b.on_sentence(fix, t).implausible);
  b.on_rudder(rudder(6, 0.01));
  NavSentence again = nav(7);
  again.y_m = fix.y_m + 5.0;
  EXPECT_TRUE(b.on_sentence(again, t + 0.01).implausible);  // the allowance is spent
  for (std::uint64_t k = 7; k <= 166; ++k, t += 0.01) {     // 80 s on track
    NavSentence n = nav(k);
    n.y_m = fix.y_m;
    EXPECT_FALSE(b.on_sentence(n, t).implausible) << k;
    b.on_rudder(rudder(k, 0.01));
  }
  again = nav(167);
  again.y_m = fix.y_m + 5.0;
  EXPECT_FALSE(b.on_sentence(again, t).implausible);
}

TEST(BridgeLogic, ImplausibleStateBeforeTheFirstTickIsCountedNotPublished) {
  // Whoever reads auv/state starts with the first state it sees (the recorder's log does): that must
  // be tick 0, not a flagged forgery of tick 3.
  BridgeLogic b(params(false));
  NavSentence n = nav(3);
  n.r_radps = 1.0;
  const Actions a = b.on_sentence(n, 0.0);
  EXPECT_TRUE(a.implausible);
  EXPECT_FALSE(a.state);
  EXPECT_FALSE(b.heard_vehicle());
  EXPECT_TRUE(b.on_sentence(nav(0), 0.1).state);
  EXPECT_EQ(b.implausible_states(), 1u);
}

TEST(BridgeLogic, ImplausibleStatesAreNoSignOfLife) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  NavSentence n = nav(1);
  n.r_radps = 1.0;  // 57 deg/s
  for (double t = 0.25; t < 1.5; t += 0.25) EXPECT_TRUE(b.on_sentence(n, t).implausible);
  EXPECT_TRUE(b.on_time(1.51).link_lost);
}

TEST(BridgeLogic, AfterALostLinkTheNextStateIsTakenWithoutThePreviousOne) {
  // A vehicle whose navigation really jumped (a reset) is not locked out for ever: the silence
  // failsafe acts, and the first state after it starts afresh.
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  NavSentence moved = nav(1);
  moved.y_m -= 300;
  EXPECT_TRUE(b.on_sentence(moved, 0.5).implausible);
  EXPECT_TRUE(b.on_time(1.6).link_lost);
  const Actions a = b.on_sentence(moved, 1.75);
  EXPECT_FALSE(a.implausible);
  EXPECT_TRUE(a.link_restored);
  ASSERT_TRUE(a.state);
  EXPECT_EQ(a.state->y(), moved.y_m);
}

TEST(BridgeLogic, SkippedTicksWidenWhatIsReachable) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  NavSentence n = nav(3);
  // 10 m in 1.5 s, 7.75 m past the 2.25 m its 1.5 m/s covers: beyond one period's 1 m of current
  // and 5 m of fix, within three periods' 3 m and 5 m.
  n.x_m = 1.0 + 10.0;
  EXPECT_FALSE(b.on_sentence(n, 0.1).implausible);
  EXPECT_EQ(b.tick(), 3u);
}

TEST(BridgeLogic, ContactBeforeItsNavigationIsKeptForItsTick) {
  BridgeLogic b(params(false));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  EXPECT_FALSE(b.on_sentence(contact(1), 0.1).contact);
  const Actions a = b.on_sentence(nav(1), 0.1);
  ASSERT_TRUE(a.contact);
  EXPECT_EQ(a.contact->seq(), 1u);
}

TEST(BridgeLogic, MissionEndsAfterItsLastTickNeverAtAVehicleSeq) {
  BridgeLogic b(params(false, 2));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  EXPECT_FALSE(b.done());
  // Inside the window but beyond the mission's last tick (1): dropped, and the mission goes on.
  EXPECT_TRUE(b.on_sentence(nav(2), 0.05).future_seq);
  EXPECT_FALSE(b.done());
  b.on_sentence(nav(1), 0.1);
  b.on_rudder(rudder(1, 0.1));
  EXPECT_TRUE(b.done());
  EXPECT_FALSE(b.on_sentence(nav(2), 0.2).state);
  EXPECT_FALSE(b.on_time(100.0).link_lost);  // a vehicle that stops talking after the mission is no fault
}

// Guidance marks the mission complete at tick k (the last waypoint accepted): the flight ends
// once tick k is answered, as auv_plant's does, not at the mission file's tick cap. A mark that
// comes after the bridge moved past k ends it at once; the earliest mark wins.
TEST(BridgeLogic, MissionEndsAtTheTickGuidanceMarksComplete) {
  BridgeLogic b(params(false, 100));
  b.on_sentence(nav(0), 0.0);
  b.on_rudder(rudder(0, 0.1));
  b.on_sentence(nav(1), 0.1);
  b.complete_at(1);
  EXPECT_FALSE(b.done()) << "tick 1 is not answered yet";
  b.complete_at(5);  // a later mark does not move the end
  EXPECT_TRUE(b.on_rudder(rudder(1, 0.1)).demand);
  EXPECT_TRUE(b.done());
  EXPECT_EQ(b.ticks_answered(), 2u);
  EXPECT_FALSE(b.on_sentence(nav(2), 0.2).state) << "nothing after the end reaches DDS";
  EXPECT_FALSE(b.on_time(100.0).link_lost);

  BridgeLogic late(params(false, 100));
  late.on_sentence(nav(0), 0.0);
  late.on_rudder(rudder(0, 0.1));
  late.on_sentence(nav(1), 0.1);  // the vehicle is on tick 1 when the mark of tick 0 arrives
  late.complete_at(0);
  EXPECT_TRUE(late.done());
  EXPECT_FALSE(late.on_rudder(rudder(1, 0.1)).demand);
  EXPECT_EQ(late.ticks_answered(), 1u);
}

TEST(BridgeLogic, SentencesAndMessagesConvertFieldForField) {
  NavSentence n = nav(7, 6);
  n.psi_rad = -3.0;
  n.v_mps = 0.02;
  n.r_radps = 0.003;
  n.p_radps = -0.004;
  n.phi_rad = 0.005;
  const msg::VehicleState s = to_state(n, 3, msg::STATUS_HARDWARE);
  EXPECT_EQ(s.status(), 6u | msg::STATUS_HARDWARE);
  const NavSentence back = to_nav(s);
  EXPECT_EQ(back.seq, n.seq);
  EXPECT_EQ(back.psi_rad, n.psi_rad);
  EXPECT_EQ(back.v_mps, n.v_mps);
  EXPECT_EQ(back.r_radps, n.r_radps);
  EXPECT_EQ(back.p_radps, n.p_radps);
  EXPECT_EQ(back.phi_rad, n.phi_rad);
  const ContactSentence c = contact(7);
  const ContactSentence cb = to_sentence(to_contact(c, 3));
  EXPECT_EQ(cb.x_m, c.x_m);
  EXPECT_EQ(cb.range_m, c.range_m);
  EXPECT_EQ(cb.valid, c.valid);
  const msg::RudderCommand cmd = to_command(DemandSentence{7, 3.5, 0.0, true}, 3);
  EXPECT_EQ(cmd.seq(), 7u);
  EXPECT_EQ(cmd.delta(), 0.0);
  EXPECT_FALSE(cmd.failsafe());  // the bridge decided already: the vehicle applies the demand as it is
}

// The bridge's liveness rules (BridgeLogic::liveness), as auv_plant's: the vehicle must speak
// within the start-up timeout; a lockstep tick's wait for its command is said each second and
// ends the mission at the stall timeout; realtime has no lockstep wait.
TEST(BridgeLiveness, AVehicleSilentPastTheStartupTimeoutAbortsTheMission) {
  BridgeParams p = params(false);
  p.startup_timeout_s = 3;
  BridgeLogic b(p);
  const auto links = [] { return std::string("links"); };
  EXPECT_TRUE(b.liveness(10.0, "udp 127.0.0.1:1", links).empty());
  EXPECT_TRUE(b.liveness(13.0, "udp 127.0.0.1:1", links).empty());
  const Notes n = b.liveness(13.1, "udp 127.0.0.1:1", links);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_TRUE(n[0].abort());
  EXPECT_EQ(n[0].code, "startup");
  EXPECT_NE(n[0].text.find("within 3 s over udp 127.0.0.1:1"), std::string::npos);
}

TEST(BridgeLiveness, ALockstepTickWaitingForItsCommandIsSaidEachSecondThenStalls) {
  BridgeParams p = params(false);
  p.stall_timeout_s = 4;
  BridgeLogic b(p);
  const auto links = [] { return std::string("links"); };
  b.liveness(0.0, "link", links);
  b.on_sentence(nav(0), 1.0);
  b.on_sentence(contact(0), 1.0);
  EXPECT_TRUE(b.liveness(1.5, "link", links).empty());
  Notes n = b.liveness(2.0, "link", links);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].code, "waiting");
  EXPECT_TRUE(b.liveness(2.5, "link", links).empty());  // once a second
  n = b.liveness(5.0, "link", links);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].code, "stall");
  EXPECT_TRUE(n[0].abort());
}

TEST(BridgeLiveness, AnAnsweredTickEndsTheWaitAndRealtimeHasNone) {
  BridgeParams p = params(false);
  p.stall_timeout_s = 4;
  BridgeLogic b(p);
  const auto links = [] { return std::string(); };
  b.liveness(0.0, "link", links);
  b.on_sentence(nav(0), 1.0);
  b.on_sentence(contact(0), 1.0);
  b.on_rudder(rudder(0, 0.1));
  EXPECT_TRUE(b.liveness(9.0, "link", links).empty());  // answered: nothing waits
  BridgeLogic rt(params(true));
  rt.liveness(0.0, "link", links);
  rt.on_sentence(nav(0), 1.0);
  rt.on_sentence(contact(0), 1.0);
  EXPECT_TRUE(rt.liveness(9.0, "link", links).empty());
}

TEST(BridgeLogic, AVehicleFlyingADemandThisBridgeDidNotSendIsSaid) {
  BridgeLogic b(params(false));
  NavSentence n0 = nav(0);
  n0.rudder_rad = deg2rad(2.0);
  b.on_sentence(n0, 10.0);
  b.on_rudder(rudder(0, deg2rad(6.0)));
  // Slewing toward the demand (rate-limited: part of the way) or saturated at it: what it sent.
  NavSentence n1 = nav(1, msg::STATUS_RUDDER_RATE_LIMITED);
  n1.rudder_rad = deg2rad(4.5);
  Actions a = b.on_sentence(n1, 10.1);
  EXPECT_FALSE(a.rudder_mismatch);
  b.on_rudder(rudder(1, deg2rad(-3.0)));
  // Heading for the last demand or, until it arrived, the one before: still the bridge's.
  NavSentence n2 = nav(2);
  n2.rudder_rad = deg2rad(5.8);
  EXPECT_FALSE(b.on_sentence(n2, 10.2).rudder_mismatch);
  b.on_rudder(rudder(2, deg2rad(1.0)));
  // Hard over the other way: no demand of this bridge goes there (a forger's $PAUVR flew).
  NavSentence n3 = nav(3, msg::STATUS_RUDDER_RATE_LIMITED);
  n3.rudder_rad = deg2rad(-4.2);
  a = b.on_sentence(n3, 10.3);
  ASSERT_TRUE(a.rudder_mismatch);
  EXPECT_NE(a.rudder_mismatch->find("rudder at tick 3 is -4.2 deg, outside the -3.0..5.8 deg"), std::string::npos)
      << *a.rudder_mismatch;
  EXPECT_NE(a.rudder_mismatch->find("it flies a demand this bridge did not send"), std::string::npos);
  EXPECT_EQ(b.rudder_mismatches(), 1u);
  const Notes notes = b.notes(a);
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const Note& x) { return x.code == "rudder_mismatch"; }));
  // Within the sensor's tolerance, or with the vehicle's watchdog in charge: nothing to say.
  b.on_rudder(rudder(3, deg2rad(-4.0)));
  NavSentence n4 = nav(4);
  n4.rudder_rad = deg2rad(-4.0 - 0.4);
  EXPECT_FALSE(b.on_sentence(n4, 10.4).rudder_mismatch);
  b.on_rudder(rudder(4, deg2rad(-4.0)));
  NavSentence n5 = nav(5, msg::STATUS_FAILSAFE_RUDDER);
  n5.rudder_rad = deg2rad(8.0);
  EXPECT_FALSE(b.on_sentence(n5, 10.5).rudder_mismatch);
}
