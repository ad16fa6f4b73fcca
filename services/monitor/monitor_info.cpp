// auv_monitor's --help, --example and --interface text.
#include "monitor_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/tool.hpp"

auv::ProgramInfo auv::monitor_info() {
  auv::ProgramInfo p;
  p.name = "auv_monitor";
  p.summary = "a live web page of every vehicle: track, heading, rudder, flags, cost ratio, tick rate";
  p.usage = "auv_monitor [--port P] [--bind ADDR] [--mission MISSION] [--vehicle N] [options]";
  p.description =
      "Serves http://ADDR:P/ (default 127.0.0.1:8765; --port 0 picks a free port) and prints the URL on\n"
      "stdout. The page shows, for every vehicle it hears (or --vehicle N only): its track on a map with\n"
      "the cable (the sonar echoes of it) and, with --mission, the mission's waypoints and circles of\n"
      "acceptance; heading against the guidance reference; actual and commanded rudder against the\n"
      "limits; the status flags and the failsafe; the GA cost over the exact optimum (latest and median\n"
      "of the last 100); the tick rate; the latest events. A vehicle with no state for --silence seconds\n"
      "(default 2) is shown silent. The page is updated by server-sent events (/events) at most every\n"
      "--update-ms (default 250; in realtime every tick) and at least once a second; /api/state is the\n"
      "same snapshot as JSON. The page's files are built into the program: no network is needed.\n"
      "Readers: the recorder's profile (transient local, keep last 1000), so a monitor started late\n"
      "draws the flight so far. Runs until SIGINT/SIGTERM.";
  p.interface =
      "auv_monitor\n"
      "  reads  auv/state, auv/target, auv/heading_ref, auv/rudder   profile recorder_reader\n"
      "  reads  auv/event                                           profile event_reader\n"
      "  serves GET /  /app.js  /style.css  /api/state (JSON)  /events (text/event-stream)\n"
      "  writes stdout (the URL); nothing on DDS\n";
  p.example = std::string("# auv_monitor --mission reads a mission file for its waypoints and rudder limit:\n") +
              auv::example_mission_yaml();
  p.options = auv::tool_cli_options();
  p.options.insert(p.options.begin(),
                   {{"port", "P", "TCP port (default 8765; 0: any free port)"},
                    {"bind", "ADDR", "address to listen on (default 127.0.0.1: this host only)"},
                    {"mission", "MISSION",
                     "a mission (name or file) whose waypoints and rudder limit to draw, for "
                     "--vehicle N or else the mission's vehicle"},
                    {"silence", "S", "seconds without a state before a vehicle is shown silent (default 2)"},
                    {"update-ms", "MS", "at most one page update per MS milliseconds (default 250)"}});
  p.exit_codes = {{auv::kExitOk, "stopped"},
                  {auv::kExitFailure, "cannot serve (port in use...) or a DDS failure"},
                  {auv::kExitUsage, "bad command line or mission"}};
  return p;
}
