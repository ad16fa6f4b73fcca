// auv_plant's --help, --example and --interface text.
#include "plant_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"

auv::ProgramInfo auv::plant_info() {
  auv::ProgramInfo p;
  p.name = "auv_plant";
  p.summary =
      "the simulated AUV (paper Eq. 17 or the nonlinear NPS AUV, kinematics, current, actuator), as a DDS process";
  p.usage = "auv_plant MISSION [--clock lockstep|realtime] [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. Each tick k the plant\n"
      "publishes auv/state and auv/target with seq k, waits for auv/rudder of seq k, and applies it\n"
      "over [kT, (k+1)T). lockstep: tick k+1 starts as soon as rudder(k) arrives (state(k) is sent\n"
      "again every 250 ms while waiting; each second it says which tick waits for what and which\n"
      "readers are matched). realtime: ticks at absolute deadlines k*T on the monotonic clock. A\n"
      "missing command is held for one tick, then the rudder goes neutral and the failsafe bit is\n"
      "set in auv/state until commands return. The MPC's failsafe command (its inputs were late) is\n"
      "no answer: the tick waits on for the real one (realtime: until its deadline). The flight\n"
      "ends after the tick guidance marks mission_complete (or the mission's last tick); it then\n"
      "keeps its last state published until stopped (SIGINT/SIGTERM).\n"
      "Before writing anything it refuses to start (exit 5) when another auv_plant or auv_bridge\n"
      "flies this vehicle, or a flight of it is in progress (guidance or the MPC hold a later tick):\n"
      "a restarted plant would fly it again from tick 0. It aborts the mission (exit 4, the reason on\n"
      "auv/event for the recorder) when the start-up cannot close the loop within --startup-timeout,\n"
      "when no command closes a tick for mission.stall_timeout_s, or when the simulated state is not\n"
      "finite or beyond anything the vehicle can do.";
  p.interface =
      "auv_plant (the auv_bridge offers exactly the same interface)\n"
      "  writes auv/state      auv::msg::VehicleState    profile state_writer   every tick\n"
      "  writes auv/target     auv::msg::TargetContact   profile target_writer  every tick\n"
      "  reads  auv/rudder     auv::msg::RudderCommand   profile rudder_reader  seq k answers tick k;\n"
      "                                                  deadline (1.5 T) -> hold one tick, then failsafe\n"
      "  reads  auv/heading_ref auv::msg::HeadingReference profile heading_ref_reader: mission_complete\n"
      "  writes auv/event, auv/counters                  what it saw and did (rejections, failsafe, aborts)\n"
      "  reads  auv/state, auv/heading_ref, auv/rudder   at start-up only, profile recorder_reader: is a\n"
      "                                                  flight of this vehicle already in progress?\n"
      "  files  MISSION (sections mission, vehicle, plant) and the vehicle file it names\n" +
      std::string(auv::announced_writers_text());
  p.example = std::string("# auv_plant reads the sections mission, vehicle and plant:\n") + auv::example_mission_yaml();
  p.options = auv::node_cli_options();
  p.options.insert(p.options.begin(), {auv::clock_cli_option(), auv::start_cli_option()});
  p.options.push_back({"timing", "FILE",
                       "after the last tick, write seq,state_pub_mono_ns,rudder_rx_mono_ns "
                       "per tick to FILE (CLOCK_MONOTONIC; 0: no command; for benchmarks)"});
  p.exit_codes = {{auv::kExitOk, "stopped"},
                  {auv::kExitFailure, ""},
                  {auv::kExitUsage, ""},
                  {auv::kExitAborted, "aborted the mission (start-up, stall, a state beyond the vehicle)"},
                  {auv::kExitRefused, "refused to start: another vehicle side, or a flight in progress"}};
  return p;
}
