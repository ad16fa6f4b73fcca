#include "identify_report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "auv/common/angles.hpp"

namespace auv::identify {

std::string working_directory() {
  std::vector<char> buf(4096);
  return getcwd(buf.data(), buf.size()) != nullptr ? std::string(buf.data()) : std::string();
}

std::string portable_path(const std::string& path, const std::string& cwd) {
  namespace fs = std::filesystem;
  if (path.empty() || path[0] != '/') return path;
  if (!cwd.empty()) {
    const fs::path rel = fs::path(path).lexically_normal().lexically_relative(fs::path(cwd));
    if (!rel.empty()) return rel.string();
  }
  return fs::path(path).filename().string();
}

std::string command_line(int argc, const char* const* argv, const std::string& cwd) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    const auto eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos)
      a = a.substr(0, eq + 1) + portable_path(a.substr(eq + 1), cwd);
    else a = portable_path(a, cwd);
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

std::string yaml_number(double v) {
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e6) std::snprintf(buf, sizeof buf, "%.1f", v == 0 ? 0.0 : v);
  else std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string report_text(const MissionConfig& mission, const Identification& id) {
  const double T = mission.sample_period_s;
  const double U = mission.vehicle.speed_mps;
  const double one_deg = deg2rad(1.0);
  const std::size_t samples = id.spec.samples;
  const YawFit& fit = id.fit;
  const YawModelParams& model = id.model;
  const YawModelParams& nomoto = id.nomoto;
  std::ostringstream r;
  r << "auv_identify: mission " << mission.name << ", vehicle " << mission.vehicle.name << " at " << fmt("%.2f", U)
    << " m/s, T = " << fmt("%g", T) << " s\n"
    << "experiment: " << samples << " samples (" << fmt("%g", static_cast<double>(samples) * T) << " s), PRBS +-"
    << fmt("%g", id.amplitude_deg) << " deg, hold >= " << id.spec.min_hold_samples << " samples, seed " << id.spec.seed
    << "; current " << fmt("%.2f", mission.plant.current.speed_mps) << " m/s; sensor noise "
    << (mission.plant.noise.enabled ? "on" : "off") << "\n"
    << "  actuator: a PRBS reversal takes "
    << fmt("%.3g", 2 * id.spec.amplitude_rad / mission.vehicle.rudder_rate_limit_radps) << " s (rate limit "
    << fmt("%g", rad2deg(mission.vehicle.rudder_rate_limit_radps)) << " deg/s); still slewing at the end of "
    << id.experiment.rate_limited << " of " << samples << " periods, saturated in " << id.experiment.saturated << "\n"
    << "fit (structure " << to_string(id.structure) << "): " << fit.equations
    << " equations, regressor condition number " << fmt("%.3g", fit.condition) << " (columns scaled), "
    << fmt("%.3g", fit.condition_raw) << " (raw)\n"
    << "  residual (RMS one-step error): heading " << fmt("%.3g", rad2deg(fit.rms_psi_rad)) << " deg, yaw rate "
    << fmt("%.3g", rad2deg(fit.rms_r_radps)) << " deg/s\n\n";
  r << "                                identified      Nomoto (vehicle-models.md 2b)\n";
  auto row = [&](const char* name, double a, double b, const char* f = "%14.6g") {
    r << "  " << name << std::string(28 - std::string(name).size(), ' ') << fmt(f, a) << "  " << fmt(f, b) << "\n";
  };
  row("a", model.a, nomoto.a);
  row("b", model.b, nomoto.b);
  row("c", model.c, nomoto.c);
  row("d [1/s]", model.d, nomoto.d);
  row("e", model.e, nomoto.e);
  row("f [1/s^2 per rad]", model.f, nomoto.f);
  row("time constant -1/d [s]", -1.0 / model.d, -1.0 / nomoto.d, "%14.4f");
  row("steady turn [deg/s per deg]", id.step_fit.back() / one_deg, id.step_nomoto.back() / one_deg, "%14.4f");
  r << "  (plant steady turn: " << fmt("%.4f", id.step_plant.back() / one_deg)
    << " deg/s per deg; negative = to port; 'steady' = after " << fmt("%g", static_cast<double>(id.step_n - 1) * T)
    << " s)\n\n";
  r << "step response to +1 deg of rudder from rest: yaw rate [deg/s]\n"
    << "    t [s]        plant   identified       Nomoto\n";
  for (double t : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 60.0}) {
    const auto k = static_cast<std::size_t>(std::lround(t / T));
    if (k >= id.step_n) continue;
    r << fmt("%9.1f", t) << fmt("%13.5f", rad2deg(id.step_plant[k])) << fmt("%13.5f", rad2deg(id.step_fit[k]))
      << fmt("%13.5f", rad2deg(id.step_nomoto[k])) << "\n";
  }
  r << "\nvalidation on a fresh PRBS record (seed " << (id.spec.seed + 1)
    << "), RMS prediction error        identified       Nomoto\n";
  auto vrow = [&](const std::string& name, double a, double b) {
    r << "  " << name << std::string(52 - name.size(), ' ') << fmt("%11.5f", a) << "  " << fmt("%11.5f", b) << "\n";
  };
  const std::string hp = std::to_string(id.hp);
  vrow("1 step:  heading [deg]", rad2deg(id.one_fit.rms_psi_rad), rad2deg(id.one_nomoto.rms_psi_rad));
  vrow("1 step:  yaw rate [deg/s]", rad2deg(id.one_fit.rms_r_radps), rad2deg(id.one_nomoto.rms_r_radps));
  vrow(hp + " steps (MPC Hp): heading [deg]", rad2deg(id.hp_fit.rms_psi_rad), rad2deg(id.hp_nomoto.rms_psi_rad));
  vrow(hp + " steps (MPC Hp): yaw rate [deg/s]", rad2deg(id.hp_fit.rms_r_radps), rad2deg(id.hp_nomoto.rms_r_radps));
  return r.str();
}

std::string model_file_text(const MissionConfig& mission, const Identification& id, bool run_in_repository_root) {
  const double T = mission.sample_period_s;
  const double one_deg = deg2rad(1.0);
  const YawFit& fit = id.fit;
  const YawModelParams& model = id.model;
  std::ostringstream y;
  y << "# Identified 2-state yaw model of paper Eq. 19 for the " << mission.vehicle.name << " at "
    << fmt("%g", mission.vehicle.speed_mps) << " m/s:\n"
    << "#   [psi r]' = [a b; c d] [psi r] + [e f]' u      (u: steering command [rad], psi [rad], r [rad/s])\n"
    << "# Produced by auv_identify (services/identify; the command is produced_by below): the plant\n"
    << "# core ("
    << (mission.plant.model == PlantModel::kNonlinear ? "the nonlinear NPS AUV, 8 states" : "paper Eq. 17, 5 states")
    << ", rudder limit and rate limit) of mission " << mission.name << ",\n"
    << "# driven open loop from its initial state by a PRBS of +-" << fmt("%g", id.amplitude_deg)
    << " deg, hold >= " << id.spec.min_hold_samples << " samples, seed " << id.spec.seed << ";\n"
    << "# " << id.spec.samples << " samples of psi and r at T = " << fmt("%g", T)
    << " s. Least squares on the discrete model, then the\n"
    << "# exact continuous model by the matrix logarithm of the ZOH matrix.\n"
    << "# Structure " << to_string(id.structure)
    << (id.structure == Structure::kYawRate ? " (a = c = 0, b = 1 fixed: psi' = r)." : " (all of a..f fitted).") << "\n"
    << "# Fit residual (RMS one-step error): heading " << fmt("%.3g", rad2deg(fit.rms_psi_rad)) << " deg, yaw rate "
    << fmt("%.3g", rad2deg(fit.rms_r_radps)) << " deg/s;\n"
    << "# regressor condition number " << fmt("%.3g", fit.condition) << " (columns scaled).\n"
    << "# Nomoto-derived model (vehicle-models.md 2b): d = " << fmt("%.5f", id.nomoto.d)
    << ", f = " << fmt("%.5f", id.nomoto.f) << ".\n"
    << "# Steady turn rate per deg of rudder: " << fmt("%.4f", id.step_fit.back() / one_deg) << " deg/s (this model), "
    << fmt("%.4f", id.step_nomoto.back() / one_deg) << " deg/s (Nomoto).\n"
    << "# " << id.hp
    << "-step heading prediction error on a fresh PRBS record: " << fmt("%.3g", rad2deg(id.hp_fit.rms_psi_rad))
    << " deg (this model), " << fmt("%.3g", rad2deg(id.hp_nomoto.rms_psi_rad)) << " deg (Nomoto).\n"
    << "# The actuator's rate limit makes the fit depend on the PRBS amplitude (services/identify/\n"
    << "# experiment.hpp). The MPC discretises the model with a zero-order hold at the sample period.\n"
    << "# f < 0: the vehicle's convention, a positive command turns to port.\n"
    << (run_in_repository_root ? "# produced_by was run in the repository root.\n"
                               : "# The paths in produced_by are relative to the directory it was run in.\n")
    << "produced_by: " << yaml_quoted(model.produced_by) << "\n"
    << "speed_mps: " << yaml_number(model.speed_mps) << "\n"
    << "a: " << yaml_number(model.a) << "\n"
    << "b: " << yaml_number(model.b) << "\n"
    << "c: " << yaml_number(model.c) << "\n"
    << "d: " << yaml_number(model.d) << "\n"
    << "e: " << yaml_number(model.e) << "\n"
    << "f: " << yaml_number(model.f) << "\n";
  return y.str();
}

}  // namespace auv::identify
