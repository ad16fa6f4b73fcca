// auv_sim: the plant, guidance and MPC of the distributed system in one process, no DDS, as fast as
// the CPU allows, flown by the same logic objects (flight.cpp). Same mission files, same outputs
// (log.csv, timing.csv, metrics.json) as a run of the real processes; a lockstep run with the same
// seed gives a bit-identical log.csv.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"
#include "flight.hpp"
#include "mpc_controller.hpp"
#include "sim_info.hpp"
#include "sweep.hpp"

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
  mission.mpc.ga.seed =
      static_cast<std::uint64_t>(cli.integer_or("seed", static_cast<long>(mission.mpc.ga.seed), 0, 2147483647));
  const std::string out = cli.value_or("out", "results/sim-" + mission.name);
  // auv_sim's folder is a scratch one, flown again and again: an earlier run's files are removed
  // first (never left to pass for this run's), not refused as auv_recorder does.
  if (const std::string why = auv::prepare_results_folder(out, true); !why.empty()) {
    std::cerr << "auv_sim: " << why << "\n";
    return auv::kExitUsage;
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
      const auv::sim::Flight f = auv::sim::fly(mission, out, quiet);
      if (!quiet)
        std::fprintf(stderr, "\n[%s] %llu ticks in %.3f s (%.0f ticks/s); results in %s\n", mission.name.c_str(),
                     static_cast<unsigned long long>(f.summary.ticks), f.seconds,
                     static_cast<double>(f.summary.ticks) / f.seconds, out.c_str());
      // The last line says how the mission ended and why, whatever else was printed.
      std::fprintf(stderr, "auv_sim: %s: outcome %s: %s\n", mission.name.c_str(),
                   auv::recorder::to_string(f.outcome.outcome), f.outcome.reason.c_str());
      return auv::recorder::exit_code(f.outcome.outcome);
    }
    return auv::sim::sweep(cli, mission, *sweep, out);
  } catch (const std::exception& e) {
    std::cerr << "auv_sim: " << e.what() << "\n";
    return auv::kExitFailure;
  }
}
