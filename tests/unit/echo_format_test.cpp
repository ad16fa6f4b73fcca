// auv_echo's core: every field of every topic in text and JSON, exact doubles in JSON, NaN as null,
// strings escaped; and the rules by which --list decides that a writer and a reader match.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "endpoint_match.hpp"
#include "sample_format.hpp"

namespace echo = auv::echo;

namespace {
std::string json_field(const std::vector<echo::Field>& f, const std::string& name) {
  for (const auto& x : f)
    if (x.name == name) return auv::dump_json(x.json);
  return "<missing>";
}
}  // namespace

TEST(EchoFormat, StateHasEveryFieldInIdlOrder) {
  auv::msg::VehicleState s;
  s.vehicle_id(3);
  s.seq(12);
  s.stamp(6.0);
  s.x(0.1);
  s.y(-200.25);
  s.psi(3.141592653589793);
  s.status(5);
  s.applied_seq(11);
  s.applied_writer(18446744073709551615ULL);
  const auto f = echo::fields(s);
  std::vector<std::string> names;
  for (const auto& x : f) names.push_back(x.name);
  EXPECT_EQ(names, (std::vector<std::string>{"vehicle_id", "seq", "stamp", "x", "y", "psi", "u", "v", "r", "p", "phi",
                                             "rudder", "status", "applied_seq", "applied_writer"}));
  // JSON doubles read back exactly (the shortest text that does); the text keeps 10 for a person.
  EXPECT_EQ(json_field(f, "x"), "0.1");
  EXPECT_EQ(std::stod(json_field(f, "psi")), 3.141592653589793);
  EXPECT_EQ(json_field(f, "applied_writer"), "18446744073709551615");
  const std::string text = echo::to_text("auv/state", f);
  EXPECT_EQ(text.rfind("auv/state vehicle_id=3 seq=12 stamp=6 x=0.1 y=-200.25 psi=3.141592654 ", 0), 0u) << text;
}

TEST(EchoFormat, JsonObjectNamesTopicAndType) {
  auv::msg::RudderCommand r;
  r.vehicle_id(1);
  r.seq(2);
  r.delta(-0.25);
  r.optimal_cost(std::numeric_limits<double>::quiet_NaN());
  r.failsafe(true);
  const std::string j = echo::to_json("auv/rudder", "auv::msg::RudderCommand", echo::fields(r));
  EXPECT_EQ(j,
            "{\"topic\":\"auv/rudder\",\"type\":\"auv::msg::RudderCommand\",\"vehicle_id\":1,\"seq\":2,\"stamp\":0.0,"
            "\"delta\":-0.25,\"solver\":0,\"cost\":0.0,\"optimal_cost\":null,\"solve_time_us\":0.0,"
            "\"failsafe\":true}");
  EXPECT_NE(echo::to_text("auv/rudder", echo::fields(r)).find("optimal_cost=nan"), std::string::npos);
}

TEST(EchoFormat, StringsAreEscaped) {
  auv::msg::MissionEvent e;
  e.source("auv_plant");
  e.code("stall");
  e.text("tick \"7\" waits\nfor\tmpc \\ now");
  const auto f = echo::fields(e);
  EXPECT_EQ(json_field(f, "text"), "\"tick \\\"7\\\" waits\\nfor\\tmpc \\\\ now\"");
  EXPECT_EQ(echo::text_string(std::string("a\x01") + "b"), "\"a\\u0001b\"");
}

// A quote, a backslash, a control character and bytes that are not UTF-8 (a name from a file, a
// peer's event): the line is still valid JSON, the bad bytes replaced by U+FFFD.
TEST(EchoFormat, AnyStringGivesValidJson) {
  auv::msg::MissionEvent e;
  e.source("auv_\xff\xfeplant");
  e.code("a\"b\\c\x01d");
  e.text("caf\xc3\xa9 \xc3(");
  const std::string j = echo::to_json("auv/event", "auv::msg::MissionEvent", echo::fields(e));
  auv::Json parsed;
  ASSERT_NO_THROW(parsed = auv::Json::parse(j)) << j;
  EXPECT_EQ(parsed["source"], "auv_\xef\xbf\xbd\xef\xbf\xbdplant");
  EXPECT_EQ(parsed["code"], "a\"b\\c\x01d");
  EXPECT_EQ(parsed["text"], "caf\xc3\xa9 \xef\xbf\xbd(");
}

TEST(EchoFormat, CountersAsListAndText) {
  auv::msg::ProcessCounters c;
  c.vehicle_id(2);
  c.source("auv_mpc");
  auv::msg::Counter a, b;
  a.name("failsafe");
  a.value(0);
  b.name("stale_command");
  b.value(4);
  c.counters().push_back(a);
  c.counters().push_back(b);
  c.final_figures(true);
  const auto f = echo::fields(c);
  EXPECT_EQ(json_field(f, "final_figures"), "true");
  EXPECT_EQ(json_field(f, "counters"),
            "[{\"name\":\"failsafe\",\"value\":0},{\"name\":\"stale_command\",\"value\":4}]");
  EXPECT_NE(echo::to_text("auv/counters", f).find("counters={failsafe=0, stale_command=4}"), std::string::npos);
}

TEST(EchoFormat, OtherTopicsCarryTheirFields) {
  auv::msg::TargetContact t;
  t.valid(true);
  EXPECT_EQ(json_field(echo::fields(t), "valid"), "true");
  auv::msg::HeadingReference h;
  h.waypoint_index(-1);
  h.mission_complete(true);
  EXPECT_EQ(json_field(echo::fields(h), "waypoint_index"), "-1");
  EXPECT_EQ(json_field(echo::fields(h), "mission_complete"), "true");
  EXPECT_EQ(auv::dump_json(auv::Json(std::numeric_limits<double>::infinity())), "null");
}

namespace {
echo::Endpoint endpoint(bool writer, const std::string& participant) {
  echo::Endpoint e;
  e.writer = writer;
  e.participant = participant;
  e.guid = participant + (writer ? "|w" : "|r");
  e.topic = "auv/state";
  e.type = "auv::msg::VehicleState";
  e.qos.reliable = true;
  e.qos.durability = echo::Durability::kTransientLocal;
  e.qos.deadline_s = 0.75;
  e.qos.liveliness_lease_s = 1.0;
  e.qos.partitions = {"vehicle_1"};
  return e;
}
}  // namespace

TEST(EchoMatch, PartitionsWithWildcards) {
  EXPECT_TRUE(echo::partitions_match({"vehicle_1"}, {"vehicle_*"}));
  EXPECT_TRUE(echo::partitions_match({"vehicle_*"}, {"vehicle_12"}));
  EXPECT_FALSE(echo::partitions_match({"vehicle_1"}, {"vehicle_2"}));
  EXPECT_TRUE(echo::partitions_match({}, {}));  // both in the default partition
  EXPECT_FALSE(echo::partitions_match({}, {"vehicle_1"}));
  EXPECT_FALSE(echo::partitions_match({"vehicle_*"}, {"vehicle_?"}));  // two patterns never match
  EXPECT_TRUE(echo::partitions_match({"a", "vehicle_2"}, {"vehicle_2"}));
}

TEST(EchoMatch, TheProjectsProfilesMatch) {
  const auto w = endpoint(true, "p1"), r = endpoint(false, "p2");
  EXPECT_EQ(echo::mismatch(w, r), "");
  auto wildcard = r;
  wildcard.qos.partitions = {"vehicle_*"};
  wildcard.qos.deadline_s = echo::kInfinite;  // the tools' reader: no deadline
  EXPECT_EQ(echo::mismatch(w, wildcard), "");
}

TEST(EchoMatch, EachRuleBroken) {
  const auto w = endpoint(true, "p1"), r = endpoint(false, "p2");
  auto x = r;
  x.topic = "auv/rudder";
  EXPECT_NE(echo::mismatch(w, x).find("topic"), std::string::npos);
  x = r;
  x.type = "other::State";
  EXPECT_NE(echo::mismatch(w, x).find("type"), std::string::npos);
  x = r;
  x.qos.partitions = {"vehicle_2"};
  EXPECT_NE(echo::mismatch(w, x).find("partitions vehicle_1 vs vehicle_2"), std::string::npos);
  auto bw = w;
  bw.qos.reliable = false;
  EXPECT_NE(echo::mismatch(bw, r).find("reliability"), std::string::npos);
  EXPECT_EQ(echo::mismatch(w,
                           [&] {
                             auto b = r;
                             b.qos.reliable = false;
                             return b;
                           }()),
            "");  // reliable to best effort: fine
  auto vw = w;
  vw.qos.durability = echo::Durability::kVolatile;
  EXPECT_NE(echo::mismatch(vw, r).find("durability: writer volatile < reader transient_local"), std::string::npos);
  auto dw = w;
  dw.qos.deadline_s = echo::kInfinite;
  EXPECT_NE(echo::mismatch(dw, r).find("deadline: writer offers infinite, reader requests 0.75 s"), std::string::npos);
  auto lw = w;
  lw.qos.liveliness_lease_s = 2.0;
  EXPECT_NE(echo::mismatch(lw, r).find("liveliness lease"), std::string::npos);
  auto mr = r;
  mr.qos.liveliness = echo::Liveliness::kManualByTopic;
  EXPECT_NE(echo::mismatch(w, mr).find("liveliness kind"), std::string::npos);
  auto ox = r;
  ox.qos.exclusive_ownership = true;
  EXPECT_NE(echo::mismatch(w, ox).find("ownership"), std::string::npos);
}

TEST(EchoMatch, ListingNamesMatchesAndMismatches) {
  std::vector<echo::Endpoint> eps = {endpoint(true, "plant"), endpoint(false, "gui"), endpoint(false, "other")};
  eps[2].qos.partitions = {"vehicle_2"};
  const std::map<std::string, echo::ParticipantInfo> who = {{"plant", {"auv_plant", "auv program=auv_plant vehicle=1"}},
                                                            {"gui", {"auv_guidance", ""}},
                                                            {"other", {"auv_mpc", ""}}};
  const std::string text = echo::list_text(eps, who, "");
  EXPECT_NE(text.find("auv/state  [auv::msg::VehicleState]"), std::string::npos) << text;
  EXPECT_NE(
      text.find(
          "writer auv_plant  reliable transient_local deadline 0.75 s liveliness automatic 1 s partitions vehicle_1\n"
          "      matches: auv_guidance\n"
          "      does not match: auv_mpc (partitions vehicle_1 vs vehicle_2)"),
      std::string::npos)
      << text;
  // Filtered to vehicle 2's partition: only the endpoint in it is listed.
  const std::string only2 = echo::list_text(eps, who, "vehicle_2");
  EXPECT_EQ(only2.find("writer auv_plant"), std::string::npos) << only2;
  EXPECT_NE(only2.find("reader auv_mpc"), std::string::npos) << only2;
  const std::string json = echo::list_json(eps, who, "");
  EXPECT_NE(json.find("\"kind\":\"writer\",\"participant\":\"auv_plant\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"matches\":[\"auv_guidance\"],\"mismatches\":[{\"participant\":\"auv_mpc\""), std::string::npos)
      << json;
}
