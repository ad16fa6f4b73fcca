// auv_echo's --help, --example and --interface text.
#include "echo_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/tool.hpp"

auv::ProgramInfo auv::echo_info() {
  auv::ProgramInfo p;
  p.name = "auv_echo";
  p.summary = "prints the samples of a topic as they arrive, or lists the writers and readers on the domain";
  p.usage =
      "auv_echo TOPIC [--vehicle N] [--json] [--count N] [--timeout S] [options]\n       auv_echo --list [--vehicle N] "
      "[--json] [--wait S] [options]";
  p.description =
      "TOPIC is one of auv/state, auv/target, auv/heading_ref, auv/rudder, auv/event, auv/counters.\n"
      "Each sample is printed on one line as it arrives: the topic, then every field by its IDL name\n"
      "(text: doubles with 10 significant digits; --json: one JSON object a line, doubles with 17, so a\n"
      "value reads back exactly, NaN as null). It reads with the project's QoS (config/qos): the control\n"
      "topics with the recorder's reader profile (reliable, transient local, keep last 1000, no deadline,\n"
      "so it matches every writer and gets the samples still in the writers' history), auv/event and\n"
      "auv/counters with their own. It hears every vehicle (the partition wildcard vehicle_*), or with\n"
      "--vehicle N the partition vehicle_N only and samples whose vehicle_id is N.\n"
      "--list listens to discovery for --wait seconds (default 2), then prints the participants (name\n"
      "and what each announced) and per topic its type, every writer and reader with its participant\n"
      "and QoS (reliability, durability, deadline, liveliness, partitions), and the endpoints of the\n"
      "other side each matches and does not (with the first rule broken). Fast DDS 2.9 cannot tell a\n"
      "process what its endpoints are matched with (get_matched_* are not implemented), so 'matches' is\n"
      "decided here from what discovery announces, by the DDS rules: same topic and type, a partition in\n"
      "common (fnmatch wildcards; two patterns never match each other), reliable only from a reliable\n"
      "writer, the writer's durability at least the reader's (volatile < transient_local < transient <\n"
      "persistent), its deadline at most the reader's, its liveliness kind at least the reader's and its\n"
      "lease at most the reader's, and the same ownership kind. auv_echo's own endpoints are not listed.\n"
      "Ends on Ctrl-C, after --count samples, or after --timeout seconds.";
  p.interface =
      "auv_echo\n"
      "  reads  TOPIC (one of the six)  profile recorder_reader (state, target, heading_ref, rudder),\n"
      "                                 event_reader, counters_reader\n"
      "  reads  DDS discovery (participants, writers, readers)   with --list\n"
      "  writes stdout only; nothing on DDS\n";
  p.example =
      "# auv_echo reads no file. For example:\n"
      "#   auv_echo auv/state --vehicle 1            every state of vehicle 1, one line each\n"
      "#   auv_echo auv/rudder --json --count 10     ten commands of any vehicle, as JSON\n"
      "#   auv_echo --list                           who writes and reads what, and what matches\n";
  p.options = auv::tool_cli_options();
  p.options.insert(p.options.begin(),
                   {{"list", "", "list the participants, topics, writers and readers on the domain instead"},
                    {"json", "", "one JSON object per line (per listing with --list)"},
                    {"count", "N", "stop after N samples"},
                    {"timeout", "S", "stop after S seconds (exit 1 if --count was not reached)"},
                    {"wait", "S", "with --list: how long to listen to discovery first (default 2)"},
                    {"profile", "NAME", "the reader's QoS profile instead of the topic's (see above)"}});
  p.exit_codes = {{auv::kExitOk, "ok (--count reached, --list printed, stopped)"},
                  {auv::kExitFailure, "fewer than --count samples before the timeout, or a DDS failure"},
                  {auv::kExitUsage, "bad command line"}};
  return p;
}
