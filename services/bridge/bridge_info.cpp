// auv_bridge's --help, --example and --interface text.
#include "bridge_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"
#include "link_config.hpp"

auv::ProgramInfo auv::bridge_info() {
  auv::ProgramInfo p;
  p.name = "auv_bridge";
  p.summary = "auv_plant's DDS interface, talking to a real vehicle over a UDP or serial link";
  p.usage = "auv_bridge MISSION [--link FILE] [--device TTY] [--key FILE] [--clock lockstep|realtime] [options]";
  p.description =
      "Replaces auv_plant for hardware in the loop: same topics, same QoS profiles, same failsafe.\n"
      "MISSION is a name in config/missions/ or a path (vehicle_id, sample period, ticks, clock).\n"
      "Each tick k the vehicle sends $PAUVN (navigation) and $PAUVS (sonar contact) with seq k; the\n"
      "bridge publishes them as auv/state and auv/target, waits for auv/rudder of seq k and sends\n"
      "$PAUVR (rudder demand) with seq k. A command missing for the deadline is held one tick, then\n"
      "the demand is neutral with its failsafe field set and auv/state carries STATUS_FAILSAFE_RUDDER.\n"
      "lockstep: waits for the command as long as it takes (auv/state re-sent every 250 ms, a demand\n"
      "re-sent when the vehicle repeats its PAUVN). realtime: the demand leaves at the latest\n"
      "link.demand_lead_s before the vehicle's next tick. No valid sentence for link.silence_timeout_s:\n"
      "auv/state is flagged STATUS_FAILSAFE_RUDDER | STATUS_LINK_LOST and the tick gets a neutral demand.\n"
      "Bad lines (checksum, truncated, too long, missing/extra field, not a number, NaN, out of range,\n"
      "unknown sentence; with a key: untagged or wrongly tagged) are counted per class, logged\n"
      "(rate-limited) and dropped on the link thread: none reaches DDS, and a flood of them cannot\n"
      "crowd out the vehicle's sentences. The ticks are the bridge's own: a sentence is taken for the\n"
      "tick in hand + 1 .. + link.seq_window_ahead; past, future and repeated seqs are counted and\n"
      "dropped. A state the vehicle cannot reach from the previous one (link.plausibility) is published\n"
      "once with STATUS_IMPLAUSIBLE, counted and not taken. With a key (link.auth.key_file or --key)\n"
      "every sentence carries an HMAC-SHA256 tag: the vehicle's hello ($PAUVH, its nonce) and the\n"
      "answer ($PAUVA, with this run's bridge nonce) under the key, the tick sentences under the\n"
      "session key made of both nonces, so a recording of another run is refused (bad_tag); a hello\n"
      "of another nonce once the session runs is counted (foreign_hello), not answered. The flight\n"
      "ends once tick ticks - 1 is answered, or the tick guidance marks the mission complete (the last\n"
      "waypoint). The counts are printed at exit.\n"
      "Protocol: docs/vehicle-protocol.md. Runs until SIGINT/SIGTERM.";
  p.interface =
      "auv_bridge (the same DDS interface as auv_plant)\n"
      "  writes auv/state      auv::msg::VehicleState    profile state_writer   each PAUVN (status\n"
      "                                                  | STATUS_HARDWARE; | STATUS_IMPLAUSIBLE on a state\n"
      "                                                  that cannot be the vehicle's)\n"
      "  writes auv/target     auv::msg::TargetContact   profile target_writer  each PAUVS\n"
      "  reads  auv/rudder     auv::msg::RudderCommand   profile rudder_reader  seq k answers tick k;\n"
      "                                                  deadline (1.5 T) -> hold one tick, then failsafe\n"
      "  reads  auv/heading_ref auv::msg::HeadingReference profile heading_ref_reader: mission_complete\n"
      "                                                  at tick k ends the flight once k is answered\n"
      "  link   (config/bridge/udp.yaml or serial.yaml), NMEA 0183 framing, CR LF:\n" +
      auv::link::describe_sentences() + "  files  MISSION (section mission) and the link file\n" +
      std::string(auv::announced_writers_text());
  p.example = std::string("# auv_bridge reads a link file (--link) and the mission (section mission):\n") +
              auv::link::example_link_yaml();
  p.options = auv::node_cli_options();
  p.options.insert(p.options.begin(),
                   {{"link", "FILE", "link file, or a name in config/bridge/ (default: udp)"},
                    {"device", "TTY", "serial link: the tty to open instead of link.serial.bridge_device"},
                    {"key", "FILE", "authenticate the link with this pre-shared key (instead of link.auth.key_file)"},
                    auv::clock_cli_option()});
  p.exit_codes = {{auv::kExitOk, "stopped"},
                  {auv::kExitFailure, "failure (e.g. the link cannot be opened)"},
                  {auv::kExitUsage, "bad command line or configuration (mission, link file, key)"},
                  {auv::kExitAborted, "aborted the mission (the start-up cannot close the loop, or a stall)"},
                  {auv::kExitRefused, "refused to start: another vehicle side flies this vehicle"}};
  return p;
}
