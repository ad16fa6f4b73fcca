// The answering rules of auv_mpc (MpcAnswering) and auv_guidance (GuidanceAnswering), with time as
// an argument: when a tick is answered, a repeat, the failsafe, the vehicle missing, a second
// flight, joining mid-flight. The node only checks who wrote a sample before these run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "auv/common/mission_config.hpp"
#include "guidance_logic.hpp"
#include "mpc_logic.hpp"

using namespace auv;

namespace {

const std::string kMissions = std::string(AUV_SOURCE_DIR) + "/config/missions/";
constexpr double kDeadline = 0.75;

msg::VehicleState state(const MissionConfig& m, std::uint64_t seq) {
  msg::VehicleState s;
  s.vehicle_id(m.vehicle_id);
  s.seq(seq);
  s.stamp(0.5 * static_cast<double>(seq));
  s.u(m.vehicle.speed_mps);
  s.x(static_cast<double>(seq));
  return s;
}

msg::HeadingReference ref(const MissionConfig& m, std::uint64_t seq, double psi_ref = 0.2) {
  msg::HeadingReference r;
  r.vehicle_id(m.vehicle_id);
  r.seq(seq);
  r.psi_ref(psi_ref);
  return r;
}

msg::TargetContact contact(const MissionConfig& m, std::uint64_t seq) {
  msg::TargetContact c;
  c.vehicle_id(m.vehicle_id);
  c.seq(seq);
  c.x(100);
  c.y(10);
  c.valid(true);
  return c;
}

bool has(const Notes& notes, const std::string& code) {
  for (const Note& n : notes)
    if (n.code == code) return true;
  return false;
}

}  // namespace

TEST(MpcAnswering, AnswersATickOnceItsStateAndReferenceAreIn) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  mpc::MpcAnswering a(m, kDeadline, 0.0);
  Notes notes;
  a.take_state(state(m, 0), 0.0, notes);
  EXPECT_FALSE(a.answer(0.01).command);  // the reference is not in yet
  a.take_ref(ref(m, 0), notes);
  const mpc::MpcStep s = a.answer(0.02);
  ASSERT_TRUE(s.command);
  EXPECT_EQ(s.command->seq(), 0u);
  EXPECT_FALSE(s.command->failsafe());
  EXPECT_TRUE(notes.empty());
  EXPECT_FALSE(a.answer(0.03).command);  // nothing new: nothing written
}

TEST(MpcAnswering, ARepeatedStateGetsTheSameAnswerNotANewSolve) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  mpc::MpcAnswering a(m, kDeadline, 0.0);
  Notes notes;
  a.take_state(state(m, 0), 0.0, notes);
  a.take_ref(ref(m, 0), notes);
  const msg::RudderCommand first = *a.answer(0.0).command;
  a.take_state(state(m, 0), 0.25, notes);  // the vehicle side asks again
  const mpc::MpcStep again = a.answer(0.25);
  ASSERT_TRUE(again.command);
  EXPECT_EQ(again.command->delta(), first.delta());
  EXPECT_EQ(again.command->solve_time_us(), first.solve_time_us());  // the same sample, not solved again
}

TEST(MpcAnswering, AReferenceMissingForTheDeadlineGivesTheNeutralFailsafe) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  mpc::MpcAnswering a(m, kDeadline, 0.0);
  Notes notes;
  a.take_state(state(m, 3), 0.0, notes);
  a.take_state(state(m, 3), 0.5, notes);  // re-sent: the vehicle side is there, the reference is late
  EXPECT_FALSE(a.answer(0.7).command);
  const mpc::MpcStep s = a.answer(0.8);
  ASSERT_TRUE(s.command);
  EXPECT_TRUE(s.command->failsafe());
  EXPECT_EQ(s.command->seq(), 3u);
  EXPECT_EQ(s.command->delta(), 0.0);
  EXPECT_TRUE(has(s.notes, "failsafe"));
  a.take_ref(ref(m, 3), notes);  // the real answer still comes after the failsafe
  const mpc::MpcStep real = a.answer(0.9);
  ASSERT_TRUE(real.command);
  EXPECT_FALSE(real.command->failsafe());
}

TEST(MpcAnswering, NoStateForTheDeadlineMidMissionIsTheVehicleMissingSaidOncePerGap) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  mpc::MpcAnswering a(m, kDeadline, 0.0);
  Notes notes;
  a.take_state(state(m, 5), 0.0, notes);
  a.take_ref(ref(m, 5), notes);
  a.answer(0.0);
  const mpc::MpcStep gone = a.answer(0.8);
  ASSERT_TRUE(gone.command);
  EXPECT_TRUE(gone.command->failsafe());
  EXPECT_EQ(gone.command->seq(), 6u);  // for the tick that should have come
  EXPECT_TRUE(has(gone.notes, "vehicle_missing"));
  EXPECT_EQ(gone.due, CountersDue::kNow);
  EXPECT_FALSE(a.answer(0.9).command);  // once per deadline
  const mpc::MpcStep later = a.answer(1.6);
  EXPECT_TRUE(later.command);
  EXPECT_FALSE(has(later.notes, "vehicle_missing"));  // said once per gap
}

// The node sleeps until next_event_s() instead of polling: at it (just past a deadline of the
// start), answer() acts; 2 ms before, not. Returns the answer at it.
namespace {
mpc::MpcStep answer_when_due(mpc::MpcAnswering& a) {
  const double due = a.next_event_s();
  EXPECT_GT(due, kDeadline);
  EXPECT_LT(due, kDeadline + 0.01);
  EXPECT_FALSE(a.answer(due - 0.002).command);
  return a.answer(due);
}
}  // namespace

TEST(MpcAnswering, SaysWhenItsWatchdogsAreDueSoTheNodeNeedNotPoll) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  Notes notes;
  {  // the reference is late: the failsafe's deadline
    mpc::MpcAnswering a(m, kDeadline, 0.0);
    EXPECT_EQ(a.next_event_s(), std::numeric_limits<double>::infinity());  // no state: nothing to watch
    a.take_state(state(m, 3), 0.0, notes);
    a.take_state(state(m, 3), 0.5, notes);  // re-sent: the vehicle side is there
    const mpc::MpcStep failsafe = answer_when_due(a);
    ASSERT_TRUE(failsafe.command);
    EXPECT_TRUE(failsafe.command->failsafe());
    EXPECT_TRUE(has(failsafe.notes, "failsafe"));
  }
  {  // answered, then no state: the vehicle's deadline
    mpc::MpcAnswering a(m, kDeadline, 0.0);
    a.take_state(state(m, 5), 0.0, notes);
    a.take_ref(ref(m, 5), notes);
    ASSERT_TRUE(a.answer(0.0).command);
    const mpc::MpcStep gone = answer_when_due(a);
    ASSERT_TRUE(gone.command);
    EXPECT_TRUE(has(gone.notes, "vehicle_missing"));
    EXPECT_GT(a.next_event_s(), 1.5 * kDeadline);  // once per deadline
  }
}

TEST(MpcAnswering, AStateBehindTheTickAnsweredIsAnotherFlightAndNotAnswered) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  mpc::MpcAnswering a(m, kDeadline, 0.0);
  Notes notes;
  a.take_state(state(m, 40), 0.0, notes);
  a.take_ref(ref(m, 40), notes);
  a.answer(0.0);
  a.take_state(state(m, 0), 0.1, notes);
  EXPECT_TRUE(has(notes, "state_went_back"));
  EXPECT_FALSE(a.answer(0.1).command);
}

TEST(MpcAnswering, JoiningMidFlightWithAWarmStartIsSaidAndRejectedSamplesAreNamed) {
  MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  m.mpc.ga.warm_start = true;
  mpc::MpcAnswering a(m, kDeadline, 0.0);
  Notes notes;
  a.take_state(state(m, 12), 0.0, notes);
  EXPECT_TRUE(has(notes, "joined_mid_flight"));
  msg::HeadingReference bad = ref(m, 12, std::nan(""));
  a.take_ref(bad, notes);
  EXPECT_TRUE(has(notes, "rejected_ref"));
}

TEST(GuidanceAnswering, APursuitTickIsAnsweredOnlyWithItsContact) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  guidance::GuidanceAnswering g(m, kDeadline, 0.0);
  Notes notes;
  g.take_state(state(m, 0), 0.0, notes);
  EXPECT_FALSE(g.answer(0.0).ref);
  g.take_contact(contact(m, 0), notes);
  const guidance::GuidanceStep s = g.answer(0.0);
  ASSERT_TRUE(s.ref);
  EXPECT_EQ(s.ref->seq(), 0u);
  g.take_state(state(m, 0), 0.25, notes);  // asked again: the same reference
  const guidance::GuidanceStep again = g.answer(0.25);
  ASSERT_TRUE(again.ref);
  EXPECT_EQ(again.ref->psi_ref(), s.ref->psi_ref());
  EXPECT_FALSE(g.answer(0.3).ref);  // nothing new: nothing written
}

TEST(GuidanceAnswering, SaysWhenTheMissingVehicleIsDueSoTheNodeNeedNotPoll) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  guidance::GuidanceAnswering g(m, kDeadline, 0.0);
  EXPECT_EQ(g.next_event_s(), std::numeric_limits<double>::infinity());
  Notes notes;
  g.take_state(state(m, 5), 1.0, notes);
  g.take_contact(contact(m, 5), notes);
  ASSERT_TRUE(g.answer(1.0).ref);
  const double due = g.next_event_s();
  EXPECT_GT(due, 1.0 + kDeadline);
  EXPECT_LT(due, 1.0 + kDeadline + 0.01);
  EXPECT_FALSE(has(g.answer(due - 0.002).notes, "vehicle_missing"));
  EXPECT_TRUE(has(g.answer(due).notes, "vehicle_missing"));
  EXPECT_EQ(g.next_event_s(), std::numeric_limits<double>::infinity());  // said once per gap
}

TEST(GuidanceAnswering, ARestartedWaypointGuidanceEndsTheMissionItCannotFlyOnHonestly) {
  const MissionConfig m = load_mission(kMissions + "waypoints_paper.yaml");
  guidance::GuidanceAnswering g(m, kDeadline, 0.0);
  Notes notes;
  g.take_state(state(m, 30), 0.0, notes);
  const guidance::GuidanceStep s = g.answer(0.0);
  EXPECT_TRUE(s.abort);
  ASSERT_TRUE(has(s.notes, "joined_mid_flight"));
  EXPECT_TRUE(s.notes.back().abort());
  EXPECT_FALSE(s.ref);
  EXPECT_TRUE(g.ended());
  g.take_state(state(m, 31), 0.5, notes);
  EXPECT_FALSE(g.answer(0.5).ref);  // nothing is answered any more
}

TEST(GuidanceAnswering, ARestartedPursuitGuidanceSaysSoAndGoesOn) {
  const MissionConfig m = load_mission(kMissions + "cable_tracking_paper.yaml");
  guidance::GuidanceAnswering g(m, kDeadline, 0.0);
  Notes notes;
  g.take_state(state(m, 30), 0.0, notes);
  g.take_contact(contact(m, 30), notes);
  EXPECT_TRUE(has(notes, "joined_mid_flight"));
  EXPECT_FALSE(notes.back().abort());
  EXPECT_TRUE(g.answer(0.0).ref);
}

TEST(GuidanceAnswering, NoStateForTheDeadlineMidMissionIsSaidOncePerGap) {
  const MissionConfig m = load_mission(kMissions + "waypoints_paper.yaml");
  guidance::GuidanceAnswering g(m, kDeadline, 0.0);
  Notes notes;
  g.take_state(state(m, 0), 0.0, notes);
  g.answer(0.0);
  const guidance::GuidanceStep gone = g.answer(0.8);
  EXPECT_TRUE(has(gone.notes, "vehicle_missing"));
  EXPECT_FALSE(has(g.answer(2.0).notes, "vehicle_missing"));
  g.take_state(state(m, 1), 2.1, notes);
  g.answer(2.1);
  EXPECT_TRUE(has(g.answer(3.0).notes, "vehicle_missing"));  // a new gap
}
