// auv_identify: fits the 2-state yaw model of paper Eq. 19 to data from the plant. Drives the plant
// core (the same VehicleSimulator that auv_plant and auv_sim run) open loop with a seeded PRBS from
// the mission's initial state, samples heading and yaw rate at the mission's sample period, fits by
// least squares (services/identify/yaw_identification.hpp), compares with the Nomoto-derived model
// and writes a model file in the format of config/models/*.yaml. No DDS.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "auv/common/angles.hpp"
#include "auv/common/cli.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "experiment.hpp"
#include "prbs.hpp"
#include "yaw_identification.hpp"
#include "yaw_model.hpp"
#include "identify_info.hpp"

namespace {

// The defaults, and why: services/identify/experiment.hpp (ExperimentSpec).
const auv::identify::ExperimentSpec kDefaults{};

std::string working_directory() {
  std::vector<char> buf(4096);
  return getcwd(buf.data(), buf.size()) != nullptr ? std::string(buf.data()) : std::string();
}

// A path as it should appear in the file: never an absolute path of this machine. An absolute path
// is rewritten relative to the working directory (with ../ where needed), so the command still
// reproduces the file when run from the same directory.
std::string portable_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || path[0] != '/') return path;
  const std::string cwd = working_directory();
  if (!cwd.empty()) {
    const fs::path rel = fs::path(path).lexically_normal().lexically_relative(fs::path(cwd));
    if (!rel.empty()) return rel.string();
  }
  return fs::path(path).filename().string();
}

// The command line as run, with portable paths, quoted where needed.
std::string command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    const auto eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos)
      a = a.substr(0, eq + 1) + portable_path(a.substr(eq + 1));
    else
      a = portable_path(a);
    if (a.empty() || a.find_first_of(" \t'\"\\") != std::string::npos) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    out += (i ? " " : "") + a;
  }
  return out;
}

std::string yaml_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// A number for the model file: whole numbers as 1.0 / 0.0, others with 6 significant digits.
std::string yaml_number(double v) {
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e6)
    std::snprintf(buf, sizeof buf, "%.1f", v == 0 ? 0.0 : v);
  else
    std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

double parse_amplitude(const auv::CommandLine& cli, double limit_deg) {
  const auto v = cli.value("amplitude-deg");
  if (!v) return auv::rad2deg(kDefaults.amplitude_rad);
  char* end = nullptr;
  errno = 0;
  const double a = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(a) || a <= 0 || a > limit_deg)
    cli.usage_error("option --amplitude-deg expects a number in (0, " + fmt("%g", limit_deg) +
                    "] (the vehicle's steering limit), got '" + *v + "'");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  using auv::rad2deg;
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
  if (const auto v = cli.value("speed")) {
    char* end = nullptr;
    errno = 0;
    const double u = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(u) || u < 0.2 || u > 5.0)
      cli.usage_error("option --speed expects a speed in [0.2, 5] m/s, got '" + *v + "'");
    mission.vehicle.speed_mps = u;
  }
  const double amplitude_deg = parse_amplitude(cli, rad2deg(mission.vehicle.rudder_limit_rad));
  const double amplitude = auv::deg2rad(amplitude_deg);
  const double T = mission.sample_period_s;
  const double U = mission.vehicle.speed_mps;

  try {
    // Identification record, and a second one (seed + 1) to validate on data not used in the fit.
    const auto useed = static_cast<std::uint64_t>(seed);
    id::ExperimentSpec spec;
    spec.samples = static_cast<std::size_t>(samples);
    spec.amplitude_rad = amplitude;
    spec.min_hold_samples = static_cast<int>(hold);
    spec.seed = useed;
    const id::PlantRecord ex = id::run_experiment(mission, spec);
    const id::PlantRecord val = id::record_open_loop(
        mission, id::prbs(spec.samples, amplitude, spec.min_hold_samples, useed + 1),
        mission.plant.noise.seed + 1);
    const id::YawFit fit = id::fit_yaw_model(ex.record, structure);

    // The Nomoto-derived model (vehicle-models.md 2b), as config/models/nps_auv_u1_5.yaml.
    const auv::YawModelParams nomoto = id::nomoto_yaw_model(mission.vehicle);
    const auv::mpc::DiscreteYawModel nomoto_d = auv::mpc::discretise_zoh(nomoto, T);

    auv::YawModelParams model = fit.model;
    model.speed_mps = U;
    model.produced_by = command_line(argc, argv);

    // Step responses to +1 deg from rest, and the steady turn rate per degree of rudder.
    const std::size_t step_n = static_cast<std::size_t>(std::ceil(120.0 / T)) + 1;
    const double one_deg = auv::deg2rad(1.0);
    const std::vector<double> sr_plant = id::plant_step_response_r(mission, one_deg, step_n);
    const std::vector<double> sr_fit = id::step_response_r(fit.discrete, one_deg, step_n);
    const std::vector<double> sr_nom = id::step_response_r(nomoto_d, one_deg, step_n);
    const int hp = mission.mpc.prediction_horizon;
    const id::PredictionError v1_fit = id::prediction_error(fit.discrete, val.record, 1);
    const id::PredictionError v1_nom = id::prediction_error(nomoto_d, val.record, 1);
    const id::PredictionError vh_fit = id::prediction_error(fit.discrete, val.record, hp);
    const id::PredictionError vh_nom = id::prediction_error(nomoto_d, val.record, hp);

    // ---- report
    std::ostringstream r;
    r << "auv_identify: mission " << mission.name << ", vehicle " << mission.vehicle.name << " at "
      << fmt("%.2f", U) << " m/s, T = " << fmt("%g", T) << " s\n"
      << "experiment: " << samples << " samples (" << fmt("%g", samples * T) << " s), PRBS +-"
      << fmt("%g", amplitude_deg) << " deg, hold >= " << hold << " samples, seed " << seed
      << "; current " << fmt("%.2f", mission.plant.current.speed_mps) << " m/s; sensor noise "
      << (mission.plant.noise.enabled ? "on" : "off") << "\n"
      << "  actuator: a PRBS reversal takes "
      << fmt("%.3g", 2 * amplitude / mission.vehicle.rudder_rate_limit_radps) << " s (rate limit "
      << fmt("%g", rad2deg(mission.vehicle.rudder_rate_limit_radps)) << " deg/s); still slewing at the end of "
      << ex.rate_limited << " of " << samples << " periods, saturated in " << ex.saturated << "\n"
      << "fit (structure " << id::to_string(structure) << "): " << fit.equations
      << " equations, regressor condition number " << fmt("%.3g", fit.condition)
      << " (columns scaled), " << fmt("%.3g", fit.condition_raw) << " (raw)\n"
      << "  residual (RMS one-step error): heading " << fmt("%.3g", rad2deg(fit.rms_psi_rad))
      << " deg, yaw rate " << fmt("%.3g", rad2deg(fit.rms_r_radps)) << " deg/s\n\n";
    r << "                                identified      Nomoto (vehicle-models.md 2b)\n";
    auto row = [&](const char* name, double a, double b, const char* f = "%14.6g") {
      r << "  " << name << std::string(28 - std::string(name).size(), ' ') << fmt(f, a) << "  "
        << fmt(f, b) << "\n";
    };
    row("a", model.a, nomoto.a);
    row("b", model.b, nomoto.b);
    row("c", model.c, nomoto.c);
    row("d [1/s]", model.d, nomoto.d);
    row("e", model.e, nomoto.e);
    row("f [1/s^2 per rad]", model.f, nomoto.f);
    row("time constant -1/d [s]", -1.0 / model.d, -1.0 / nomoto.d, "%14.4f");
    row("steady turn [deg/s per deg]", sr_fit.back() / one_deg, sr_nom.back() / one_deg, "%14.4f");
    r << "  (plant steady turn: " << fmt("%.4f", sr_plant.back() / one_deg)
      << " deg/s per deg; negative = to port; 'steady' = after " << fmt("%g", (step_n - 1) * T)
      << " s)\n\n";
    r << "step response to +1 deg of rudder from rest: yaw rate [deg/s]\n"
      << "    t [s]        plant   identified       Nomoto\n";
    for (double t : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 60.0}) {
      const auto k = static_cast<std::size_t>(std::lround(t / T));
      if (k >= step_n) continue;
      r << fmt("%9.1f", t) << fmt("%13.5f", rad2deg(sr_plant[k])) << fmt("%13.5f", rad2deg(sr_fit[k]))
        << fmt("%13.5f", rad2deg(sr_nom[k])) << "\n";
    }
    r << "\nvalidation on a fresh PRBS record (seed " << (useed + 1)
      << "), RMS prediction error        identified       Nomoto\n";
    auto vrow = [&](const std::string& name, double a, double b) {
      r << "  " << name << std::string(52 - name.size(), ' ') << fmt("%11.5f", a) << "  "
        << fmt("%11.5f", b) << "\n";
    };
    vrow("1 step:  heading [deg]", rad2deg(v1_fit.rms_psi_rad), rad2deg(v1_nom.rms_psi_rad));
    vrow("1 step:  yaw rate [deg/s]", rad2deg(v1_fit.rms_r_radps), rad2deg(v1_nom.rms_r_radps));
    vrow(std::to_string(hp) + " steps (MPC Hp): heading [deg]", rad2deg(vh_fit.rms_psi_rad),
         rad2deg(vh_nom.rms_psi_rad));
    vrow(std::to_string(hp) + " steps (MPC Hp): yaw rate [deg/s]", rad2deg(vh_fit.rms_r_radps),
         rad2deg(vh_nom.rms_r_radps));

    // ---- model file
    std::ostringstream y;
    y << "# Identified 2-state yaw model of paper Eq. 19 for the " << mission.vehicle.name << " at "
      << fmt("%g", U) << " m/s:\n"
      << "#   [psi r]' = [a b; c d] [psi r] + [e f]' u      (u: steering command [rad], psi [rad], r [rad/s])\n"
      << "# Produced by auv_identify (services/identify; the command is produced_by below): the plant\n"
      << "# core (" << (mission.plant.model == auv::PlantModel::kNonlinear ? "the nonlinear NPS AUV, 8 states"
                                                                          : "paper Eq. 17, 5 states")
      << ", rudder limit and rate limit) of mission " << mission.name << ",\n"
      << "# driven open loop from its initial state by a PRBS of +-" << fmt("%g", amplitude_deg)
      << " deg, hold >= " << hold << " samples, seed " << seed << ";\n"
      << "# " << samples << " samples of psi and r at T = " << fmt("%g", T)
      << " s. Least squares on the discrete model, then the\n"
      << "# exact continuous model by the matrix logarithm of the ZOH matrix.\n"
      << "# Structure " << id::to_string(structure)
      << (structure == id::Structure::kYawRate ? " (a = c = 0, b = 1 fixed: psi' = r)." : " (all of a..f fitted).")
      << "\n"
      << "# Fit residual (RMS one-step error): heading " << fmt("%.3g", rad2deg(fit.rms_psi_rad))
      << " deg, yaw rate " << fmt("%.3g", rad2deg(fit.rms_r_radps)) << " deg/s;\n"
      << "# regressor condition number " << fmt("%.3g", fit.condition) << " (columns scaled).\n"
      << "# Nomoto-derived model (vehicle-models.md 2b): d = " << fmt("%.5f", nomoto.d)
      << ", f = " << fmt("%.5f", nomoto.f) << ".\n"
      << "# Steady turn rate per deg of rudder: " << fmt("%.4f", sr_fit.back() / one_deg) << " deg/s (this model), "
      << fmt("%.4f", sr_nom.back() / one_deg) << " deg/s (Nomoto).\n"
      << "# " << hp << "-step heading prediction error on a fresh PRBS record: " << fmt("%.3g", rad2deg(vh_fit.rms_psi_rad)) << " deg (this model), "
      << fmt("%.3g", rad2deg(vh_nom.rms_psi_rad)) << " deg (Nomoto).\n"
      << "# The actuator's rate limit makes the fit depend on the PRBS amplitude (services/identify/\n"
      << "# experiment.hpp). The MPC discretises the model with a zero-order hold at the sample period.\n"
      << "# f < 0: the vehicle's convention, a positive command turns to port.\n"
      << (working_directory() == AUV_SOURCE_DIR
              ? "# produced_by was run in the repository root.\n"
              : "# The paths in produced_by are relative to the directory it was run in.\n")
      << "produced_by: " << yaml_quoted(model.produced_by) << "\n"
      << "speed_mps: " << yaml_number(model.speed_mps) << "\n"
      << "a: " << yaml_number(model.a) << "\n"
      << "b: " << yaml_number(model.b) << "\n"
      << "c: " << yaml_number(model.c) << "\n"
      << "d: " << yaml_number(model.d) << "\n"
      << "e: " << yaml_number(model.e) << "\n"
      << "f: " << yaml_number(model.f) << "\n";
    std::ofstream file(*out_path);
    file << y.str();
    file.close();
    if (!file) {
      std::cerr << "auv_identify: cannot write " << *out_path << "\n";
      return auv::kExitFailure;
    }
    // Read back with the loader every process uses, so a file we write is always accepted.
    auv::load_yaw_model(*out_path);
    std::cout << r.str() << "\nwrote " << *out_path << "\n";
    return auv::kExitOk;
  } catch (const auv::ConfigError& e) {
    std::cerr << "auv_identify: the written model does not load: " << e.what() << "\n";
    return auv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "auv_identify: " << e.what() << "\n";
    return auv::kExitFailure;
  }
}
