#include "sweep.hpp"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "auv/common/angles.hpp"
#include "flight.hpp"

namespace auv::sim {

std::vector<double> parse_values(const CommandLine& cli, const std::string& text) {
  std::vector<double> v;
  const auto dots = text.find("..");
  char* end = nullptr;
  if (dots != std::string::npos) {
    const auto slash = text.find('/', dots);
    const std::string first = text.substr(0, dots);
    const std::string last = text.substr(dots + 2, slash == std::string::npos ? std::string::npos : slash - dots - 2);
    const std::string step = slash == std::string::npos ? "1" : text.substr(slash + 1);
    long n[3];
    const std::string* parts[3] = {&first, &last, &step};
    for (int k = 0; k < 3; ++k) {
      n[k] = std::strtol(parts[k]->c_str(), &end, 10);
      if (parts[k]->empty() || *end != '\0') cli.usage_error("bad range '" + text + "'");
    }
    if (n[0] < 0 || n[1] < n[0] || n[2] < 1 || (n[1] - n[0]) / n[2] > 10000)
      cli.usage_error("bad range '" + text + "'");
    for (long i = n[0]; i <= n[1]; i += n[2]) v.push_back(static_cast<double>(i));
    return v;
  }
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x) || x < 0)
      cli.usage_error("bad value '" + item + "' in '" + text + "'");
    v.push_back(x);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return v;
}

int sweep(const CommandLine& cli, const MissionConfig& mission, const std::string& spec, const std::string& out) {
  const auto eq = spec.find('=');
  const std::string key = spec.substr(0, eq);
  if (eq == std::string::npos || (key != "seed" && key != "current" && key != "direction"))
    cli.usage_error("--sweep expects seed=VALUES, current=VALUES or direction=VALUES, got '" + spec + "'");
  const std::vector<double> values = parse_values(cli, spec.substr(eq + 1));
  if (key == "direction")
    for (double v : values)
      if (v >= 360) cli.usage_error("a direction is 0..359 deg, got " + std::to_string(v));
  std::printf(
      "| %s | ticks | outcome | cross-track MSE [m^2] | rudder std [deg] | waypoints | offset final [m] | GA/QP p50 | "
      "GA/QP p99 |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      key == "seed"      ? "seed"
      : key == "current" ? "current [m/s]"
                         : "current towards [deg]");
  auv::recorder::Outcome worst = auv::recorder::Outcome::kGoalReached;
  double mse_sum = 0, std_sum = 0, worst_mse = -1, worst_std = -1;
  std::string worst_mse_at, worst_std_at;
  for (double v : values) {
    auv::MissionConfig m = mission;
    char label[64];
    if (key == "seed") {
      m.mpc.ga.seed = static_cast<std::uint64_t>(v);
      std::snprintf(label, sizeof label, "%llu", static_cast<unsigned long long>(m.mpc.ga.seed));
    } else if (key == "current") {
      m.plant.current.speed_mps = v;
      std::snprintf(label, sizeof label, "%g", v);
    } else {
      m.plant.current.direction_rad = auv::deg2rad(v);
      std::snprintf(label, sizeof label, "%g", v);
    }
    const std::string dir = out + "/" + key + "-" + label;
    mkdir(dir.c_str(), 0755);
    const Flight f = fly(m, dir, true);
    const auto& r = f.summary;
    if (auv::recorder::exit_code(f.outcome.outcome) > auv::recorder::exit_code(worst)) worst = f.outcome.outcome;
    std::printf("| %s | %llu | %s | %.2f | %.2f | %u/%u | %.2f | %.3f | %.2f |\n", label,
                static_cast<unsigned long long>(r.ticks), auv::recorder::to_string(f.outcome.outcome),
                r.cross_track_mse_m2, r.rudder_std_deg, r.waypoints_reached, r.waypoints_total, r.offset_final_m,
                r.ratio_p50, r.ratio_p99);
    std::fflush(stdout);
    mse_sum += r.cross_track_mse_m2;
    std_sum += r.rudder_std_deg;
    if (r.cross_track_mse_m2 > worst_mse) worst_mse = r.cross_track_mse_m2, worst_mse_at = label;
    if (r.rudder_std_deg > worst_std) worst_std = r.rudder_std_deg, worst_std_at = label;
  }
  if (key == "direction")
    std::printf(
        "\nOver the %zu directions (%g m/s): cross-track MSE mean %.1f m^2, worst %.1f m^2 (towards %s deg); "
        "rudder std mean %.2f deg, worst %.2f deg (towards %s deg)\n",
        values.size(), mission.plant.current.speed_mps, mse_sum / static_cast<double>(values.size()), worst_mse,
        worst_mse_at.c_str(), std_sum / static_cast<double>(values.size()), worst_std, worst_std_at.c_str());
  std::fprintf(stderr, "auv_sim: %s: sweep of %zu runs, worst outcome %s\n", mission.name.c_str(), values.size(),
               auv::recorder::to_string(worst));
  return auv::recorder::exit_code(worst);
}

}  // namespace auv::sim
