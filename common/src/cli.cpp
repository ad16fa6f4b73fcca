#include "auv/common/cli.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "auv/common/angles.hpp"
#include "auv/common/config_dir.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/params.hpp"
#include "auv/common/version.hpp"

namespace auv {

std::vector<CliOption> dds_cli_options() {
  return {
      {"domain", "N", "DDS domain id (default: $AUV_DOMAIN_ID, else 0)"},
      {"qos", "FILE",
       "Fast DDS XML QoS profiles (default: $FASTRTPS_DEFAULT_PROFILES_FILE, else config/qos/auv_qos.xml)"},
      {"security-dir", "DIR",
       "DDS-Security credentials from scripts/make_security.sh (default: $AUV_SECURITY_DIR, else none)"},
      {"participant-profile", "NAME",
       "participant profile of the QoS file (default: $AUV_PARTICIPANT_PROFILE, else auv_participant: this host only; "
       "auv_participant_network: several hosts, with --security-dir)"},
      {"insecure", "",
       "a profile that leaves this host (auv_participant_network, auv_participant_discovery_server) without "
       "DDS-Security: refused unless given this (or AUV_INSECURE=1), and then warned"},
      vehicle_cli_option(),
  };
}

CliOption vehicle_cli_option() {
  return {"vehicle", "N",
          "the vehicle this process serves (default: the mission's mission.vehicle_id); its DDS "
          "partition is vehicle_N, so it hears that vehicle only"};
}

CliOption start_cli_option() {
  return {"start", "X,Y,PSI_DEG", "start position [m, m] and heading [deg] (default: the mission's plant.initial)"};
}

// Written once from the parameter declarations (common/src/params/), so it names every key the
// loader reads with the same defaults and meanings as docs/parameters.md.
const char* example_mission_yaml() {
  static const std::string text = params::example_mission();
  return text.c_str();
}

namespace {

// The columns of --help: options and exit codes are indented by two; the help of an option starts
// at kOptionHelpColumn, the meaning of an exit code at kExitMeaningColumn.
constexpr std::size_t kOptionHelpColumn = 25;
constexpr std::size_t kExitMeaningColumn = 6;

// Where a continuation of this line starts: after its indent, and for an indented table row
// ("  key   what it means"), after the first gap of two or more spaces that follows some text.
std::size_t hanging_indent(const std::string& line) {
  const std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
  if (indent == 0) return 0;
  const std::size_t gap = line.find("  ", indent);
  if (gap == std::string::npos) return indent;
  const std::size_t text = line.find_first_not_of(' ', gap);
  return text == std::string::npos || text >= kHelpColumns / 2 ? indent : text;
}

// One line wrapped to width: breaks at a space outside [...], continuations indented by hanging.
std::string wrap_line(const std::string& line, std::size_t width, std::size_t hanging) {
  std::string out;
  std::string rest = line;
  while (rest.size() > width) {
    std::size_t cut = std::string::npos;
    int depth = 0;
    const std::size_t from = rest.find_first_not_of(' ');  // never break inside the indent
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const char c = rest[i];
      if (c == '[') ++depth;
      if (c == ']' && depth > 0) --depth;
      if (c == ' ' && depth == 0 && i > from && i <= width) cut = i;
      if (i > width && cut != std::string::npos) break;
    }
    if (cut == std::string::npos) {  // no break outside brackets: any space will do
      cut = rest.rfind(' ', width);
      if (cut == std::string::npos || cut <= from) break;  // one word longer than the line
    }
    std::size_t end = cut;
    while (end > 0 && rest[end - 1] == ' ') --end;
    const std::size_t next = rest.find_first_not_of(' ', cut);
    if (next == std::string::npos) {  // only spaces after the break
      rest.resize(end);
      break;
    }
    if (next <= hanging) break;  // the continuation would be no shorter: leave the line as it is
    out += rest.substr(0, end) + "\n";
    rest = std::string(hanging, ' ') + rest.substr(next);
  }
  return out + rest;
}

}  // namespace

std::string wrap_lines(const std::string& text, std::size_t width, std::size_t hanging) {
  std::string out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    out += wrap_line(line, width, hanging == std::string::npos ? hanging_indent(line) : hanging);
    if (nl == std::string::npos) break;
    out += '\n';
    start = nl + 1;
  }
  return out;
}

std::string help_text(const ProgramInfo& info) {
  std::string out = wrap_lines(info.name + " - " + info.summary, kHelpColumns, 2) + "\n\n";
  // Usage: every line of it (a program may have several forms) continues under the program name.
  const std::string usage_head = "Usage: ";
  std::string usage;
  std::size_t start = 0;
  while (start <= info.usage.size()) {
    const std::size_t nl = info.usage.find('\n', start);
    std::string line = info.usage.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    const std::size_t text = std::min(line.find_first_not_of(' '), line.size());
    line = (start == 0 ? usage_head : std::string(usage_head.size(), ' ')) + line.substr(text);
    const std::size_t name_end = line.find(' ', usage_head.size());
    usage += wrap_line(line, kHelpColumns, name_end == std::string::npos ? usage_head.size() : name_end + 1) + "\n";
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  out += usage + "\n" + wrap_lines(info.description) + "\n\nOptions:\n";
  std::vector<CliOption> options = info.options;
  options.push_back({"help", "", "this text"});
  options.push_back({"example", "", "print an annotated configuration this program accepts"});
  options.push_back({"interface", "", "print the topics and files this program reads and writes"});
  options.push_back({"version", "", "print the program's version and git revision"});
  for (const auto& o : options) {
    std::string left = "  --" + o.name + (o.value.empty() ? "" : " " + o.value);
    if (left.size() < kOptionHelpColumn - 1) left.resize(kOptionHelpColumn - 1, ' ');
    out += wrap_line(left + " " + o.help, kHelpColumns, kOptionHelpColumn) + "\n";
  }
  out += "\nExit codes:\n";
  std::vector<ExitCodeUse> codes = info.exit_codes;
  if (codes.empty()) codes = {{kExitOk, ""}, {kExitFailure, ""}, {kExitUsage, ""}};
  for (const auto& c : codes) {
    const char* fallback = exit_code_meaning(c.code);
    std::string left = "  " + std::to_string(c.code);
    left.resize(kExitMeaningColumn, ' ');
    out += wrap_line(left + (c.meaning.empty() && fallback ? fallback : c.meaning), kHelpColumns, kExitMeaningColumn) +
           "\n";
  }
  return out;
}

std::string version_line(const std::string& program) {
  return program + " " + project_version() + " (git " + git_revision() + ")";
}

CommandLine::CommandLine(const ProgramInfo& info, int argc, char** argv, std::size_t min_positional,
                         std::size_t max_positional)
    : info_(info) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << help_text(info);
      std::exit(kExitOk);
    }
    if (a == "--version") {
      std::cout << version_line(info.name) << "\n";
      std::exit(kExitOk);
    }
    if (a == "--example") {
      std::cout << info.example;
      std::exit(kExitOk);
    }
    if (a == "--interface") {
      std::cout << wrap_lines(info.interface);  // a table row too wide continues in its column
      std::exit(kExitOk);
    }
    if (a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), val;
      const auto eq = name.find('=');
      bool has_inline = eq != std::string::npos;
      if (has_inline) {
        val = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      const CliOption* spec = nullptr;
      for (const auto& o : info.options)
        if (o.name == name) spec = &o;
      if (!spec) usage_error("unknown option --" + name);
      if (!spec->value.empty() && !has_inline) {
        if (i + 1 >= argc) usage_error("option --" + name + " needs a value (" + spec->value + ")");
        val = argv[++i];
      } else if (spec->value.empty() && has_inline) {
        usage_error("option --" + name + " takes no value");
      }
      values_[name] = val;
    } else {
      positional_.push_back(a);
    }
  }
  if (positional_.size() < min_positional) usage_error("missing argument");
  if (positional_.size() > max_positional) usage_error("too many arguments");
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CommandLine::value_or(const std::string& name, const std::string& fallback) const {
  auto v = value(name);
  return v ? *v : fallback;
}

long CommandLine::integer_or(const std::string& name, long fallback, long min, long max) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || n < min || n > max)
    usage_error("option --" + name + " expects an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                "], got '" + *v + "'");
  return n;
}

void CommandLine::usage_error(const std::string& message) const {
  std::cerr << info_.name << ": " << message << "\nUsage: " << info_.usage << "\n(" << info_.name
            << " --help for more)\n";
  std::exit(kExitUsage);
}

std::string resolve_mission_path(const CommandLine& cli, const std::string& arg) {
  struct stat st {};
  if (stat(arg.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return arg;
  const bool looks_like_path =
      arg.find('/') != std::string::npos || (arg.size() > 5 && arg.substr(arg.size() - 5) == ".yaml");
  if (!looks_like_path) {
    std::string dir;
    try {
      dir = config_dir() + "/missions";
    } catch (const ConfigDirError& e) {
      cli.usage_error("no mission named '" + arg + "': " + e.what());
    }
    const std::string p = dir + "/" + arg + ".yaml";
    if (stat(p.c_str(), &st) == 0) return p;
    cli.usage_error("no mission named '" + arg + "' in config/missions/ (" + dir + ")");
  }
  cli.usage_error("mission file not found: " + arg);
}

MissionConfig load_mission_or_exit(const CommandLine& cli, const std::string& program) {
  const std::string path = resolve_mission_path(cli, cli.positional().at(0));
  MissionConfig mission;
  try {
    mission = load_mission(path);
  } catch (const ConfigError& e) {
    std::cerr << program << ": configuration error: " << e.what() << "\n";
    std::exit(kExitConfigError);
  }
  // The launch parameters of a fleet: which vehicle, and where it starts.
  if (cli.value("vehicle"))
    mission.vehicle_id = static_cast<std::uint32_t>(cli.integer_or("vehicle", 0, 0, 0x7fffffffL));
  if (const auto start = cli.value("start")) {
    double x = 0, y = 0, psi_deg = 0;
    char tail = 0;
    if (std::sscanf(start->c_str(), "%lf,%lf,%lf%c", &x, &y, &psi_deg, &tail) != 3 || !std::isfinite(x) ||
        !std::isfinite(y) || !std::isfinite(psi_deg) || std::abs(psi_deg) > 360)
      cli.usage_error("--start expects X,Y,PSI_DEG (metres, metres, degrees within +-360), got '" + *start + "'");
    mission.plant.x0_m = x;
    mission.plant.y0_m = y;
    mission.plant.psi0_rad = wrap_pi(deg2rad(psi_deg));
  }
  return mission;
}

CliOption clock_cli_option() {
  return {"clock", "MODE", "lockstep or realtime (default: the mission's mission.clock)"};
}

void apply_clock_option(const CommandLine& cli, MissionConfig& mission) {
  const auto c = cli.value("clock");
  if (!c) return;
  if (*c == "lockstep") mission.clock = ClockMode::kLockstep;
  else if (*c == "realtime") mission.clock = ClockMode::kRealtime;
  else cli.usage_error("--clock expects lockstep or realtime, got '" + *c + "'");
}

}  // namespace auv
