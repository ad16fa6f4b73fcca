// auv_guidance's --help, --example and --interface text.
#include "guidance_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"

auv::ProgramInfo auv::guidance_info() {
  auv::ProgramInfo p;
  p.name = "auv_guidance";
  p.summary = "pure pursuit / PNG with bias and waypoint following (paper section 3.1), as a DDS process";
  p.usage = "auv_guidance MISSION [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. For every tick k whose\n"
      "auv/state (and, for pure pursuit, auv/target) has arrived, publishes auv/heading_ref of seq k.\n"
      "A repeated state(k) gets the same answer again (the plant re-sends while it waits). Without a\n"
      "valid target contact the heading is held; none for longer than guidance.echo_lost_warn_s is a\n"
      "warning (auv/event echo_lost), for longer than echo_lost_abort_s an abort of the mission (exit 4,\n"
      "the tick unanswered). With guidance.current (waypoints) a leg the estimated current makes\n"
      "unreachable is a warning (waypoint_unreachable, the heading held into the current), and past\n"
      "guidance.current.unreachable_abort_s an abort (exit 4). mission_complete is set on the last\n"
      "tick (sample count reached, or last waypoint accepted). Runs until stopped (SIGINT/SIGTERM).\n"
      "Restarted mid-flight it resumes pure pursuit (no history needed; for a seabed cable the line\n"
      "estimate starts afresh from the echoes) and says so; in a waypoint mission it cannot know\n"
      "which waypoints were reached, so it aborts the mission (exit 4). A state that goes back in\n"
      "ticks (another flight of the vehicle) is not answered; no state for a deadline mid-mission is\n"
      "reported as the vehicle side missing (auv/event, auv/counters). A second auv_guidance of the\n"
      "same vehicle refuses to answer (exit 5).";
  p.interface =
      "auv_guidance\n"
      "  reads  auv/state        auv::msg::VehicleState     profile state_reader\n"
      "  reads  auv/target       auv::msg::TargetContact    profile target_reader (pure pursuit only)\n"
      "  writes auv/heading_ref  auv::msg::HeadingReference profile heading_ref_writer, one per tick\n"
      "  writes auv/event, auv/counters                    rejections, a missing vehicle side, aborts\n"
      "  files  MISSION (sections mission, vehicle, guidance)\n" +
      std::string(auv::announced_writers_text());
  p.example =
      std::string("# auv_guidance reads the sections mission, vehicle and guidance:\n") + auv::example_mission_yaml();
  p.options = auv::node_cli_options();
  p.exit_codes = {{auv::kExitOk, "stopped"},
                  {auv::kExitFailure, ""},
                  {auv::kExitUsage, ""},
                  {auv::kExitAborted,
                   "aborted the mission (sonar lost, a waypoint unreachable, joined a "
                   "waypoint mission mid-flight)"},
                  {auv::kExitRefused, "refused to start: another auv_guidance serves this vehicle"}};
  return p;
}
