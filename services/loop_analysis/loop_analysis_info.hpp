// auv_loop_analysis's --help, --example and --interface text, apart from main so the program reads as its loop.
#pragma once

#include "auv/common/cli.hpp"

namespace auv {
ProgramInfo loop_analysis_info();
}  // namespace auv
