// auv_echo --list: listens to discovery for --wait seconds, then prints every writer and reader
// announced and whether each pair matches (endpoint_match.hpp decides; this gathers what discovery
// carries, as Fast DDS 2.9 cannot say which endpoints matched).
#pragma once

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/tool.hpp"

namespace auv::echo {

// Prints the listing (text, or JSON with --json) on stdout; returns the exit code.
int list_endpoints(ToolSetup& setup, const CommandLine& cli, const std::string& program);

}  // namespace auv::echo
