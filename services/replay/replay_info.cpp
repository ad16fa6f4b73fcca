// auv_replay's --help, --example and --interface text.
#include "replay_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"

auv::ProgramInfo auv::replay_info() {
  auv::ProgramInfo p;
  p.name = "auv_replay";
  p.summary = "plays a recorded flight's vehicle side into live guidance and MPC, and compares their answers";
  p.usage = "auv_replay RESULTS_DIR [--mission FILE] [--join] [--realtime] [--out DIR] [--domain N] [options]";
  p.description =
      "RESULTS_DIR is the results folder of a flight (auv_recorder's or auv_sim's): its log.csv holds\n"
      "every tick's state, target contact, heading reference and rudder command at 17 significant\n"
      "digits, its mission.yaml the mission that flew. auv_replay takes the vehicle side's place in\n"
      "the tick protocol (auv_plant's rules, VehicleTicks): it publishes the recorded auv/state and\n"
      "auv/target of tick k, waits for guidance's auv/heading_ref and the MPC's auv/rudder of tick k,\n"
      "and goes on to tick k+1, as fast as they answer (lockstep; --realtime: at the mission's period).\n"
      "It starts auv_guidance and auv_mpc itself with the mission (the recorded one, or --mission FILE:\n"
      "another mission, e.g. other MPC weights or another solver) and stops them by their PID at the\n"
      "end; --join uses an auv_guidance and an auv_mpc already started by hand with the mission, on the\n"
      "same domain, with --without-recorder, not yet having served a flight.\n"
      "Every field of every live answer that log.csv holds (psi_ref_rad ... mission_complete,\n"
      "delta_cmd_rad ... failsafe, and which were missing) is compared with the recorded one, bit for\n"
      "bit. The same: it prints 'identical (N ticks)' and exits 0. Different: it names the first\n"
      "divergent tick and the fields that differ there, the largest difference of every field, and\n"
      "exits 6. The replayed flight is written as a results folder (--out, default RESULTS_DIR/replay):\n"
      "log.csv in the same columns (for an identical replay, byte for byte the recorded one),\n"
      "events.csv (what guidance and the MPC said), metrics.json, mission.yaml, logs/ of the children;\n"
      "scripts/plot_mission.py DIR --compare RESULTS_DIR plots both.\n"
      "Open loop: the states are the recorded ones, which flew with the recorded commands. With a\n"
      "changed MPC the replayed commands differ but the vehicle does not respond to them: a replay\n"
      "shows what the new controller would have answered to the old flight, not how it would fly.\n"
      "A bad results folder (missing, a torn or foreign log.csv, a mission.yaml that does not load) or\n"
      "a mission that does not fit the recording (another vehicle_id or sample period, fewer ticks)\n"
      "is named with the file and the reason, exit 2, before anything is started.";
  p.interface =
      "auv_replay (a vehicle side, as auv_plant: it refuses to start beside one, exit 5)\n"
      "  writes auv/state      auv::msg::VehicleState    profile state_writer   the recorded row of tick k\n"
      "  writes auv/target     auv::msg::TargetContact   profile target_writer  the recorded row of tick k\n"
      "  reads  auv/heading_ref auv::msg::HeadingReference profile heading_ref_reader  compared with log.csv\n"
      "  reads  auv/rudder     auv::msg::RudderCommand   profile rudder_reader  seq k closes tick k; compared\n"
      "  reads  auv/event      auv::msg::MissionEvent    profile event_reader   guidance's and the MPC's, into\n"
      "                                                  DIR/events.csv; an abort ends the replay\n"
      "  writes auv/event, auv/counters                  as every loop process\n"
      "  files  reads RESULTS_DIR/log.csv, mission.yaml, metrics.json, events.csv (and --mission FILE);\n"
      "         writes DIR/log.csv, timing.csv, events.csv, metrics.json, mission.yaml,\n"
      "         logs/auv_guidance.log, logs/auv_mpc.log\n"
      "  starts auv_guidance and auv_mpc (not with --join), beside this program or in the build tree\n" +
      std::string(auv::announced_writers_text());
  p.example =
      "# auv_replay takes a results folder, not a config file. A session:\n"
      "#   build/services/sim/auv_sim cable_tracking_paper --out results/paper --quiet\n"
      "#   build/services/replay/auv_replay results/paper\n"
      "#     -> auv_replay: identical (300 ticks); replayed flight in results/paper/replay\n"
      "#   cp config/missions/cable_tracking_paper.yaml /tmp/q2.yaml   # then set mpc.q: 2.0, and the\n"
      "#   # vehicle and model paths absolute (they are relative to the file)\n"
      "#   build/services/replay/auv_replay results/paper --mission /tmp/q2.yaml --out results/q2\n"
      "#     -> different: the first divergent tick is 0 (cost, optimal_cost); exit code 6\n"
      "#   scripts/plot_mission.py results/q2 --compare results/paper\n"
      "# With guidance and the MPC started by hand (each in its terminal, same domain):\n"
      "#   build/services/guidance/auv_guidance cable_tracking_paper --without-recorder\n"
      "#   build/services/mpc/auv_mpc cable_tracking_paper --without-recorder\n"
      "#   build/services/replay/auv_replay results/paper --join\n"
      "# The mission it replays with is a mission file as every program reads it:\n" +
      std::string(auv::example_mission_yaml());
  p.options = {
      {"mission", "FILE",
       "replay with this mission (a name in config/missions/ or a file) instead of the recorded one"},
      {"join", "", "do not start auv_guidance and auv_mpc: use those already running with the mission"},
      {"realtime", "", "pace the ticks at the mission's sample period (default: lockstep, as fast as answered)"},
      {"out", "DIR", "write the replayed flight here (default: RESULTS_DIR/replay)"},
      {"quiet", "", "no progress line"},
  };
  const auto node = auv::node_cli_options();
  for (const auto& o : node)
    if (o.name != "without-recorder") p.options.push_back(o);
  p.exit_codes = {
      {auv::kExitOk, "identical: every live answer is the recorded one"},
      {auv::kExitFailure, "failure: guidance or the MPC did not start or stopped answering (stall); interrupted"},
      {auv::kExitUsage, "bad command line, results folder or mission (the file and the reason)"},
      {auv::kExitRefused, "refused to start: a vehicle side or a flight of this vehicle is on the bus"},
      {auv::kExitDifferent, "different: the first divergent tick and the largest differences printed"}};
  return p;
}
