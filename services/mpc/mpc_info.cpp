// auv_mpc's --help, --example and --interface text.
#include "mpc_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"

auv::ProgramInfo auv::mpc_info() {
  auv::ProgramInfo p;
  p.name = "auv_mpc";
  p.summary = "model predictive heading control optimised by a genetic algorithm (paper section 3.2), as a DDS process";
  p.usage = "auv_mpc MISSION [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. For every tick k whose\n"
      "auv/state and auv/heading_ref have both arrived, solves the MPC problem on the 2-state yaw\n"
      "model and publishes auv/rudder of seq k (first move, within the rudder limit, with the cost\n"
      "and the solve time). A repeated state(k) gets the same answer again. If the state or the\n"
      "reference of the tick in hand does not come within the state deadline (1.5 T), publishes the\n"
      "neutral failsafe command (failsafe = true) once per deadline; with no state at all for a\n"
      "deadline mid-mission (the vehicle side missing) likewise, for the tick that should have come,\n"
      "said on auv/event and counted on auv/counters. A state that goes back in ticks (another\n"
      "flight of the vehicle) is not answered. A second auv_mpc of the same vehicle refuses to answer\n"
      "(exit 5). Runs until stopped.";
  p.interface =
      "auv_mpc\n"
      "  reads  auv/state        auv::msg::VehicleState     profile state_reader\n"
      "  reads  auv/heading_ref  auv::msg::HeadingReference profile heading_ref_reader\n"
      "  writes auv/rudder       auv::msg::RudderCommand    profile rudder_writer, one per tick\n"
      "  writes auv/event, auv/counters                    rejections, failsafes, a missing vehicle side\n"
      "  files  MISSION (sections mission, vehicle, mpc) and the yaw-model file it names\n" +
      std::string(auv::announced_writers_text());
  p.example = std::string("# auv_mpc reads the sections mission, vehicle and mpc:\n") + auv::example_mission_yaml();
  p.options = auv::node_cli_options();
  p.options.push_back(
      {"check", "", "only check the mission and that the GA fits the sample period (no DDS), then exit"});
  p.exit_codes = {{auv::kExitOk, "stopped (--check: the mission and its GA budget are sound)"},
                  {auv::kExitFailure, ""},
                  {auv::kExitUsage,
                   "bad command line or configuration (also a GA budget that does not fit "
                   "the sample period)"},
                  {auv::kExitRefused, "refused to start: another auv_mpc serves this vehicle"}};
  return p;
}
