// auv_guidance's --help, --example and --interface text, apart from main so the program reads as its loop.
#pragma once

#include "auv/common/cli.hpp"

namespace auv {
ProgramInfo guidance_info();
}  // namespace auv
