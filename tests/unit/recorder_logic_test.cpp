// The recorder's rules around the assembler (recorder_logic.hpp): how a mission ends, the
// cadence of its progress line and metrics, and what the progress line says.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "recorder_logic.hpp"

using namespace auv;
using namespace auv::recorder;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

AssemblerParams params() {
  AssemblerParams p;
  p.stall_timeout_s = 10;
  p.startup_timeout_s = 30;
  return p;
}

msg::MissionEvent event(std::uint32_t severity, const std::string& source, const std::string& text) {
  msg::MissionEvent e;
  e.vehicle_id(1);
  e.severity(severity);
  e.source(source);
  e.text(text);
  return e;
}

}  // namespace

TEST(MissionEnding, InProgressUntilAReason) {
  MissionEnding ending;
  EXPECT_TRUE(ending.in_progress());
  EXPECT_FALSE(ending.aborted());
  EXPECT_EQ(ending.outcome().outcome, Outcome::kInProgress);
}

TEST(MissionEnding, AStopAborts) {
  MissionEnding ending;
  ending.stopped();
  EXPECT_TRUE(ending.aborted());
  EXPECT_EQ(ending.outcome().reason, "the recorder was stopped (SIGINT/SIGTERM) before the mission's end");
}

TEST(MissionEnding, AnAbortEventEndsTheMissionAWarningDoesNot) {
  MissionEnding ending;
  ending.on_event(event(msg::EVENT_WARNING, "auv_mpc", "missed"));
  EXPECT_TRUE(ending.in_progress());
  ending.on_event(event(msg::EVENT_ABORT, "auv_plant", "stall"));
  EXPECT_TRUE(ending.aborted());
  EXPECT_EQ(ending.outcome().reason, "auv_plant: stall");
}

TEST(MissionEnding, TheFirstReasonDecides) {
  MissionEnding ending;
  ending.on_event(event(msg::EVENT_ABORT, "auv_plant", "stall"));
  ending.on_event(event(msg::EVENT_ABORT, "auv_mpc", "later"));
  ending.stopped();
  EXPECT_EQ(ending.outcome().reason, "auv_plant: stall");
}

TEST(MissionEnding, TheAssemblersFailureAborts) {
  const MissionConfig mission = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  const Metrics metrics(mission);
  TickAssembler quiet(params());
  quiet.check_stall(0.0);
  MissionEnding ending;
  ending.after_step(quiet, metrics);
  EXPECT_TRUE(ending.in_progress());
  quiet.check_stall(40.5);  // 30 s start-up + 10 s stall over, no state
  ending.after_step(quiet, metrics);
  ASSERT_TRUE(ending.aborted());
  EXPECT_EQ(ending.outcome().reason, "auv_recorder: " + quiet.failure());
}

TEST(MissionEnding, TheLastTickIsJudgedByTheMetrics) {
  const MissionConfig mission = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  const Metrics metrics(mission);
  TickAssembler a(params());
  msg::VehicleState s;
  s.vehicle_id(1);
  s.seq(0);
  a.on_state(s, 7, 0.0, 0);
  msg::TargetContact c;
  c.vehicle_id(1);
  a.on_contact(c);
  msg::HeadingReference r;
  r.vehicle_id(1);
  r.mission_complete(true);
  a.on_ref(r);
  msg::RudderCommand u;
  u.vehicle_id(1);
  a.on_rudder(u, 0);
  a.take_final_rows(5.0);
  ASSERT_TRUE(a.complete());
  MissionEnding ending;
  ending.after_step(a, metrics);
  EXPECT_EQ(ending.outcome().outcome, metrics.judge_end().outcome);
  EXPECT_EQ(ending.outcome().reason, metrics.judge_end().reason);
}

TEST(Periodic, DueOnceThePeriodHasPassedOrAnyway) {
  Periodic p(1.0, 10.0);
  EXPECT_FALSE(p.due(10.5));
  EXPECT_FALSE(p.due(11.0));  // more than the period, not as much
  EXPECT_TRUE(p.due(11.01));
  EXPECT_FALSE(p.due(11.5));
  EXPECT_TRUE(p.due(11.5, true));
  EXPECT_FALSE(p.due(12.4));  // the period started again at 11.5
  EXPECT_TRUE(p.due(12.6));
}

TEST(ProgressLine, SaysTheLastRowWritten) {
  MissionConfig mission;
  mission.name = "cable";
  mission.ticks = 600;
  TickRecord t;
  t.state.seq(41);
  t.state.x(12.34);
  t.state.y(-5.0);
  t.state.psi(deg2rad(10.0));
  t.ref.psi_ref(deg2rad(12.5));
  t.rudder.delta(deg2rad(-3.0));
  EXPECT_EQ(progress_line(mission, t),
            "\r[cable] tick 42/600  x     12.3 m  y     -5.0 m  heading error   -2.5 deg  rudder   -3.0 deg ");
}

TEST(RecorderCounters, InTheOrderPublished) {
  const MissionConfig mission = load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  const Metrics metrics(mission);
  const TickAssembler a(params());
  const Counters c = recorder_counters(metrics, a, 3);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].first, "ticks_written");
  EXPECT_EQ(c[4], (std::pair<std::string, std::uint64_t>{"samples_not_from_this_vehicle", 3}));
}

TEST(ReportSource, AProcessSpeaksForItselfOnly) {
  // A participant announcing auv_plant sent an event "from auv_mpc"; a second, legitimate recorder
  // with a full disk aborted the first recorder's mission; forged counters replaced the plant's.
  EXPECT_EQ(report_refused("auv_plant", "auv_plant", false), "");
  EXPECT_EQ(report_refused("auv_recorder", "auv_recorder", true), "");  // this recorder's own
  const std::string claimed = report_refused("auv_mpc", "auv_plant", false);
  EXPECT_NE(claimed.find("names auv_mpc"), std::string::npos) << claimed;
  EXPECT_NE(claimed.find("auv_plant"), std::string::npos) << claimed;
  const std::string other = report_refused("auv_recorder", "auv_recorder", false);
  EXPECT_NE(other.find("another recorder"), std::string::npos) << other;
  EXPECT_NE(report_refused("auv_plant", "auv_recorder", true), "");  // this recorder never speaks for the plant
}
