// auv_replay's --help, --example and --interface text, apart from main so the program reads as its loop.
#pragma once

#include "auv/common/cli.hpp"

namespace auv {
ProgramInfo replay_info();
}  // namespace auv
