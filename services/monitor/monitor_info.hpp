// auv_monitor's --help, --example and --interface text, apart from main so the program reads as its loop.
#pragma once

#include "auv/common/cli.hpp"

namespace auv {
ProgramInfo monitor_info();
}  // namespace auv
