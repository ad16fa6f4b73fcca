// Command line of every program: positional arguments, --options, and the four questions every
// executable answers: --help, --example (an annotated config it accepts), --interface (topics),
// --version. Everything they print fits in kHelpColumns.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/exit_codes.hpp"

namespace auv {

// The widest line --help, --example and --interface print.
constexpr std::size_t kHelpColumns = 100;

struct CliOption {
  std::string name;   // without the dashes: "domain"
  std::string value;  // value placeholder, empty for a flag: "N"
  std::string help;
};

// One exit code a program can return, and what it means for that program (empty: the meaning of
// exit_codes.hpp's table).
struct ExitCodeUse {
  int code;
  std::string meaning;
};

struct ProgramInfo {
  std::string name;         // auv_plant
  std::string summary;      // one line
  std::string usage;        // "auv_plant MISSION [options]"; lines longer than kHelpColumns are wrapped
  std::string description;  // what it does, how it ends; lines longer than kHelpColumns are wrapped
  std::string interface;    // what it reads and writes (topics, files); rows too wide are wrapped
  std::string example;      // an annotated config it accepts; printed as it is
  std::vector<CliOption> options;
  std::vector<ExitCodeUse> exit_codes;  // every code it can return (empty: 0, 1 and 2), for --help
};

// The options every DDS process takes.
std::vector<CliOption> dds_cli_options();

// The --help text (what CommandLine prints on --help), every line at most kHelpColumns wide.
std::string help_text(const ProgramInfo& info);

// "auv_plant 0.1.0 (git 1a2b3c4d5e6f)": the CMake project version and the git revision built.
std::string version_line(const std::string& program);

// Wraps each line of text longer than width at spaces (not inside [...]); a continuation line is
// indented by `hanging` spaces, or, when hanging is npos, aligned with the line's text: after its
// indent and, for an indented table row, after its first gap of two or more spaces.
std::string wrap_lines(const std::string& text, std::size_t width = kHelpColumns,
                       std::size_t hanging = std::string::npos);

class CommandLine {
 public:
  // Prints and exits on --help, --example, --interface, --version (0) and on a bad command line
  // (kExitUsage).
  CommandLine(const ProgramInfo& info, int argc, char** argv, std::size_t min_positional, std::size_t max_positional);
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
