// The mission file's parameter declarations: consistent in themselves, the loader reads through
// them, the generated example flies, and every shipped mission loads to the values it always had.
#include <gtest/gtest.h>

#include <dirent.h>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "auv/common/angles.hpp"
#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/params.hpp"
#include "params_docs.hpp"
#include "support/temp_mission.hpp"

namespace {

using auv::params::ParamDecl;
using auv::params::ParamType;
const std::string kRepo = AUV_SOURCE_DIR;

bool within(const ParamDecl& d, double v) { return v >= d.min && (d.max_exclusive ? v < d.max : v <= d.max); }

auv::ConfigError error_of(const std::string& text) {
  const auv::test::TempFile f(auv::test::absolute_references(text));
  try {
    auv::load_mission(f.path());
  } catch (const auv::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "the mission loaded although it is invalid";
  return auv::ConfigError("", "", "");
}

}  // namespace

TEST(ParamDeclarations, DefaultsParseAndLieInTheirRange) {
  for (const ParamDecl& d : auv::params::mission_params().all()) {
    EXPECT_FALSE(d.meaning.empty()) << d.key << " says nothing about what it means";
    if (d.default_yaml.empty()) continue;
    switch (d.type) {
      case ParamType::kNumber:
        EXPECT_TRUE(within(d, auv::params::default_number(d))) << d.key;
        break;
      case ParamType::kInteger: {
        const auto v = auv::params::default_integer(d);
        EXPECT_TRUE(v >= d.int_min && v <= d.int_max) << d.key;
        break;
      }
      case ParamType::kBool:
        auv::params::default_boolean(d);
        break;
      case ParamType::kEnum:
        EXPECT_NE(std::find(d.choices.begin(), d.choices.end(), d.default_yaml), d.choices.end()) << d.key;
        break;
      default:
        ADD_FAILURE() << d.key << ": a default for a " << auv::params::to_string(d.type);
    }
  }
}

TEST(ParamDeclarations, ConditionsNameDeclaredKeysAndTheirValues) {
  const auto& table = auv::params::mission_params();
  for (const ParamDecl& d : table.all()) {
    for (const auto& c : d.applies_when) {
      const ParamDecl* other = table.find(c.key);
      ASSERT_NE(other, nullptr) << d.key << " applies when " << c.key << ", which is not declared";
      for (const std::string& v : c.values) {
        if (other->type == ParamType::kEnum)
          EXPECT_NE(std::find(other->choices.begin(), other->choices.end(), v), other->choices.end())
              << d.key << ": " << v;
        else EXPECT_TRUE(other->type == ParamType::kBool && (v == "true" || v == "false")) << d.key << ": " << v;
      }
    }
    if (d.type == ParamType::kList) {
      EXPECT_FALSE(table.children(d.key).empty()) << d.key << " declares no entry keys";
    }
  }
}

TEST(ParamDeclarations, DeclaredKeyOfAListEntry) {
  EXPECT_EQ(auv::params::declared_key("guidance.waypoints[12].x_m"), "guidance.waypoints[].x_m");
  EXPECT_EQ(auv::params::declared_key("mpc.ga.population"), "mpc.ga.population");
}

TEST(ParamDeclarations, TheExampleIsGeneratedAndFlies) {
  const std::string example = auv::example_mission_yaml();
  EXPECT_EQ(example, auv::params::example_mission());
  EXPECT_EQ(example.rfind("# yaml-language-server: $schema=../mission.schema.json\n", 0), 0u);
  // Every declared key is in it, set or commented out.
  for (const ParamDecl& d : auv::params::mission_params().all()) {
    const auto dot = d.key.find_last_of('.');
    const std::string name = dot == std::string::npos ? d.key : d.key.substr(dot + 1);
    EXPECT_NE(example.find(name + ":"), std::string::npos) << d.key;
  }
  const auv::test::TempFile f(auv::test::absolute_references(example));
  const auv::MissionConfig m = auv::load_mission(f.path());
  EXPECT_EQ(m.name, "cable_tracking");
  EXPECT_EQ(m.plant.target.kind, auv::TargetKind::kCable);
  EXPECT_EQ(m.guidance.steering, auv::Steering::kIlos);
  EXPECT_EQ(m.mpc.schedule.size(), 5u);
  EXPECT_DOUBLE_EQ(m.stall_timeout_s, 10.0);
}

TEST(ParamDeclarations, SchemaClosesEveryMap) {
  const auto schema = auv::params::json_schema(auv::params::mission_params());
  EXPECT_EQ(schema["additionalProperties"], false);
  EXPECT_EQ(schema["properties"]["mpc"]["properties"]["ga"]["additionalProperties"], false);
  EXPECT_EQ(schema["properties"]["guidance"]["properties"]["waypoints"]["items"]["additionalProperties"], false);
  EXPECT_EQ(schema["properties"]["mpc"]["properties"]["prediction_horizon"]["maximum"], 100);
  EXPECT_EQ(schema["properties"]["plant"]["properties"]["target"]["properties"]["miss_probability"]["exclusiveMaximum"],
            1.0);
  EXPECT_EQ(schema["properties"]["guidance"]["properties"]["law"]["enum"].size(), 3u);
}

TEST(ParamReader, ExclusiveBoundAndBoundFromAnotherKey) {
  const std::string cable = auv::test::mission_text("cable_tracking");
  const auto e = error_of(auv::test::replaced(cable, "miss_probability: 0.1 ", "miss_probability: 1 "));
  EXPECT_EQ(e.key_path(), "plant.target.miss_probability");
  EXPECT_NE(e.reason().find("out of range [0, 1)"), std::string::npos) << e.reason();
  // echo_lost_warn_s is at least one sample period (0.5 s here).
  const auto w = error_of(auv::test::replaced(cable, "echo_lost_warn_s: 5.0", "echo_lost_warn_s: 0.2"));
  EXPECT_EQ(w.key_path(), "guidance.echo_lost_warn_s");
  EXPECT_NE(w.reason().find("[0.5, 1e+06]"), std::string::npos) << w.reason();
}

TEST(ParamReader, UnknownKeyInAnyMapIsNamed) {
  const std::string wp = auv::test::mission_text("waypoints");
  const auto e =
      error_of(auv::test::replaced(wp, "  prediction_horizon: 15", "  horizonn: 10\n  prediction_horizon: 15"));
  EXPECT_EQ(e.key_path(), "mpc.horizonn");
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos);
}

// Every shipped mission, against values written down by hand from the files (and the vehicle and
// model files they name) before the loader read through declarations.
TEST(ShippedMissions, LoadToTheirValues) {
  std::set<std::string> names;
  if (DIR* dir = opendir((kRepo + "/config/missions").c_str())) {
    while (const dirent* e = readdir(dir)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) names.insert(n.substr(0, n.size() - 5));
    }
    closedir(dir);
  }
  EXPECT_EQ(names.size(), 8u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const auv::MissionConfig m = auv::load_mission(kRepo + "/config/missions/" + name + ".yaml");
    const bool paper = name.find("_paper") != std::string::npos;
    const bool cable = name.rfind("cable", 0) == 0;
    EXPECT_EQ(m.name, name);
    EXPECT_DOUBLE_EQ(m.sample_period_s, 0.5);
    EXPECT_EQ(m.clock, auv::ClockMode::kLockstep);
    EXPECT_EQ(m.vehicle_id, 1u);
    EXPECT_DOUBLE_EQ(m.stall_timeout_s, 10.0);
    EXPECT_EQ(m.plant.model, paper ? auv::PlantModel::kLinear : auv::PlantModel::kNonlinear);
    EXPECT_EQ(m.plant.inner_steps, 10);
    EXPECT_EQ(m.plant.noise.enabled, !paper);
    EXPECT_EQ(m.plant.noise.seed, 7u);
    EXPECT_DOUBLE_EQ(m.plant.noise.position_m, paper ? 0.0 : 0.5);
    EXPECT_DOUBLE_EQ(m.plant.noise.position_correlation_s, paper ? 0.0 : 300.0);
    EXPECT_DOUBLE_EQ(m.plant.noise.heading_rad, auv::deg2rad(paper ? 0.0 : 0.2));
    EXPECT_DOUBLE_EQ(m.plant.current.direction_rad, auv::deg2rad(90.0));
    EXPECT_DOUBLE_EQ(m.goal.hold_s, 50.0);
    EXPECT_DOUBLE_EQ(m.goal.rudder_swing_max_rad, auv::deg2rad(10.0));
    EXPECT_DOUBLE_EQ(m.goal.heading_swing_max_rad, auv::deg2rad(cable ? 6.0 : 10.0));
    EXPECT_DOUBLE_EQ(m.goal.limit_cycle_heading_swing_rad, auv::deg2rad(4.0));
    EXPECT_EQ(m.goal.limit_cycle_periods, 3);
    EXPECT_DOUBLE_EQ(m.goal.limit_cycle_max_period_s, 60.0);
    EXPECT_EQ(m.mpc.solver, auv::SolverKind::kGa);
    EXPECT_EQ(m.mpc.prediction_horizon, paper ? 5 : 15);
    EXPECT_EQ(m.mpc.control_horizon, 3);
    EXPECT_DOUBLE_EQ(m.mpc.q, 1.0);
    EXPECT_DOUBLE_EQ(m.mpc.r, 0.5);
    EXPECT_DOUBLE_EQ(m.mpc.rudder_limit_rad, auv::deg2rad(25.0));
    EXPECT_DOUBLE_EQ(m.mpc.rudder_rate_limit_radps, paper ? 0.0 : auv::deg2rad(20.0));
    EXPECT_EQ(m.mpc.schedule.size(), paper ? 0u : 5u);
    EXPECT_FALSE(m.mpc.offset_free.enabled);
    EXPECT_DOUBLE_EQ(m.mpc.offset_free.filter_gain, name == "cable_bends" ? 0.1 : 0.3);
    EXPECT_EQ(m.mpc.ga.population, 100);
    EXPECT_EQ(m.mpc.ga.generations, 10);
    EXPECT_DOUBLE_EQ(m.mpc.ga.mutation_probability, 0.05);
    EXPECT_DOUBLE_EQ(m.mpc.ga.crossover_probability, 0.1);
    EXPECT_EQ(m.mpc.ga.elites, 1);
    EXPECT_EQ(m.mpc.ga.seed, 1u);
    EXPECT_EQ(m.mpc.ga.encoding, auv::GaEncoding::kBinary);
    EXPECT_EQ(m.mpc.ga.bits_per_gene, 12);
    EXPECT_TRUE(m.mpc.ga.gray_code);
    EXPECT_EQ(m.mpc.ga.selection, auv::GaSelection::kSus);
    EXPECT_EQ(m.mpc.ga.fitness, auv::GaFitness::kInverse);
    EXPECT_TRUE(m.mpc.ga.seed_hold);
    EXPECT_TRUE(m.mpc.ga.seed_zero);
    EXPECT_FALSE(m.mpc.ga.warm_start);
    if (cable) {
      EXPECT_EQ(m.guidance.law, auv::GuidanceLaw::kPurePursuit);
      EXPECT_DOUBLE_EQ(m.guidance.navigation_constant, 1.0);
      EXPECT_DOUBLE_EQ(m.guidance.bias_m, 10.0);
      EXPECT_EQ(m.guidance.bias_after_samples, 40);
      EXPECT_DOUBLE_EQ(m.goal.offset_tolerance_m, 1.0);
      EXPECT_DOUBLE_EQ(m.guidance.echo_lost_warn_s, 5.0);
      EXPECT_DOUBLE_EQ(m.guidance.echo_lost_abort_s, 30.0);
      EXPECT_TRUE(m.plant.target.enabled);
      EXPECT_EQ(m.plant.target.kind, paper ? auv::TargetKind::kFleeingPoint : auv::TargetKind::kCable);
      EXPECT_EQ(m.guidance.steering, paper ? auv::Steering::kPursuit : auv::Steering::kIlos);
      EXPECT_DOUBLE_EQ(m.plant.target.sonar_range_m, paper ? 1000.0 : 300.0);
      if (paper) {
        EXPECT_DOUBLE_EQ(m.plant.target.y0_m, 10.0);
        EXPECT_DOUBLE_EQ(m.plant.target.speed_mps, 1.5);
      } else {
        EXPECT_DOUBLE_EQ(m.guidance.ilos_kappa, 1.0);
        EXPECT_DOUBLE_EQ(m.guidance.cable_direction_baseline_m, 15.0);
        EXPECT_DOUBLE_EQ(m.guidance.cable_direction_filter_gain, 0.1);
        EXPECT_DOUBLE_EQ(m.plant.target.lookahead_m, 20.0);
        EXPECT_DOUBLE_EQ(m.plant.target.echo_noise_m, 0.2);
        EXPECT_DOUBLE_EQ(m.plant.target.miss_probability, 0.1);
        EXPECT_EQ(m.plant.target.seed, name == "cable_bends" ? 23u : 11u);
        EXPECT_EQ(m.plant.target.cable.size(), name == "cable_bends" ? 4u : 2u);
      }
    } else {
      EXPECT_EQ(m.guidance.law, auv::GuidanceLaw::kWaypoints);
      EXPECT_FALSE(m.plant.target.enabled);
      EXPECT_EQ(m.guidance.waypoints.size(), name == "waypoints_zigzag_paper" ? 9u : 7u);
      EXPECT_NEAR(m.guidance.acceptance_radius_m, 2.0 * m.vehicle.length_m, 1e-12);
      EXPECT_EQ(m.guidance.steering, paper ? auv::Steering::kPursuit : auv::Steering::kLos);
      EXPECT_EQ(m.guidance.current.enabled, !paper);
      EXPECT_EQ(m.mpc.reference_preview, !paper);
      EXPECT_EQ(m.guidance.preview_ticks, paper ? 0 : 15);
      if (!paper) {
        EXPECT_DOUBLE_EQ(m.guidance.lookahead_m, 20.0);
        EXPECT_DOUBLE_EQ(m.guidance.current.filter_s, 30.0);
        EXPECT_DOUBLE_EQ(m.guidance.current.unreachable_abort_s, 60.0);
      }
      EXPECT_DOUBLE_EQ(m.plant.current.speed_mps, name.find("current") != std::string::npos ? 1.0 : 0.0);
    }
  }
}
