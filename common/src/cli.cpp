#include "auv/common/cli.hpp"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/params.hpp"

namespace auv {

std::vector<CliOption> dds_cli_options() {
  return {
      {"domain", "N", "DDS domain id (default: $AUV_DOMAIN_ID, else 0)"},
      {"qos", "FILE", "Fast DDS XML QoS profiles (default: $FASTRTPS_DEFAULT_PROFILES_FILE, else config/qos/auv_qos.xml)"},
      {"security-dir", "DIR", "DDS-Security credentials from scripts/make_security.sh (default: $AUV_SECURITY_DIR, else none)"},
      {"participant-profile", "NAME", "participant profile of the QoS file (default: $AUV_PARTICIPANT_PROFILE, else auv_participant: this host only; auv_participant_network: several hosts)"},
      vehicle_cli_option(),
  };
}

CliOption vehicle_cli_option() {
  return {"vehicle", "N", "the vehicle this process serves (default: the mission's mission.vehicle_id); its DDS "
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
void print_help(const ProgramInfo& info) {
  std::cout << info.name << " - " << info.summary << "\n\nUsage: " << info.usage << "\n\n"
            << info.description << "\n\nOptions:\n";
  for (const auto& o : info.options) {
    std::string left = "  --" + o.name + (o.value.empty() ? "" : " " + o.value);
    if (left.size() < 24) left.resize(24, ' ');
    std::cout << left << " " << o.help << "\n";
  }
  std::cout << "  --help                 this text\n"
               "  --example              print an annotated configuration this program accepts\n"
               "  --interface            print the topics and files this program reads and writes\n";
}
}  // namespace

CommandLine::CommandLine(const ProgramInfo& info, int argc, char** argv,
                         std::size_t min_positional, std::size_t max_positional)
    : info_(info) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      print_help(info);
      std::exit(kExitOk);
    }
    if (a == "--example") {
      std::cout << info.example;
      std::exit(kExitOk);
    }
    if (a == "--interface") {
      std::cout << info.interface;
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
    usage_error("option --" + name + " expects an integer in [" + std::to_string(min) + ", " +
                std::to_string(max) + "], got '" + *v + "'");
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
  const bool looks_like_path = arg.find('/') != std::string::npos ||
                               (arg.size() > 5 && arg.substr(arg.size() - 5) == ".yaml");
  if (!looks_like_path) {
    const std::string p = std::string(AUV_SOURCE_DIR) + "/config/missions/" + arg + ".yaml";
    if (stat(p.c_str(), &st) == 0) return p;
    cli.usage_error("no mission named '" + arg + "' in config/missions/");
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
