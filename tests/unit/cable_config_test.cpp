// plant.target.kind and the seabed cable's keys: the shipped missions load with their kind, and
// every bad cable or sonar value is a ConfigError naming the file, the key and the reason.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "support/temp_mission.hpp"

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

// A copy of a shipped mission with one text substitution, its relative references made absolute.
class Variant : public auv::test::TempFile {
 public:
  Variant(const std::string& base, const std::string& from, const std::string& to)
      : TempFile(auv::test::absolute_references(auv::test::replaced(auv::test::mission_text(base), from, to))) {}
};

auv::ConfigError error_of(const Variant& v) {
  try {
    auv::load_mission(v.path());
  } catch (const auv::ConfigError& e) {
    EXPECT_EQ(e.file(), v.path());
    return e;
  }
  ADD_FAILURE() << "the mission loaded although it is invalid";
  return auv::ConfigError("", "", "");
}

bool says(const auv::ConfigError& e, const std::string& what) { return e.reason().find(what) != std::string::npos; }

const char* kCablePoints =
    "    cable:                  # [m] the polyline on the seabed, at least 2 points: along +x through the paper's (0, "
    "10),\n"
    "      - {x_m: -200.0, y_m: 10.0}    # from behind the start to 20 km ahead (hours of flight: soak runs)\n"
    "      - {x_m: 20000.0, y_m: 10.0}\n";

}  // namespace

TEST(CableConfig, ShippedMissionsSayTheirKind) {
  const auv::MissionConfig paper = auv::load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  EXPECT_EQ(paper.plant.target.kind, auv::TargetKind::kFleeingPoint);
  EXPECT_EQ(paper.guidance.target_kind, auv::TargetKind::kFleeingPoint);
  EXPECT_DOUBLE_EQ(paper.plant.target.speed_mps, 1.5);

  const auv::MissionConfig def = auv::load_mission(kRepo + "/config/missions/cable_tracking.yaml");
  EXPECT_EQ(def.plant.target.kind, auv::TargetKind::kCable);
  EXPECT_EQ(def.guidance.target_kind, auv::TargetKind::kCable);
  ASSERT_EQ(def.plant.target.cable.size(), 2u);
  EXPECT_DOUBLE_EQ(def.plant.target.cable[0].y_m, 10.0);  // the paper's target frame (0, 10)
  EXPECT_DOUBLE_EQ(def.plant.target.miss_probability, 0.1);
  EXPECT_DOUBLE_EQ(def.guidance.bias_m, 10.0);

  const auv::MissionConfig bends = auv::load_mission(kRepo + "/config/missions/cable_bends.yaml");
  EXPECT_EQ(bends.plant.target.kind, auv::TargetKind::kCable);
  EXPECT_EQ(bends.plant.target.cable.size(), 4u);
  EXPECT_GT(bends.plant.current.speed_mps, 0.29);
  EXPECT_STREQ(auv::to_string(bends.plant.target.kind), "cable");
}

TEST(CableConfig, KindIsRequiredAndChecked) {
  const Variant missing("cable_tracking", "    kind: cable ", "    # no kind ");
  auto e = error_of(missing);
  EXPECT_EQ(e.key_path(), "plant.target.kind");
  EXPECT_TRUE(says(e, "missing")) << e.what();
  const Variant wrong("cable_tracking", "    kind: cable ", "    kind: pipeline ");
  e = error_of(wrong);
  EXPECT_EQ(e.key_path(), "plant.target.kind");
  EXPECT_TRUE(says(e, "pipeline")) << e.what();
}

TEST(CableConfig, FewerThanTwoPoints) {
  const Variant one("cable_tracking", kCablePoints, "    cable:\n      - {x_m: 0.0, y_m: 10.0}\n");
  const auto e = error_of(one);
  EXPECT_EQ(e.key_path(), "plant.target.cable");
  EXPECT_TRUE(says(e, "at least 2 points")) << e.what();
  EXPECT_TRUE(says(e, "has 1")) << e.what();
}

TEST(CableConfig, ZeroLengthSegmentNamesThePoint) {
  const Variant repeated("cable_tracking", kCablePoints,
                         "    cable:\n      - {x_m: 0.0, y_m: 10.0}\n      - {x_m: 500.0, y_m: 10.0}\n"
                         "      - {x_m: 500.0, y_m: 10.0}\n      - {x_m: 900.0, y_m: 10.0}\n");
  const auto e = error_of(repeated);
  EXPECT_EQ(e.key_path(), "plant.target.cable[2]");
  EXPECT_TRUE(says(e, "zero-length")) << e.what();
  EXPECT_TRUE(says(e, "cable[1]")) << e.what();
}

TEST(CableConfig, MissProbabilityOutsideZeroToOne) {
  for (const char* bad : {"1.0", "1.5", "-0.1"}) {
    const Variant v("cable_tracking", "    miss_probability: 0.1 ", std::string("    miss_probability: ") + bad + " ");
    const auto e = error_of(v);
    EXPECT_EQ(e.key_path(), "plant.target.miss_probability") << bad;
  }
  const Variant one("cable_tracking", "    miss_probability: 0.1 ", "    miss_probability: 1 ");
  EXPECT_TRUE(says(error_of(one), "[0, 1)"));
}

TEST(CableConfig, NegativeNoiseAndLookaheadBeyondTheSonarRange) {
  const Variant noise("cable_tracking", "    echo_noise_m: 0.2 ", "    echo_noise_m: -0.2 ");
  EXPECT_EQ(error_of(noise).key_path(), "plant.target.echo_noise_m");
  const Variant far("cable_tracking", "    lookahead_m: 20.0 ", "    lookahead_m: 400.0 ");
  const auto e = error_of(far);
  EXPECT_EQ(e.key_path(), "plant.target.lookahead_m");
  EXPECT_TRUE(says(e, "sonar_range_m")) << e.what();
}

TEST(CableConfig, AKeyOfTheOtherKindIsAnError) {
  const Variant fleeing_key_on_cable("cable_tracking", "    kind: cable ", "    kind: cable\n    speed_mps: 1.5 ");
  auto e = error_of(fleeing_key_on_cable);
  EXPECT_EQ(e.key_path(), "plant.target.speed_mps");
  EXPECT_TRUE(says(e, "fleeing_point only")) << e.what();
  const Variant cable_key_on_point("cable_tracking_paper", "    sonar_range_m: 1000.0",
                                   "    sonar_range_m: 1000.0\n    miss_probability: 0.1");
  e = error_of(cable_key_on_point);
  EXPECT_EQ(e.key_path(), "plant.target.miss_probability");
  EXPECT_TRUE(says(e, "cable only")) << e.what();
  const Variant guidance_key("cable_tracking_paper", "  bias_after_samples: 40",
                             "  bias_after_samples: 40\n  cable_direction_baseline_m: 10.0");
  EXPECT_EQ(error_of(guidance_key).key_path(), "guidance.cable_direction_baseline_m");
}

TEST(CableConfig, EchoLostAbortMustComeAfterTheWarning) {
  const Variant v("cable_tracking", "  echo_lost_abort_s: 30.0 ", "  echo_lost_abort_s: 4.0 ");
  const auto e = error_of(v);
  EXPECT_EQ(e.key_path(), "guidance.echo_lost_abort_s");
  EXPECT_TRUE(says(e, "echo_lost_warn_s")) << e.what();
}

TEST(CableConfig, EchoLostDefaultsWhenAbsent) {
  // The paper mission has no echo_lost keys: the defaults, which 10 % missed pings never reach.
  const auv::MissionConfig paper = auv::load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  EXPECT_DOUBLE_EQ(paper.guidance.echo_lost_warn_s, 5.0);
  EXPECT_DOUBLE_EQ(paper.guidance.echo_lost_abort_s, 30.0);
}
