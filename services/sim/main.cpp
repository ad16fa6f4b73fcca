// auv_sim: the plant, guidance and MPC cores of the distributed system in one process, no DDS, as
// fast as the CPU allows. Same mission files, same outputs (log.csv, timing.csv, metrics.json) as
// a run of the real processes; a lockstep run with the same seed gives a bit-identical log.csv.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "auv/common/angles.hpp"
#include "auv/common/cli.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"
#include "guidance_logic.hpp"
#include "mission_log.hpp"
#include "mpc_controller.hpp"
#include "mpc_logic.hpp"
#include "plant_logic.hpp"
#include "sim_info.hpp"

namespace {

struct Flight {
  auv::recorder::MissionOutcome outcome;
  double seconds = 0;
  auv::recorder::Summary summary;
};

// An event as the process named source publishes it on auv/event, for events.csv.
auv::msg::MissionEvent event(const auv::MissionConfig& mission, const auv::msg::VehicleState& s, const char* source,
                             bool abort, const std::string& code, const std::string& text) {
  auv::msg::MissionEvent e;
  e.vehicle_id(mission.vehicle_id);
  e.seq(s.seq());
  e.stamp(s.stamp());
  e.source(source);
  e.severity(abort ? auv::msg::EVENT_ABORT : auv::msg::EVENT_WARNING);
  e.code(code);
  e.text(text.substr(0, 400));
  return e;
}

// Flies one mission with the three cores, exactly as the distributed processes do in lockstep.
Flight fly(const auv::MissionConfig& mission, const std::string& out, bool quiet) {
  // The rudder deadline of the default QoS profile: 1.5 T. No command is ever late here.
  auv::plant::PlantLogic plant(mission, 1.5 * mission.sample_period_s);
  auv::guidance::GuidanceLogic guidance(mission);
  auv::mpc::MpcLogic mpc(mission);
  auv::recorder::MissionLog log(mission, out);
  const auto t0 = std::chrono::steady_clock::now();
  Flight f;
  bool end = false;
  while (!end && plant.seq() < mission.ticks) {
    auv::recorder::TickRecord t;
    t.state = plant.state();
    t.contact = plant.contact();
    t.ref = guidance.step(t.state, guidance.needs_contact() ? &t.contact : nullptr);
    // Guidance's sonar watch, as auv_guidance says it; on an abort it does not answer the tick,
    // which is logged with its state and contact only, as the recorder logs it.
    if (const auto& echo = guidance.verdict(); echo.kind != auv::guidance::Verdict::Kind::kNone) {
      const bool abort = echo.kind == auv::guidance::Verdict::Kind::kAbort;
      log.write_event(event(mission, t.state, "auv_guidance", abort, echo.code, echo.text));
      if (!quiet) std::fprintf(stderr, "\nauv_sim: auv_guidance: %s\n", echo.text.c_str());
      if (abort) {
        t.ref = auv::recorder::missing_ref(t.state);
        t.rudder = auv::recorder::missing_rudder(t.state);
        t.missing = auv::recorder::kMissingRef | auv::recorder::kMissingRudder;
        log.write(t, auv::recorder::TickTiming{});
        f.outcome = {auv::recorder::Outcome::kAborted, "auv_guidance: " + echo.text};
        break;
      }
    }
    t.rudder = mpc.step(t.state, t.ref);
    auv::recorder::TickTiming timing;
    timing.solve_time_us = t.rudder.solve_time_us();
    log.write(t, timing);
    // What the recorder publishes on auv/event, written to events.csv as the recorder would.
    for (const auto& note : log.take_limit_cycle_notes()) {
      log.write_event(event(mission, t.state, "auv_sim", false, note.code, note.text));
      if (!quiet) std::fprintf(stderr, "\nauv_sim: warning: %s\n", note.text.c_str());
    }
    end = t.ref.mission_complete();
    if (const std::string fault = plant.advance(&t.rudder); !fault.empty() && !end) {
      f.outcome = {auv::recorder::Outcome::kAborted, "auv_sim: " + fault};
      break;
    }
    if (!quiet && (plant.seq() % 100 == 0 || end))
      std::fprintf(stderr, "\r[%s] tick %llu/%llu  x %8.1f m  y %7.1f m", mission.name.c_str(),
                   static_cast<unsigned long long>(plant.seq()),
                   static_cast<unsigned long long>(mission.ticks), t.state.x(), t.state.y());
  }
  if (f.outcome.outcome == auv::recorder::Outcome::kInProgress) f.outcome = log.metrics().judge_end();
  log.write_metrics(f.outcome, 0);
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.summary = log.metrics().summary();
  return f;
}

// "1..10" (integers), "0..315/45" (every 45th) or "0,0.5,1".
std::vector<double> parse_values(const auv::CommandLine& cli, const std::string& text) {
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
    if (n[0] < 0 || n[1] < n[0] || n[2] < 1 || (n[1] - n[0]) / n[2] > 10000) cli.usage_error("bad range '" + text + "'");
    for (long i = n[0]; i <= n[1]; i += n[2]) v.push_back(static_cast<double>(i));
    return v;
  }
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x) || x < 0) cli.usage_error("bad value '" + item + "' in '" + text + "'");
    v.push_back(x);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::sim_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::MissionConfig mission = auv::load_mission_or_exit(cli, info.name);
  try {
    auv::mpc::check_ga_budget(mission);
  } catch (const auv::ConfigError& e) {
    std::cerr << info.name << ": configuration error: " << e.what() << std::endl;
    return auv::kExitConfigError;
  }
  mission.mpc.ga.seed = static_cast<std::uint64_t>(cli.integer_or("seed", static_cast<long>(mission.mpc.ga.seed), 0, 2147483647));
  const std::string out = cli.value_or("out", "results/sim-" + mission.name);
  std::error_code made;
  std::filesystem::create_directories(out, made);  // with its parents, as a user would expect
  if (made || !std::filesystem::is_directory(out)) {
    std::cerr << "auv_sim: cannot create the results folder " << out << ": "
              << (made ? made.message() : std::string("not a directory")) << "\n";
    return auv::kExitFailure;
  }
  const bool quiet = cli.flag("quiet");
  try {
    const auto sweep = cli.value("sweep");
    if (!sweep) {
      {  // the mission flown beside its results, as auv_recorder writes it (a cable's polyline for the plots)
        std::ifstream src(mission.file);
        std::ostringstream text;
        text << src.rdbuf();
        auv::write_file_atomically(out + "/mission.yaml", text.str());
      }
      const Flight f = fly(mission, out, quiet);
      if (!quiet)
        std::fprintf(stderr, "\n[%s] %llu ticks in %.3f s (%.0f ticks/s); results in %s\n",
                     mission.name.c_str(), static_cast<unsigned long long>(f.summary.ticks), f.seconds,
                     static_cast<double>(f.summary.ticks) / f.seconds, out.c_str());
      // The last line says how the mission ended and why, whatever else was printed.
      std::fprintf(stderr, "auv_sim: %s: outcome %s: %s\n", mission.name.c_str(), auv::recorder::to_string(f.outcome.outcome),
                   f.outcome.reason.c_str());
      return auv::recorder::exit_code(f.outcome.outcome);
    }
    const auto eq = sweep->find('=');
    const std::string key = sweep->substr(0, eq);
    if (eq == std::string::npos || (key != "seed" && key != "current" && key != "direction"))
      cli.usage_error("--sweep expects seed=VALUES, current=VALUES or direction=VALUES, got '" + *sweep + "'");
    const std::vector<double> values = parse_values(cli, sweep->substr(eq + 1));
    if (key == "direction")
      for (double v : values)
        if (v >= 360) cli.usage_error("a direction is 0..359 deg, got " + std::to_string(v));
    std::printf("| %s | ticks | outcome | cross-track MSE [m^2] | rudder std [deg] | waypoints | offset final [m] | GA/QP p50 | GA/QP p99 |\n"
                "|---|---|---|---|---|---|---|---|---|\n",
                key == "seed" ? "seed" : key == "current" ? "current [m/s]" : "current towards [deg]");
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
                  static_cast<unsigned long long>(r.ticks), auv::recorder::to_string(f.outcome.outcome), r.cross_track_mse_m2,
                  r.rudder_std_deg, r.waypoints_reached, r.waypoints_total, r.offset_final_m, r.ratio_p50,
                  r.ratio_p99);
      std::fflush(stdout);
      mse_sum += r.cross_track_mse_m2;
      std_sum += r.rudder_std_deg;
      if (r.cross_track_mse_m2 > worst_mse) worst_mse = r.cross_track_mse_m2, worst_mse_at = label;
      if (r.rudder_std_deg > worst_std) worst_std = r.rudder_std_deg, worst_std_at = label;
    }
    if (key == "direction")
      std::printf("\nOver the %zu directions (%g m/s): cross-track MSE mean %.1f m^2, worst %.1f m^2 (towards %s deg); "
                  "rudder std mean %.2f deg, worst %.2f deg (towards %s deg)\n",
                  values.size(), mission.plant.current.speed_mps, mse_sum / static_cast<double>(values.size()), worst_mse,
                  worst_mse_at.c_str(), std_sum / static_cast<double>(values.size()), worst_std, worst_std_at.c_str());
    std::fprintf(stderr, "auv_sim: %s: sweep of %zu runs, worst outcome %s\n", mission.name.c_str(), values.size(),
                 auv::recorder::to_string(worst));
    return auv::recorder::exit_code(worst);
  } catch (const std::exception& e) {
    std::cerr << "auv_sim: " << e.what() << "\n";
    return auv::kExitFailure;
  }
}
