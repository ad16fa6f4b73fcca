// What auv_identify writes (identify_report.hpp): produced_by with paths of no machine, the YAML
// numbers, and a model file that the loader every process uses accepts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "identification.hpp"
#include "identify_report.hpp"

using namespace auv;
using namespace auv::identify;

TEST(IdentifyReport, PathsAreMadeRelativeToTheDirectoryRunIn) {
  EXPECT_EQ(portable_path("config/missions/x.yaml", "/a/repo"), "config/missions/x.yaml");
  EXPECT_EQ(portable_path("/a/repo/config/x.yaml", "/a/repo"), "config/x.yaml");
  EXPECT_EQ(portable_path("/a/other/x.yaml", "/a/repo"), "../other/x.yaml");
  EXPECT_EQ(portable_path("/a/other/x.yaml", ""), "x.yaml");
  EXPECT_EQ(portable_path("", "/a/repo"), "");
}

TEST(IdentifyReport, TheCommandLineIsPortableAndQuoted) {
  const char* argv[] = {
      "/a/repo/build/auv_identify", "cable_tracking", "--out=/a/repo/m.yaml", "--out", "my model.yaml", "it's"};
  EXPECT_EQ(command_line(6, argv, "/a/repo"),
            "build/auv_identify cable_tracking --out=m.yaml --out 'my model.yaml' 'it'\\''s'");
}

TEST(IdentifyReport, YamlNumbersAndStrings) {
  EXPECT_EQ(yaml_number(1.0), "1.0");
  EXPECT_EQ(yaml_number(-0.0), "0.0");
  EXPECT_EQ(yaml_number(-0.3361234567), "-0.336123");
  EXPECT_EQ(yaml_number(2e6), "2e+06");
  EXPECT_EQ(yaml_quoted("a \"b\" \\c"), "\"a \\\"b\\\" \\\\c\"");
  EXPECT_EQ(fmt("%.2f", 1.5), "1.50");
}

TEST(IdentifyReport, TheModelFileLoadsAndTheReportNamesTheMission) {
  const MissionConfig mission = load_mission(std::string(AUV_SOURCE_DIR) + "/config/missions/cable_tracking.yaml");
  ExperimentSpec spec;
  spec.samples = 400;
  const Identification id =
      run_identification(mission, spec, 2.0, Structure::kYawRate, "auv_identify cable_tracking --out m.yaml");
  EXPECT_EQ(id.model.speed_mps, mission.vehicle.speed_mps);
  EXPECT_EQ(id.step_n, static_cast<std::size_t>(std::ceil(120.0 / mission.sample_period_s)) + 1);
  const std::string file = testing::TempDir() + "identify_report_test_model.yaml";
  std::ofstream(file) << model_file_text(mission, id, true);
  const YawModelParams loaded = load_yaw_model(file);
  std::remove(file.c_str());
  EXPECT_EQ(loaded.produced_by, "auv_identify cable_tracking --out m.yaml");
  EXPECT_NEAR(loaded.d, id.model.d, 1e-6 * std::abs(id.model.d));
  EXPECT_NE(model_file_text(mission, id, true).find("# produced_by was run in the repository root.\n"),
            std::string::npos);
  EXPECT_NE(model_file_text(mission, id, false).find("relative to the directory it was run in"), std::string::npos);
  const std::string report = report_text(mission, id);
  EXPECT_EQ(report.rfind("auv_identify: mission " + mission.name + ", vehicle ", 0), 0u) << report;
  EXPECT_NE(report.find("experiment: 400 samples"), std::string::npos) << report;
  EXPECT_NE(report.find("validation on a fresh PRBS record (seed 2)"), std::string::npos) << report;
}
