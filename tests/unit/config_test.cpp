// Strict configuration: every kind of bad value is an error naming the file, the key path and why.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <regex>
#include <string>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "support/temp_mission.hpp"

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

using auv::test::read_text;

// A copy of the shipped mission with one text substitution (none when from is empty), in a
// temporary file whose relative references (vehicle, model) are made absolute so it loads from anywhere.
class MissionVariant : public auv::test::TempFile {
 public:
  MissionVariant(const std::string& from, const std::string& to)
      : TempFile(auv::test::absolute_references(
            from.empty() ? auv::test::mission_text("cable_tracking")
                         : auv::test::replaced(auv::test::mission_text("cable_tracking"), from, to))) {}
};

// Loads the variant and returns the error (fails the test when it loads).
auv::ConfigError expect_error(const MissionVariant& m) {
  try {
    auv::load_mission(m.path());
  } catch (const auv::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "the mission loaded although it is invalid";
  return auv::ConfigError("", "", "");
}

}  // namespace

TEST(MissionConfig, ShippedMissionsLoad) {
  for (const char* name : {"cable_tracking", "cable_tracking_paper"}) {
    const auv::MissionConfig m = auv::load_mission(kRepo + "/config/missions/" + name + ".yaml");
    const bool paper = std::string(name) == "cable_tracking_paper";
    EXPECT_EQ(m.name, name);
    EXPECT_DOUBLE_EQ(m.sample_period_s, 0.5);
    // The paper's world: Table 1 on the linear plant; the default: Hp 15 on the nonlinear vehicle.
    EXPECT_EQ(m.mpc.prediction_horizon, paper ? 5 : 15);
    EXPECT_EQ(m.plant.model, paper ? auv::PlantModel::kLinear : auv::PlantModel::kNonlinear);
    EXPECT_EQ(m.plant.noise.enabled, !paper);
    EXPECT_EQ(m.mpc.control_horizon, 3);
    EXPECT_EQ(m.mpc.ga.population, 100);
    EXPECT_EQ(m.mpc.ga.generations, 10);
    EXPECT_NEAR(m.mpc.rudder_limit_rad, auv::deg2rad(25), 1e-12);
    EXPECT_NEAR(m.vehicle.rudder_limit_rad, auv::deg2rad(25), 1e-12);
    EXPECT_DOUBLE_EQ(m.guidance.bias_m, 10.0);
    EXPECT_EQ(m.guidance.bias_after_samples, 40);
  }
  EXPECT_EQ(auv::load_mission(kRepo + "/config/missions/cable_tracking_paper.yaml").ticks, 300u);
}

TEST(MissionConfig, UnknownKeyIsNamed) {
  MissionVariant m("  bias_m: 10.0", "  bias_m: 10.0\n  bias_metres: 10.0");
  const auto e = expect_error(m);
  EXPECT_EQ(e.key_path(), "guidance.bias_metres");
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos);
  EXPECT_EQ(e.file(), m.path());
  EXPECT_NE(std::string(e.what()).find(m.path()), std::string::npos);
}

TEST(MissionConfig, MissingKeyIsNamed) {
  MissionVariant m("  control_horizon: 3 ", "  # control_horizon removed ");
  const auto e = expect_error(m);
  EXPECT_EQ(e.key_path(), "mpc.control_horizon");
  EXPECT_NE(e.reason().find("missing"), std::string::npos);
}

TEST(MissionConfig, WrongTypeIsNamed) {
  MissionVariant m("population: 100", "population: many");
  const auto e = expect_error(m);
  EXPECT_EQ(e.key_path(), "mpc.ga.population");
  EXPECT_NE(e.reason().find("integer"), std::string::npos);
  EXPECT_NE(e.reason().find("many"), std::string::npos);
}

TEST(MissionConfig, OutOfRangeIsNamed) {
  MissionVariant m("mutation_probability: 0.05", "mutation_probability: 1.5");
  const auto e = expect_error(m);
  EXPECT_EQ(e.key_path(), "mpc.ga.mutation_probability");
  EXPECT_NE(e.reason().find("out of range"), std::string::npos);
}

TEST(MissionConfig, NanIsRejected) {
  for (const char* bad : {".nan", "nan", "NaN", ".inf", "-.inf"}) {
    MissionVariant m("  q: 1.0 ", std::string("  q: ") + bad + " ");
    const auto e = expect_error(m);
    EXPECT_EQ(e.key_path(), "mpc.q") << bad;
    // strtod reads nan/inf (then "not finite"); YAML's .nan/.inf spellings are not numbers at all.
    EXPECT_NE(e.reason().find(bad), std::string::npos) << e.reason();
    EXPECT_NE(e.reason().find("expected a"), std::string::npos) << e.reason();
  }
}

TEST(MissionConfig, NumberWithUnitTextIsRejected) {
  MissionVariant m("sample_period_s: 0.5", "sample_period_s: 0.5 s");
  EXPECT_EQ(expect_error(m).key_path(), "mission.sample_period_s");
}

TEST(MissionConfig, CrossChecksAreNamed) {
  MissionVariant horizon("control_horizon: 3", "control_horizon: 16");  // Hp is 15
  EXPECT_EQ(expect_error(horizon).key_path(), "mpc.control_horizon");
  // Planning faster moves than the actuator slews (20 deg/s) would plan what it cannot fly.
  MissionVariant slew("rudder_rate_limit_deg_per_s: 20.0", "rudder_rate_limit_deg_per_s: 30.0");
  const auto s = expect_error(slew);
  EXPECT_EQ(s.key_path(), "mpc.rudder_rate_limit_deg_per_s");
  EXPECT_NE(s.reason().find("slew rate of 20"), std::string::npos) << s.reason();
  EXPECT_NEAR(auv::load_mission(MissionVariant("", "").path()).mpc.rudder_rate_limit_radps, auv::deg2rad(20), 1e-12);
  MissionVariant limit("rudder_limit_deg: 25.0", "rudder_limit_deg: 30.0");
  const auto e = expect_error(limit);
  EXPECT_EQ(e.key_path(), "mpc.rudder_limit_deg");
  EXPECT_NE(e.reason().find("steering limit"), std::string::npos);
}

TEST(MissionConfig, TheGoalWindowAndTheBiasMustFitInTheMission) {
  // 60 ticks of 0.5 s are 30 s: a 50 s window could never be held (it loaded before, and the flight
  // was flown for an outcome known in advance); a bias from tick 40 on never flies in 40 ticks.
  const auto load = [](const std::string& ticks, const std::string& hold_s) {
    using namespace auv::test;
    const std::string text =
        replaced(replaced(mission_text("cable_tracking"), "  ticks: 1000 ", "  ticks: " + ticks + " "),
                 "  hold_s: 50.0 ", "  hold_s: " + hold_s + " ");
    const TempFile f(absolute_references(text));
    return auv::load_mission(f.path());
  };
  const auto refusal = [&load](const std::string& ticks, const std::string& hold_s) {
    try {
      load(ticks, hold_s);
    } catch (const auv::ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << ticks << " ticks with hold_s " << hold_s << " loaded";
    return auv::ConfigError("", "", "");
  };
  const auto window = refusal("60", "50.0");
  EXPECT_EQ(window.key_path(), "goal.hold_s");
  EXPECT_NE(window.reason().find("longer than the mission (60 ticks of 0.5 s = 30 s)"), std::string::npos)
      << window.reason();
  EXPECT_EQ(load("60", "30.0").goal.hold_s, 30.0);  // the whole mission is allowed
  const auto bias = refusal("40", "20.0");
  EXPECT_EQ(bias.key_path(), "guidance.bias_after_samples");
  EXPECT_NE(bias.reason().find("after the mission's last (39)"), std::string::npos) << bias.reason();
  EXPECT_EQ(load("41", "20.0").guidance.bias_after_samples, 40);
}

TEST(MissionConfig, BadReferencedFileNamesThatFile) {
  MissionVariant m("../vehicles/nps_auv.yaml", "no_such_vehicle.yaml");
  // The relative path is resolved against the mission's directory; the error names the key and
  // the vehicle file it points to.
  try {
    auv::load_mission(m.path());
    FAIL() << "loaded with a missing vehicle file";
  } catch (const auv::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "vehicle");
    EXPECT_NE(e.reason().find("no_such_vehicle.yaml"), std::string::npos);
    EXPECT_NE(e.reason().find("no such file"), std::string::npos);
  }
}

TEST(MissionConfig, InvalidYamlIsReportedWithItsLine) {
  MissionVariant m("mission:\n", "mission: [unclosed\n");
  const auto e = expect_error(m);
  EXPECT_NE(e.reason().find("not valid YAML"), std::string::npos);
}

TEST(MissionConfig, ValuesForTheOtherGuidanceLawAreUnknownKeys) {
  // A waypoint mission must not carry the pursuit keys (they would silently do nothing). The cable's
  // steering (ilos, ilos_kappa) is a waypoint law's key too: given its lookahead it stays valid.
  MissionVariant m("  law: pure_pursuit ",
                   "  law: waypoints\n  acceptance_radius_vehicle_lengths: 2.0\n  lookahead_m: 20.0\n  waypoints:\n"
                   "    - {x_m: 0, y_m: 0}\n    - {x_m: 100, y_m: 100}\n ");
  // The cable goal's offset tolerance (goal:, before guidance: in the file) is the first such key
  // (a waypoint mission has a goal too: its hold window and calm vehicle); the pursuit keys of
  // guidance would be next.
  const auto e = expect_error(m);
  EXPECT_EQ(e.key_path(), "goal.offset_tolerance_m");
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos);
}

TEST(MissionConfig, DuplicateKeyNamesBothLines) {
  MissionVariant m("  q: 1.0 ", "  q: 2.0\n  q: 1.0 ");
  const auv::ConfigError e = expect_error(m);
  EXPECT_EQ(e.key_path(), "mpc.q");
  EXPECT_NE(e.reason().find("duplicate key"), std::string::npos) << e.what();
  EXPECT_TRUE(std::regex_search(e.reason(), std::regex("line [0-9]+ and on line [0-9]+"))) << e.what();
}

TEST(MissionConfig, PathKeysMustNameARegularFile) {
  MissionVariant dir("model: ../models/nps_auv_u1_5_nonlinear.yaml", "model: " + kRepo + "/config/models");
  const auv::ConfigError e = expect_error(dir);
  EXPECT_EQ(e.key_path(), "mpc.model");
  EXPECT_NE(e.reason().find("is a directory"), std::string::npos) << e.what();
  MissionVariant missing("vehicle: ../vehicles/nps_auv.yaml", "vehicle: /nonexistent/vehicle.yaml");
  const auv::ConfigError f = expect_error(missing);
  EXPECT_EQ(f.key_path(), "vehicle");
  EXPECT_NE(f.reason().find("no such file"), std::string::npos) << f.what();
}

TEST(MissionConfig, GoalAndStallTimeoutAreRead) {
  MissionVariant m("  stall_timeout_s: 10.0 ", "  stall_timeout_s: 5.0 ");
  const auto mission = auv::load_mission(m.path());
  EXPECT_DOUBLE_EQ(mission.stall_timeout_s, 5.0);
  MissionVariant short_stall("  stall_timeout_s: 10.0 ", "  stall_timeout_s: 1.0 ");
  EXPECT_EQ(expect_error(short_stall).key_path(), "mission.stall_timeout_s");
}

// Model checks: the numbers are legal one by one, the model they make is not.
class ModelFile {
 public:
  ModelFile(const std::string& base, const std::string& from, const std::string& to) : path_(temp_name()) {
    std::string text = read_text(kRepo + base);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(path_) << text;
  }
  ~ModelFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static std::string temp_name() {
    char name[] = "/tmp/auv_model_test_XXXXXX.yaml";
    const int fd = mkstemps(name, 5);
    EXPECT_GE(fd, 0);
    close(fd);
    return name;
  }
  std::string path_;
};

auv::ConfigError expect_model_error(const std::function<void()>& load) {
  try {
    load();
  } catch (const auv::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "the model loaded although it is invalid";
  return auv::ConfigError("", "", "");
}

TEST(ModelChecks, UnstableVehicleIsRejectedNamingTheEigenvalue) {
  ModelFile v("/config/vehicles/nps_auv.yaml", "  nr: -1.6e-2", "  nr: 1.6e-2");
  const auv::ConfigError e = expect_model_error([&] { auv::load_vehicle(v.path()); });
  EXPECT_EQ(e.file(), v.path());
  EXPECT_EQ(e.key_path(), "prime");
  EXPECT_TRUE(std::regex_search(e.reason(), std::regex("unstable: eigenvalue \\+[0-9.]+"))) << e.what();
}

TEST(ModelChecks, YawModelMustBeStableAndSteerable) {
  ModelFile unstable("/config/models/nps_auv_u1_5.yaml", "d: -0.22002", "d: 0.22002");
  const auv::ConfigError e = expect_model_error([&] { auv::load_yaw_model(unstable.path()); });
  EXPECT_NE(e.reason().find("unstable: eigenvalue +0.22002"), std::string::npos) << e.what();
  ModelFile numb("/config/models/nps_auv_u1_5.yaml", "f: -0.07217", "f: 0.0");
  const auv::ConfigError f = expect_model_error([&] { auv::load_yaw_model(numb.path()); });
  EXPECT_EQ(f.key_path(), "f");
  EXPECT_NE(f.reason().find("no control authority"), std::string::npos) << f.what();
  // The shipped models pass.
  auv::load_yaw_model(kRepo + "/config/models/nps_auv_u1_5.yaml");
  auv::load_vehicle(kRepo + "/config/vehicles/nps_auv.yaml");
}

// Every YAML file is read within limits: one document, a bounded size, depth and expansion (aliases
// counted each time they are used), text values without control characters. Each case used to
// hang, abort or silently read something else.
namespace {
std::string alias_bomb(int levels) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= levels; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) text += (j ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  return text;
}
auv::ConfigError load_error(const std::string& path) {
  try {
    auv::load_mission(path);
  } catch (const auv::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded";
  return auv::ConfigError("", "", "");
}
}  // namespace

TEST(YamlLimits, AnAliasBombIsRefusedNotExpanded) {
  auv::test::TempFile bomb(alias_bomb(9));  // 10^10 nodes expanded, about 600 bytes
  const auv::ConfigError e = load_error(bomb.path());
  EXPECT_NE(e.reason().find("more than"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("alias"), std::string::npos) << e.what();
}

TEST(YamlLimits, DeepNestingIsRefused) {
  auv::test::TempFile deep("mission: " + std::string(40, '[') + std::string(40, ']') + "\n");
  const auv::ConfigError e = load_error(deep.path());
  EXPECT_NE(e.reason().find("nested deeper than"), std::string::npos) << e.what();
  // yaml-cpp's own guard refuses far deeper ones while it parses (its message: "bad file").
  auv::test::TempFile deeper("mission: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  EXPECT_NE(load_error(deeper.path()).reason().find("not valid YAML"), std::string::npos);
}

TEST(YamlLimits, ASecondDocumentIsRefused) {
  MissionVariant two("", "");
  {
    std::ofstream out(two.path(), std::ios::app);
    out << "---\nmission: {ticks: 5}\n";
  }
  const auv::ConfigError e = load_error(two.path());
  EXPECT_NE(e.reason().find("2 YAML documents"), std::string::npos) << e.what();
}

TEST(YamlLimits, AFileWhoseReadFailsIsNamedWithTheCause) {
  // /proc/self/mem is a regular file whose read at offset 0 fails (EIO): it used to abort (134).
  const auv::ConfigError e = load_error("/proc/self/mem");
  EXPECT_EQ(e.file(), "/proc/self/mem");
  EXPECT_NE(e.reason().find("cannot read"), std::string::npos) << e.what();
}

TEST(YamlLimits, AnOversizedFileIsRefused) {
  auv::test::TempFile big("# " + std::string(5 << 20, 'x') + "\nmission: {}\n");
  const auv::ConfigError e = load_error(big.path());
  EXPECT_NE(e.reason().find("larger than"), std::string::npos) << e.what();
}

TEST(YamlLimits, ControlCharactersInTextsAndPathsAreRefused) {
  // "\0" in a double-quoted path used to end the path there: another file was read.
  MissionVariant nul("vehicle: ../vehicles/nps_auv.yaml", "vehicle: \"../vehicles/nps_auv.yaml\\0.bak\"");
  const auv::ConfigError a = expect_error(nul);
  EXPECT_EQ(a.key_path(), "vehicle");
  EXPECT_NE(a.reason().find("control character"), std::string::npos) << a.what();
  MissionVariant newline("  name: cable_tracking", "  name: \"cable\\ntracking\"");
  EXPECT_EQ(expect_error(newline).key_path(), "mission.name");
  MissionVariant bad_utf8("  name: cable_tracking",
                          "  name: cable\xff"
                          "tracking");  // a raw byte
  EXPECT_NE(expect_error(bad_utf8).reason().find("UTF-8"), std::string::npos);
}

TEST(YamlLimits, ATextLongerThanTheLimitIsRefused) {
  MissionVariant long_name("  name: cable_tracking", "  name: " + std::string(100000, 'n'));
  const auv::ConfigError e = expect_error(long_name);
  EXPECT_EQ(e.key_path(), "mission.name");
  EXPECT_NE(e.reason().find("longer than"), std::string::npos) << e.what();
}
