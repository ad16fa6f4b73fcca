// auv_loop_analysis --json (auv::analysis::to_json): the keys and figures the old printf wrote
// (scripts/robustness.py reads them), valid JSON whatever the mission's name.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "auv/common/json.hpp"
#include "auv/common/mission_config.hpp"
#include "loop_analysis.hpp"

using namespace auv;

namespace {
const std::string kRepo = AUV_SOURCE_DIR;

// The text the program printed before: %.10g of each figure.
double ten_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return std::stod(buf);
}

void expect_pole(const Json& j, const analysis::Pole& p) {
  EXPECT_EQ(j["re"].get<double>(), ten_digits(p.z.real()));
  EXPECT_EQ(j["im"].get<double>(), ten_digits(p.z.imag()));
  EXPECT_EQ(j["magnitude"].get<double>(), ten_digits(p.magnitude));
  EXPECT_EQ(j["damping"].get<double>(), ten_digits(p.damping));
  EXPECT_EQ(j["period_s"].get<double>(), ten_digits(p.period_s));
}
}  // namespace

TEST(LoopAnalysisJson, TheFiguresOfTheTextInOrder) {
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  const analysis::LoopAnalysis a = analysis::analyse_loop(m);
  const std::string text = analysis::to_json(m, a);
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line
  const Json j = Json::parse(text);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"mission", "speed_mps", "k_psi", "k_r", "k_u", "stable", "dominant",
                                            "least_damped", "model_dominant"}));
  EXPECT_EQ(j["mission"], m.name);
  EXPECT_EQ(j["speed_mps"].get<double>(), ten_digits(m.vehicle.speed_mps));
  EXPECT_EQ(j["k_psi"].get<double>(), ten_digits(a.gains.k_psi));
  EXPECT_EQ(j["stable"], a.stable);
  expect_pole(j["dominant"], a.dominant);
  expect_pole(j["least_damped"], a.least_damped);
  expect_pole(j["model_dominant"], a.model_dominant);
}

TEST(LoopAnalysisJson, AnyNameGivesValidJson) {
  MissionConfig m = load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml");
  m.name = "q\"b\\s\x02\xfe";
  const Json j = Json::parse(analysis::to_json(m, analysis::analyse_loop(m)));
  EXPECT_EQ(j["mission"], "q\"b\\s\x02\xef\xbf\xbd");
}
