// auv_vehicle_emulator's --help, --example and --interface text.
#include "vehicle_emulator_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "link_config.hpp"

auv::ProgramInfo auv::vehicle_emulator_info() {
  auv::ProgramInfo p;
  p.name = "auv_vehicle_emulator";
  p.summary = "the vehicle at the far end of auv_bridge's link, flown by auv_plant's core";
  p.usage =
      "auv_vehicle_emulator MISSION [--link FILE] [--device TTY] [--key FILE] [--clock lockstep|realtime]\n"
      "                            [--attack KIND@TICK,...] [--flood RATE:SECONDS@TICK]\n"
      "                            [--record-lines FILE] [--replay-lines FILE]";
  p.description =
      "MISSION is a name in config/missions/ or a path (sections mission, vehicle, plant: the vehicle\n"
      "it plays is exactly auv_plant's). Each tick k it sends $PAUVN and $PAUVS with seq k, waits for\n"
      "$PAUVR of seq k and holds that rudder over [kT, (k+1)T). lockstep: waits as long as it takes,\n"
      "repeating its sentences every 250 ms. realtime: the first tick waits for the bridge the same way\n"
      "(the start gate), then ticks at absolute deadlines on the monotonic clock. A tick without a demand\n"
      "in time goes to the vehicle's own watchdog, auv_plant's rule (hold one tick, then neutral and\n"
      "STATUS_FAILSAFE_RUDDER in its status field). Bad lines are counted per class, logged\n"
      "(rate-limited) and dropped; the counts are printed at the end of the mission. With a key it\n"
      "first says hello ($PAUVH, a fresh nonce) until the bridge answers ($PAUVA, both nonces), then\n"
      "tags its tick sentences under the session key made of them and takes only demands tagged so;\n"
      "an answer to another nonce (another run's) is ignored. Stays until SIGINT/SIGTERM.\n"
      "Fault injection, for the tests of auv_bridge's link (what anyone sending from the vehicle's\n"
      "address could do), right after the vehicle's own sentences of TICK:\n"
      "  --attack future@T   a $PAUVN of seq T+1000000 (tagged when the link has a key)\n"
      "           past@T     a $PAUVN of seq T-10 (tagged when the link has a key)\n"
      "           forged@T   a $PAUVN of seq T+1, 500 m north of the vehicle, untagged\n"
      "           badtag@T   the same forgery, tagged under another key\n"
      "           replay@T   the vehicle's own lines of tick T-5 and of tick T again, byte for byte\n"
      "           glitch@T   the vehicle's own navigation of tick T 500 m north of the truth (a bad fix)\n"
      "           hijack@T   the vehicle flies a forger's demand for tick T, 25 deg the other way\n"
      "  --flood RATE:SECONDS@TICK  UDP only: RATE junk datagrams/s for SECONDS from TICK, from the\n"
      "           vehicle's socket, among its own sentences; prints what it sent.\n"
      "  --record-lines FILE  writes every distinct line sent and taken, per tick (an eavesdropper's\n"
      "           recording); --replay-lines FILE sends the recorded lines of each tick again (another\n"
      "           run's, with the same key) before its own, and takes the recorded demands of that\n"
      "           tick as if the bridge had sent them first.";
  p.interface =
      "auv_vehicle_emulator (no DDS)\n"
      "  link   the vehicle's end of the link file (udp.vehicle, or serial.vehicle_device / --device):\n" +
      auv::link::describe_sentences() +
      "  sends  $PAUVN and $PAUVS each tick; reads $PAUVR. With a key, first $PAUVH (its nonce) every\n"
      "         250 ms until $PAUVA answers it; the tick sentences then carry the session key's tags\n"
      "  files  MISSION (sections mission, vehicle, plant), the vehicle file it names, the link file\n";
  p.example = std::string(
                  "# auv_vehicle_emulator reads a link file (--link) and the mission (sections mission,\n"
                  "# vehicle, plant: see auv_plant --example):\n") +
              auv::link::example_link_yaml();
  p.options = {{"link", "FILE", "link file, or a name in config/bridge/ (default: udp)"},
               {"device", "TTY", "serial link: the tty to open instead of link.serial.vehicle_device"},
               {"key", "FILE", "authenticate the link with this pre-shared key (instead of link.auth.key_file)"},
               {"attack", "KIND@TICK,...", "fault injection: sentences an attacker could send (see above)"},
               {"flood", "RATE:SECONDS@TICK", "fault injection: a flood of junk datagrams (UDP)"},
               {"record-lines", "FILE", "fault injection: record the lines of this run (see above)"},
               {"replay-lines", "FILE", "fault injection: replay the lines of another run (see above)"},
               auv::clock_cli_option(),
               auv::start_cli_option()};
  p.exit_codes = {{auv::kExitOk, "stopped"},
                  {auv::kExitFailure, "failure (e.g. the link cannot be opened)"},
                  {auv::kExitUsage, ""}};
  return p;
}
