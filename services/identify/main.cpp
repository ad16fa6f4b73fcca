// auv_identify: fits the 2-state yaw model of paper Eq. 19 to data from the plant. Drives the plant
// core (the same VehicleSimulator that auv_plant and auv_sim run) open loop with a seeded PRBS from
// the mission's initial state, samples heading and yaw rate at the mission's sample period, fits by
// least squares (services/identify/yaw_identification.hpp), compares with the Nomoto-derived model
// and writes a model file in the format of config/models/*.yaml. No DDS. The run is
// run_identification() (identification.hpp), the report and the file identify_report's; main reads
// the command line, writes the file and checks that it loads.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "auv/common/angles.hpp"
#include "auv/common/cli.hpp"
#include "auv/common/config_dir.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "experiment.hpp"
#include "identification.hpp"
#include "identify_info.hpp"
#include "identify_report.hpp"
#include "yaw_identification.hpp"

namespace {

// The defaults, and why: services/identify/experiment.hpp (ExperimentSpec).
const auv::identify::ExperimentSpec kDefaults{};

// The folder that holds config/: the repository root for a program of the build tree (its config
// folder is a link to the source's), PREFIX/share/auv installed; "" when there is none.
std::string config_parent() {
  try {
    const std::string dir = auv::config_dir();
    return dir.substr(0, dir.find_last_of('/'));
  } catch (const auv::ConfigDirError&) {
    return "";
  }
}

// A number option in (low, high] (low excluded when open), or the usage error what says.
double number_option(const auv::CommandLine& cli, const std::string& name, double fallback, double low, bool open,
                     double high, const std::string& what) {
  const auto v = cli.value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(x) || (open ? x <= low : x < low) || x > high)
    cli.usage_error("option --" + name + " expects " + what + ", got '" + *v + "'");
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  namespace id = auv::identify;
  const auv::ProgramInfo info = auv::identify_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auto out_path = cli.value("out");
  if (!out_path || out_path->empty()) cli.usage_error("--out FILE is required");
  const long samples = cli.integer_or("samples", static_cast<long>(kDefaults.samples), 20, 10000000);
  const long hold = cli.integer_or("hold-samples", kDefaults.min_hold_samples, 1, 100000);
  if (samples < 10 * hold)
    cli.usage_error("--samples must be at least 10 times --hold-samples (at least 10 PRBS blocks)");
  const long seed = cli.integer_or("seed", static_cast<long>(kDefaults.seed), 0, 0x7fffffffffffffffL);
  id::Structure structure = id::kDefaultStructure;
  if (const auto s = cli.value("structure"); s && !id::parse_structure(*s, &structure))
    cli.usage_error("option --structure expects full or yaw-rate, got '" + *s + "'");

  auv::MissionConfig mission = auv::load_mission_or_exit(cli, info.name);
  // Another speed: the vehicle's, from which the plant's coefficients, its propeller and its
  // initial surge follow; the mission's mpc section is not used by the (open-loop) experiment.
  mission.vehicle.speed_mps =
      number_option(cli, "speed", mission.vehicle.speed_mps, 0.2, false, 5.0, "a speed in [0.2, 5] m/s");
  const double limit_deg = auv::rad2deg(mission.vehicle.rudder_limit_rad);
  const double amplitude_deg =
      number_option(cli, "amplitude-deg", auv::rad2deg(kDefaults.amplitude_rad), 0, true, limit_deg,
                    "a number in (0, " + id::fmt("%g", limit_deg) + "] (the vehicle's steering limit)");

  try {
    id::ExperimentSpec spec;
    spec.samples = static_cast<std::size_t>(samples);
    spec.amplitude_rad = auv::deg2rad(amplitude_deg);
    spec.min_hold_samples = static_cast<int>(hold);
    spec.seed = static_cast<std::uint64_t>(seed);
    const std::string cwd = id::working_directory();
    const id::Identification run =
        id::run_identification(mission, spec, amplitude_deg, structure, id::command_line(argc, argv, cwd));
    std::ofstream file(*out_path);
    file << id::model_file_text(mission, run, !cwd.empty() && cwd == config_parent());
    file.close();
    if (!file) {
      std::cerr << "auv_identify: cannot write " << *out_path << "\n";
      return auv::kExitFailure;
    }
    // Read back with the loader every process uses, so a file we write is always accepted.
    auv::load_yaw_model(*out_path);
    std::cout << id::report_text(mission, run) << "\nwrote " << *out_path << "\n";
    return auv::kExitOk;
  } catch (const auv::ConfigError& e) {
    std::cerr << "auv_identify: the written model does not load: " << e.what() << "\n";
    return auv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "auv_identify: " << e.what() << "\n";
    return auv::kExitFailure;
  }
}
