// auv_sim: the plant, guidance and MPC cores of the distributed system in one process, no DDS, as
// fast as the CPU allows. Same mission files, same outputs (log.csv, timing.csv, metrics.json) as
// a run of the real processes; a lockstep run with the same seed gives a bit-identical log.csv.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "auv/common/cli.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"
#include "guidance_logic.hpp"
#include "mission_log.hpp"
#include "mpc_logic.hpp"
#include "plant_logic.hpp"

namespace {

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_sim";
  p.summary = "fly a mission in one process with the same cores as the distributed system, no DDS";
  p.usage = "auv_sim MISSION [--out DIR] [--seed N] [--quiet]";
  p.description =
      "MISSION is a name in config/missions/ (cable_tracking) or a path to a mission file.\n"
      "Writes DIR/log.csv (one row per tick), DIR/timing.csv and DIR/metrics.json, as auv_recorder\n"
      "does for a distributed run. Ends at mission completion. Exit codes: 0 done, 1 failure,\n"
      "2 bad command line or configuration.";
  p.interface =
      "auv_sim uses no DDS topics.\n"
      "reads:  MISSION file, and the vehicle and yaw-model files it names\n"
      "writes: DIR/log.csv, DIR/timing.csv, DIR/metrics.json\n";
  p.example = std::string("# auv_sim reads the whole mission file:\n") + auv::example_mission_yaml();
  p.options = {{"out", "DIR", "results folder (default results/sim-<mission>)"},
               {"seed", "N", "GA seed (overrides mpc.ga.seed)"},
               {"quiet", "", "no progress line"}};
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const std::string mission_path = auv::resolve_mission_path(cli, cli.positional()[0]);
  auv::MissionConfig mission;
  try {
    mission = auv::load_mission(mission_path);
  } catch (const auv::ConfigError& e) {
    std::cerr << "auv_sim: configuration error: " << e.what() << "\n";
    return auv::kExitConfigError;
  }
  mission.mpc.ga.seed = static_cast<std::uint64_t>(cli.integer_or("seed", static_cast<long>(mission.mpc.ga.seed), 0, 2147483647));
  const std::string out = cli.value_or("out", "results/sim-" + mission.name);
  mkdir("results", 0755);
  if (mkdir(out.c_str(), 0755) != 0 && errno != EEXIST) {
    std::cerr << "auv_sim: cannot create " << out << "\n";
    return auv::kExitFailure;
  }
  const bool quiet = cli.flag("quiet");
  try {
    // The rudder deadline of the default QoS profile: 1.5 T. No command is ever late here.
    auv::plant::PlantLogic plant(mission, 1.5 * mission.sample_period_s);
    auv::guidance::GuidanceLogic guidance(mission);
    auv::mpc::MpcLogic mpc(mission);
    auv::recorder::MissionLog log(mission, out);
    const auto t0 = std::chrono::steady_clock::now();
    bool completed = false;
    while (!completed && plant.seq() < mission.ticks) {
      auv::recorder::TickRecord t;
      t.state = plant.state();
      t.contact = plant.contact();
      t.ref = guidance.step(t.state, guidance.needs_contact() ? &t.contact : nullptr);
      t.rudder = mpc.step(t.state, t.ref);
      auv::recorder::TickTiming timing;
      timing.solve_time_us = t.rudder.solve_time_us();
      log.write(t, timing);
      completed = t.ref.mission_complete();
      plant.advance(&t.rudder);
      if (!quiet && (plant.seq() % 100 == 0 || completed))
        std::fprintf(stderr, "\r[%s] tick %llu/%llu  x %8.1f m  y %7.1f m", mission.name.c_str(),
                     static_cast<unsigned long long>(plant.seq()),
                     static_cast<unsigned long long>(mission.ticks), t.state.x(), t.state.y());
    }
    log.write_metrics(completed, 0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet)
      std::fprintf(stderr, "\n[%s] %llu ticks in %.3f s (%.0f ticks/s); results in %s\n",
                   mission.name.c_str(), static_cast<unsigned long long>(log.metrics().ticks()), s,
                   static_cast<double>(log.metrics().ticks()) / s, out.c_str());
    return completed ? auv::kExitOk : auv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "auv_sim: " << e.what() << "\n";
    return auv::kExitFailure;
  }
}
