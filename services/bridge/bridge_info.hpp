// auv_bridge's --help, --example and --interface text, apart from main so the program reads as its loop.
#pragma once

#include "auv/common/cli.hpp"

namespace auv {
ProgramInfo bridge_info();
}  // namespace auv
