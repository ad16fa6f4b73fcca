// One mission flown in one process by the logic objects of the distributed processes (auv_sim).
#pragma once

#include <string>

#include "auv/common/mission_config.hpp"
#include "mission_log.hpp"

namespace auv::sim {

struct Flight {
  recorder::MissionOutcome outcome;
  double seconds = 0;
  recorder::Summary summary;
};

// Flies the mission into the results folder out (log.csv, events.csv, timing.csv, metrics.json),
// exactly as the processes fly it in lockstep; quiet: no progress line.
Flight fly(const MissionConfig& mission, const std::string& out, bool quiet);

}  // namespace auv::sim
