// auv_recorder's --help, --example and --interface text.
#include "recorder_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/vehicle_side.hpp"

auv::ProgramInfo auv::recorder_info() {
  auv::ProgramInfo p;
  p.name = "auv_recorder";
  p.summary = "the mission log: every topic to CSV, the processes' events, and the metrics with the outcome";
  p.usage = "auv_recorder MISSION --out DIR [--progress] [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. Writes DIR/log.csv (one\n"
      "row per tick, every field, SI units), DIR/timing.csv (wall-clock receive and solve times),\n"
      "DIR/events.csv (what the processes reported on auv/event), DIR/metrics.json (rewritten every\n"
      "second and at the end, atomically), DIR/mission.yaml (the mission flown) and DIR/mission.mcap\n"
      "(every sample of the flight as it came, CDR bytes with the IDL as omgidl schemas, indexed; for\n"
      "Foxglove or Lichtblick). Rows are written whole and at once: a killed run keeps every tick it had\n"
      "(mission.mcap: every chunk written, once a second, but no index); on a full disk the files end\n"
      "with their last whole row or chunk, metrics.json keeps its last complete version, and the\n"
      "recorder ends the mission naming the file and the error.\n"
      "A row is written once its tick is final: the next tick's state is in, or it is the last; a tick\n"
      "still missing samples (or holding a failsafe command) 1 s after the next state is written as it\n"
      "is, the samples that never came NaN and flagged in the column missing (1 contact, 2 reference,\n"
      "4 rudder); so is one still incomplete when 50 later ticks (or the last one) are complete; a tick\n"
      "whose state never came is skipped and counted (ticks_skipped). The column discontinuity flags\n"
      "a jump no vehicle can make (1) and a new source of auv/state (2); a state that goes back in\n"
      "ticks ends the log there.\n"
      "How it ends (metrics.json outcome and reason, and the exit code):\n"
      "  goal_reached (0)  the tick marked mission_complete is written and the mission's goal is met,\n"
      "                    the vehicle calm over the goal's hold_s (no limit cycle, goal.calm swings)\n"
      "  tick_limit (3)    the last tick is written, the goal is not met\n"
      "  goal_missed (3)   every waypoint was accepted, but the vehicle was not calm (its reason says how)\n"
      "  aborted (4)       a process published an abort on auv/event (its reason is kept), no new\n"
      "                    auv/state for mission.stall_timeout_s + 2 s, the flight went back or has two\n"
      "                    sources, the disk is full, or SIGINT/SIGTERM before the end\n"
      "The progress line (--progress) goes to stderr, everything else to stdout.";
  p.interface =
      "auv_recorder\n"
      "  reads  auv/state        auv::msg::VehicleState     profile recorder_reader\n"
      "  reads  auv/target       auv::msg::TargetContact    profile recorder_reader\n"
      "  reads  auv/heading_ref  auv::msg::HeadingReference profile recorder_reader\n"
      "  reads  auv/rudder       auv::msg::RudderCommand    profile recorder_reader\n"
      "  reads  auv/event        auv::msg::MissionEvent     profile event_reader\n"
      "  reads  auv/counters     auv::msg::ProcessCounters  profile counters_reader\n"
      "  writes auv/event, auv/counters (its own: storage faults, limit cycles seen, ticks written)\n"
      "  writes DIR/log.csv, DIR/timing.csv, DIR/events.csv, DIR/metrics.json, DIR/mission.yaml,\n"
      "         DIR/mission.mcap (every sample read, as it came)\n" +
      std::string(auv::announced_writers_text());
  p.example =
      std::string("# auv_recorder reads the whole mission file (for the metrics):\n") + auv::example_mission_yaml();
  p.options = auv::dds_cli_options();
  p.options.push_back({"startup-timeout", "S", "seconds the other processes may take to start (default 30)"});
  p.options.insert(p.options.begin(), {{"out", "DIR",
                                        "results folder (created if missing; refused when it holds an "
                                        "earlier run's results, unless --replace)"},
                                       {"replace", "", "remove an earlier run's results from --out first"},
                                       {"progress", "", "show a progress line on stderr"},
                                       {"preflight", "",
                                        "only check that no process serves this vehicle on the domain "
                                        "yet (exit 0; 5 naming them when some do), then exit"}});
  p.exit_codes = {{auv::kExitOk, "goal reached (--preflight: no process serves this vehicle yet)"},
                  {auv::kExitFailure, ""},
                  {auv::kExitUsage, "a bad command line or mission; --out not writable or used"},
                  {auv::kExitTickLimit, "tick limit or goal missed"},
                  {auv::kExitAborted, "aborted"},
                  {auv::kExitRefused, "--preflight: processes serve this vehicle already (it names them)"}};
  return p;
}
