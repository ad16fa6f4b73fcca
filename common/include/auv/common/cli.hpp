// Command line of every program: positional arguments, --options, and the three questions every
// executable answers: --help, --example (an annotated config it accepts), --interface (topics).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace auv {

struct CliOption {
  std::string name;   // without the dashes: "domain"
  std::string value;  // value placeholder, empty for a flag: "N"
  std::string help;
};

struct ProgramInfo {
  std::string name;         // auv_plant
  std::string summary;      // one line
  std::string usage;        // "auv_plant MISSION [options]"
  std::string description;  // a few lines: what it does, how it ends, exit codes
  std::string interface;    // what it reads and writes (topics, files)
  std::string example;      // an annotated config it accepts
  std::vector<CliOption> options;
};

// The options every DDS process takes.
std::vector<CliOption> dds_cli_options();

// Exit codes shared by every program.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;  // bad command line or bad configuration

class CommandLine {
 public:
  // Prints and exits on --help, --example, --interface (0) and on a bad command line (2).
  CommandLine(const ProgramInfo& info, int argc, char** argv, std::size_t min_positional,
              std::size_t max_positional);
  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  // A numeric option; exits with a usage error when it is not an integer in [min, max].
  long integer_or(const std::string& name, long fallback, long min, long max) const;
  [[noreturn]] void usage_error(const std::string& message) const;

 private:
  const ProgramInfo& info_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

// A mission given by name (cable_tracking) or by path (some/dir/file.yaml). Names resolve to
// config/missions/<name>.yaml of the repository. Exits with a usage error when nothing is found.
std::string resolve_mission_path(const CommandLine& cli, const std::string& name_or_path);

// The mission named by the first positional argument, loaded strictly; on a bad file, prints the
// file, key and reason and exits with kExitConfigError (before any DDS entity exists).
struct MissionConfig;
MissionConfig load_mission_or_exit(const CommandLine& cli, const std::string& program);

// --vehicle N (every DDS process, auv_sim) and --start X,Y,PSI_DEG (the vehicle sides, auv_sim):
// the launch parameters of one vehicle of a fleet, applied by load_mission_or_exit.
CliOption vehicle_cli_option();
CliOption start_cli_option();

// The option --clock lockstep|realtime (for the vehicle-side programs), applied over the mission's.
CliOption clock_cli_option();
void apply_clock_option(const CommandLine& cli, MissionConfig& mission);

// The annotated default mission file, embedded at build time (for --example).
const char* example_mission_yaml();

}  // namespace auv
