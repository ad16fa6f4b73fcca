// auv_replay's cores: log.csv read back to the very values that flew (RecordedFlight), a recording
// checked against the mission it is replayed with, the tick by tick comparison (Comparison), and
// the recorded vehicle side's rules for the answers it takes (ReplayLogic).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <stdlib.h>

#include "auv/common/angles.hpp"
#include "mission_log.hpp"
#include "recorded_flight.hpp"
#include "replay_compare.hpp"
#include "replay_logic.hpp"

using namespace auv;
using namespace auv::replay;
using recorder::TickRecord;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;
const double kNan = std::nan("");

MissionConfig paper_mission() { return load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml"); }

// A tick as a flight logs it, with values that only 17 digits carry exactly.
TickRecord tick(std::uint64_t seq, double period_s = 0.5) {
  TickRecord t;
  const double stamp = static_cast<double>(seq) * period_s;
  t.state.vehicle_id(1);
  t.state.seq(seq);
  t.state.stamp(stamp);
  t.state.x(1.0 / 3.0 + static_cast<double>(seq));
  t.state.y(200.0 - 0.1 * static_cast<double>(seq));
  t.state.psi(-0.0);
  t.state.u(1.5);
  t.state.r(1e-300);
  t.state.rudder(deg2rad(-25.0));
  t.state.status(6);
  t.state.applied_seq(seq == 0 ? msg::APPLIED_NONE : seq - 1);
  t.contact.seq(seq);
  t.contact.stamp(stamp);
  t.contact.x(std::sqrt(2.0));
  t.contact.y(10.0);
  t.contact.valid(seq % 2 == 0);
  t.contact.range(190.25);
  t.contact.bearing(-M_PI / 2);
  t.ref.seq(seq);
  t.ref.stamp(stamp);
  t.ref.psi_ref(M_PI);
  t.ref.mode(msg::MODE_PURSUIT_BIASED);
  t.ref.los_angle(-3.0);
  t.ref.waypoint_index(-1);
  t.ref.cross_track_error(0.1 + 0.2);
  t.rudder.seq(seq);
  t.rudder.stamp(stamp);
  t.rudder.delta(deg2rad(12.5) / 7.0);
  t.rudder.cost(123.456789012345678);
  t.rudder.optimal_cost(kNan);
  return t;
}

// log.csv of these ticks as the recorder writes it (MissionLog), read back as text.
std::string log_text(const std::vector<TickRecord>& ticks) {
  // A folder of this process's own: ctest runs each test as its own process, in parallel, and two
  // of them writing one log.csv spliced their rows (CI: a torn line at :4 where :3 was written).
  char name[] = "/tmp/auv_replay_test_XXXXXX";
  const char* made = ::mkdtemp(name);
  if (made == nullptr) throw std::runtime_error("mkdtemp failed");
  const std::string dir = made;
  std::string text;
  {
    recorder::MissionLog log(paper_mission(), dir);
    for (const TickRecord& t : ticks) log.write(t, {});
  }
  {
    std::ifstream in(dir + "/log.csv");
    std::ostringstream read;
    read << in.rdbuf();
    text = read.str();
  }
  std::filesystem::remove_all(dir);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    parse_log_csv(text, "results/x/log.csv", 1);
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

void expect_same(const TickRecord& a, const TickRecord& b) {
  for (auto [x, y] : {std::pair{a.state.x(), b.state.x()},
                      {a.state.y(), b.state.y()},
                      {a.state.psi(), b.state.psi()},
                      {a.state.r(), b.state.r()},
                      {a.contact.x(), b.contact.x()},
                      {a.ref.psi_ref(), b.ref.psi_ref()},
                      {a.ref.cross_track_error(), b.ref.cross_track_error()},
                      {a.rudder.delta(), b.rudder.delta()},
                      {a.rudder.cost(), b.rudder.cost()},
                      {a.rudder.optimal_cost(), b.rudder.optimal_cost()}})
    EXPECT_TRUE(same_bits(x, y)) << x << " vs " << y;
  EXPECT_EQ(a.state.applied_seq(), b.state.applied_seq());
  EXPECT_EQ(a.state.status(), b.state.status());
  EXPECT_EQ(a.contact.valid(), b.contact.valid());
  EXPECT_EQ(a.ref.mode(), b.ref.mode());
  EXPECT_EQ(a.ref.waypoint_index(), b.ref.waypoint_index());
  EXPECT_EQ(a.missing, b.missing);
}
}  // namespace

TEST(RecordedFlight, ReadsBackEveryValueBitForBit) {
  std::vector<TickRecord> ticks = {tick(0), tick(1), tick(2)};
  ticks[2].missing = recorder::kMissingContact;
  const RecordedFlight f = parse_log_csv(log_text(ticks), "log.csv", 7);
  ASSERT_EQ(f.ticks.size(), 3u);
  EXPECT_EQ(f.sample_period_s, 0.5);
  for (std::size_t k = 0; k < 3; ++k) expect_same(f.ticks[k], ticks[k]);
  EXPECT_TRUE(std::signbit(f.ticks[0].state.psi()));  // -0 stays -0
  EXPECT_EQ(f.ticks[0].state.applied_seq(), msg::APPLIED_NONE);
  EXPECT_EQ(f.ticks[1].rudder.vehicle_id(), 7u);  // log.csv has no vehicle column: the mission's
}

TEST(RecordedFlight, ATornLastLineIsNamed) {
  std::string text = log_text({tick(0), tick(1)});
  text.resize(text.size() - 20);  // the recorder killed mid-row
  const std::string e = error_of(text);
  EXPECT_NE(e.find("results/x/log.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("torn"), std::string::npos) << e;
}

TEST(RecordedFlight, RejectsWhatIsNoRecording) {
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("seq,x\n0,1\n").find("header"), std::string::npos);
  const std::string header = std::string(recorder::MissionLog::header()) + "\n";
  EXPECT_NE(error_of(header).find("no row"), std::string::npos);
  // A gap in seq, a field that is no number, a row of the wrong width: each named with its line.
  const std::string two = log_text({tick(0), tick(1)});
  std::string gap = log_text({tick(0), tick(2)});
  EXPECT_NE(error_of(gap).find("seq 2 where tick 1 was due"), std::string::npos) << error_of(gap);
  std::string bad = two;
  bad.replace(bad.find("\n1,0.5,") + 3, 3, "abc");
  EXPECT_NE(error_of(bad).find(":3: column stamp_s: expected a number, got 'abc'"), std::string::npos) << error_of(bad);
  std::string narrow = two.substr(0, two.rfind(',')) + "\n";
  EXPECT_NE(error_of(narrow).find("a row of 31 fields"), std::string::npos) << error_of(narrow);
}

TEST(RecordedFlight, AMissionThatDoesNotFitIsNamed) {
  MissionConfig m = paper_mission();
  RecordedFlight f = parse_log_csv(log_text({tick(0), tick(1), tick(2)}), "log.csv", 1);
  EXPECT_EQ(mismatch(f, 1, m), "");
  EXPECT_NE(mismatch(f, 2, m).find("vehicle 2"), std::string::npos);
  m.sample_period_s = 0.25;
  EXPECT_NE(mismatch(f, 1, m).find("another sample period"), std::string::npos) << mismatch(f, 1, m);
  m = paper_mission();
  m.ticks = 2;
  EXPECT_NE(mismatch(f, 1, m).find("at most 2"), std::string::npos);
}

TEST(Comparison, TheSameAnswersAreIdentical) {
  Comparison c;
  for (std::uint64_t k = 0; k < 5; ++k) c.add(tick(k), tick(k));
  c.finish(5, 5);
  EXPECT_TRUE(c.identical());
  EXPECT_EQ(c.report(), "identical (5 ticks)");
}

TEST(Comparison, NamesTheFirstDivergentTickAndTheLargestDifferences) {
  Comparison c;
  c.add(tick(0), tick(0));
  TickRecord live = tick(1);
  live.rudder.cost(live.rudder.cost() + 1e-12);  // one bit is enough
  c.add(tick(1), live);
  live = tick(2);
  live.rudder.cost(live.rudder.cost() + 2.0);
  live.ref.psi_ref(-M_PI + 0.01);  // across +-pi: 0.01 rad off, not 2 pi
  c.add(tick(2), live);
  c.finish(3, 3);
  EXPECT_FALSE(c.identical());
  ASSERT_TRUE(c.first_divergent_tick());
  EXPECT_EQ(*c.first_divergent_tick(), 1u);
  const auto& fields = c.fields();
  const auto field = [&](const std::string& name) {
    for (const auto& f : fields)
      if (f.name == name) return f;
    ADD_FAILURE() << name;
    return FieldDifference{};
  };
  EXPECT_EQ(field("cost").ticks_differing, 2u);
  EXPECT_EQ(field("cost").max_tick, 2u);
  EXPECT_NEAR(field("cost").max_abs, 2.0, 1e-9);
  EXPECT_NEAR(field("psi_ref_rad").max_abs, 0.01, 1e-9);
  EXPECT_EQ(field("delta_cmd_rad").ticks_differing, 0u);
  const std::string r = c.report();
  EXPECT_NE(r.find("the first divergent tick is 1 (cost)"), std::string::npos) << r;
  EXPECT_EQ(r.find("delta_cmd_rad"), std::string::npos) << r;  // only the fields that differ
}

TEST(Comparison, AMissingAnswerAndAShortReplayDiffer) {
  Comparison c;
  TickRecord live = tick(0);
  live.rudder.delta(kNan);
  live.missing = recorder::kMissingRudder;
  c.add(tick(0), live);
  c.finish(1, 3);
  EXPECT_EQ(*c.first_divergent_tick(), 0u);
  EXPECT_EQ(c.fields()[7].name, "delta_cmd_rad");
  EXPECT_EQ(c.fields()[7].max_abs, std::numeric_limits<double>::infinity());
  EXPECT_NE(c.report().find("covered 1 of the 3"), std::string::npos) << c.report();

  Comparison short_one;  // every compared tick the same, but fewer than recorded
  short_one.add(tick(0), tick(0));
  short_one.finish(1, 2);
  EXPECT_FALSE(short_one.identical());
}

TEST(ReplayLogic, HandsOutTheRecordedSideAndTakesOnlyTheTickInHand) {
  std::vector<TickRecord> ticks = {tick(0), tick(1)};
  ReplayLogic r(paper_mission(), RecordedFlight{ticks, 0.5});
  expect_same(TickRecord{r.state(), r.contact(), {}, {}, 0, 0}, TickRecord{ticks[0].state, ticks[0].contact, {}, {}});
  msg::RudderCommand u = tick(1).rudder;
  u.vehicle_id(1);
  EXPECT_EQ(r.take(u), Taken::kFutureTick);
  u.vehicle_id(2);
  u.seq(0);
  EXPECT_EQ(r.take(u), Taken::kOtherVehicle);
  u.vehicle_id(1);
  u.failsafe(true);
  EXPECT_EQ(r.take(u), Taken::kFailsafe);  // the MPC's watchdog: no answer
  EXPECT_FALSE(r.answered());
  u.failsafe(false);
  EXPECT_EQ(r.take(u), Taken::kAnswer);
  EXPECT_FALSE(r.answered());  // and the reference?
  msg::HeadingReference h = tick(0).ref;
  h.vehicle_id(1);
  EXPECT_EQ(r.take(h), Taken::kAnswer);
  EXPECT_TRUE(r.answered());
  r.restart_tick();  // the handshake: tick 0 afresh
  EXPECT_FALSE(r.answered());
  r.take(h);
  r.take(u);
  const TickRecord row = r.close_tick();
  expect_same(row, ticks[0]);
  EXPECT_EQ(r.tick(), 1u);
  EXPECT_EQ(r.take(u), Taken::kPastTick);  // a repeat of tick 0's answer
}

TEST(ReplayLogic, ATickClosedWithoutAnswersIsLoggedAsTheRecorderLogsIt) {
  std::vector<TickRecord> ticks = {tick(0)};
  ticks[0].missing = recorder::kMissingContact;
  ReplayLogic r(paper_mission(), RecordedFlight{ticks, 0});
  msg::HeadingReference h = tick(0).ref;
  h.vehicle_id(1);
  r.take(h);
  const TickRecord row = r.close_tick();  // the MPC never answered (an abort, a realtime miss)
  EXPECT_EQ(row.missing, recorder::kMissingContact | recorder::kMissingRudder);
  EXPECT_TRUE(std::isnan(row.rudder.delta()));
  r.finish();
  EXPECT_FALSE(r.comparison().identical());
  EXPECT_EQ(*r.comparison().first_divergent_tick(), 0u);
}
