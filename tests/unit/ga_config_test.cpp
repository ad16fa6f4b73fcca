// The mpc.ga section of a mission file: every GA variant is read into GaParams, and every misuse
// of its keys is an error naming the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "support/temp_mission.hpp"

using namespace auv;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

// The shipped cable mission with its mpc.ga section replaced by `ga` (the lines under "  ga:").
std::string with_ga_section(const std::string& ga) {
  std::string text = auv::test::mission_text("cable_tracking");
  const auto at = text.find("\n  ga:");
  EXPECT_NE(at, std::string::npos) << "test setup: no mpc.ga section in the mission";
  // The section ends at the first line that is not indented below it (or at the end).
  std::size_t end = text.find('\n', at + 1) + 1;
  while (end < text.size() && text.compare(end, 4, "    ") == 0) end = std::min(text.find('\n', end), text.size()) + 1;
  return auv::test::absolute_references(text.substr(0, at) + "\n  ga:\n" + ga +
                                        (end < text.size() ? text.substr(end) : ""));
}

class GaVariant : public auv::test::TempFile {
 public:
  explicit GaVariant(const std::string& ga) : TempFile(with_ga_section(ga)) {}
  GaParams load() const { return load_mission(path()).mpc.ga; }
  ConfigError error() const {
    try {
      load_mission(path());
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "the mission loaded although its mpc.ga is invalid";
    return ConfigError("", "", "");
  }
};

const std::string kTable1 =
    "    population: 100\n    generations: 10\n    mutation_probability: 0.05\n"
    "    crossover_probability: 0.1\n    elites: 1\n    seed: 1\n";

}  // namespace

TEST(GaConfig, ReadsTheBinaryGaWithItsSeeds) {
  const GaParams p = GaVariant(kTable1 +
                               "    encoding: binary\n    bits_per_gene: 14\n    gray_code: true\n"
                               "    selection: sus\n    fitness: window\n"
                               "    first_generation: {hold: true, previous_plan: true}\n")
                         .load();
  EXPECT_EQ(p.population, 100);
  EXPECT_EQ(p.generations, 10);
  EXPECT_EQ(p.encoding, GaEncoding::kBinary);
  EXPECT_EQ(p.bits_per_gene, 14);
  EXPECT_TRUE(p.gray_code);
  EXPECT_EQ(p.selection, GaSelection::kSus);
  EXPECT_EQ(p.fitness, GaFitness::kWindow);
  EXPECT_TRUE(p.seed_hold);
  EXPECT_FALSE(p.seed_zero);
  EXPECT_TRUE(p.warm_start);
}

TEST(GaConfig, ReadsTheRealCodedTournamentGaWithARandomStart) {
  // Without first_generation the first generation is random only (the paper without a-priori knowledge).
  const GaParams p = GaVariant(kTable1 + "    encoding: real\n    selection: tournament\n").load();
  EXPECT_EQ(p.encoding, GaEncoding::kReal);
  EXPECT_EQ(p.selection, GaSelection::kTournament);
  EXPECT_FALSE(p.seed_hold);
  EXPECT_FALSE(p.seed_zero);
  EXPECT_FALSE(p.warm_start);
}

TEST(GaConfig, TheShippedMissionsStateTheirWholeGa) {
  for (const char* name : {"cable_tracking", "cable_tracking_paper", "waypoints", "waypoints_current"}) {
    const GaParams p = load_mission(kRepo + "/config/missions/" + name + ".yaml").mpc.ga;
    // Table 1
    EXPECT_EQ(p.population, 100) << name;
    EXPECT_EQ(p.generations, 10) << name;
    EXPECT_DOUBLE_EQ(p.mutation_probability, 0.05) << name;
    EXPECT_DOUBLE_EQ(p.crossover_probability, 0.1) << name;
    // The shipped default needs no history, so that a restarted MPC answers as the first one did.
    EXPECT_FALSE(p.warm_start) << name;
  }
}

namespace {
void expect_error(const std::string& ga, const std::string& key, const std::string& words) {
  const ConfigError e = GaVariant(ga).error();
  EXPECT_EQ(e.key_path(), key) << e.what();
  EXPECT_NE(e.reason().find(words), std::string::npos) << e.reason();
}
}  // namespace

TEST(GaConfig, MisusedKeysAreNamed) {
  expect_error(kTable1 + "    selection: roulette\n    fitness: inverse\n", "mpc.ga.encoding", "missing");
  expect_error(kTable1 + "    encoding: binary\n    gray_code: false\n    selection: roulette\n    fitness: inverse\n",
               "mpc.ga.bits_per_gene", "missing");
  expect_error(kTable1 +
                   "    encoding: binary\n    bits_per_gene: 31\n    gray_code: false\n"
                   "    selection: roulette\n    fitness: inverse\n",
               "mpc.ga.bits_per_gene", "out of range");
  expect_error(kTable1 + "    encoding: real\n    bits_per_gene: 12\n    selection: tournament\n",
               "mpc.ga.bits_per_gene", "binary only");
  expect_error(kTable1 + "    encoding: real\n    selection: roulette\n", "mpc.ga.fitness", "missing");
  expect_error(kTable1 + "    encoding: real\n    selection: tournament\n    fitness: inverse\n", "mpc.ga.fitness",
               "roulette or sus only");
  expect_error(kTable1 + "    encoding: real\n    selection: rank\n", "mpc.ga.selection", "rank");
  expect_error(kTable1 + "    encoding: real\n    selection: tournament\n    first_generation: {holds: true}\n",
               "mpc.ga.first_generation.holds", "unknown key");
  // The key of the first version: say what replaced it.
  expect_error(kTable1 + "    warm_start: true\n    encoding: real\n    selection: tournament\n", "mpc.ga.warm_start",
               "first_generation");
}
