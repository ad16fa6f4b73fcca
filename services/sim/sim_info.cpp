// auv_sim's --help, --example and --interface text.
#include "sim_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"

auv::ProgramInfo auv::sim_info() {
  auv::ProgramInfo p;
  p.name = "auv_sim";
  p.summary = "fly a mission in one process with the same cores as the distributed system, no DDS";
  p.usage =
      "auv_sim MISSION [--out DIR] [--seed N] [--sweep seed=1..10 | current=0,0.5,1 | direction=0..315/45] [--quiet]";
  p.description =
      "MISSION is a name in config/missions/ (cable_tracking) or a path to a mission file.\n"
      "Writes DIR/log.csv (one row per tick), DIR/timing.csv, DIR/metrics.json and DIR/mission.yaml,\n"
      "as auv_recorder does for a distributed run. Ends at mission completion.\n"
      "--sweep flies the mission once per value, each into DIR/<key>-<value>/, and prints a table:\n"
      "  seed=A..B or seed=A,B,C     GA seeds (mpc.ga.seed)\n"
      "  current=V1,V2,...           current speeds [m/s] (direction as in the mission)\n"
      "  direction=A..B/S or A,B,... current directions [deg, towards, clockwise from north: 90 = +y],\n"
      "                              the speed as in the mission; ends with the mean over the\n"
      "                              directions and the worst one\n"
      "A..B is every integer from A to B; A..B/S every S-th.\n"
      "The last line on stderr says how the mission ended (metrics.json outcome) and why; the exit\n"
      "code of a sweep is its worst run's.";
  p.interface =
      "auv_sim uses no DDS topics.\n"
      "reads:  MISSION file, and the vehicle and yaw-model files it names\n"
      "writes: DIR/log.csv, DIR/timing.csv, DIR/events.csv (limit cycles seen, guidance's echo_lost,\n"
      "        waypoint_unreachable), DIR/metrics.json, DIR/mission.yaml (the mission file, not in a\n"
      "        sweep)\n";
  p.example = std::string("# auv_sim reads the whole mission file:\n") + auv::example_mission_yaml();
  p.options = {
      {"out", "DIR", "results folder (default results/sim-<mission>); an earlier run's files in it are removed first"},
      {"seed", "N", "GA seed (overrides mpc.ga.seed)"},
      {"sweep", "KEY=VALUES", "fly once per value of seed, current or direction and print a table"},
      {"quiet", "", "no progress line"},
      auv::vehicle_cli_option(),
      auv::start_cli_option()};
  p.exit_codes = {{auv::kExitOk, "goal reached (a sweep: every run)"},
                  {auv::kExitFailure, ""},
                  {auv::kExitUsage, ""},
                  {auv::kExitTickLimit,
                   "tick limit or goal missed (flown to the end, the goal not reached: "
                   "not there, or not calm)"},
                  {auv::kExitAborted, "aborted"}};
  return p;
}
