// auv_sim --sweep: the mission flown once per value of one parameter, with a table of the results.
#pragma once

#include <string>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"

namespace auv::sim {

// "1..10" (integers), "0..315/45" (every 45th) or "0,0.5,1"; a usage error on anything else.
std::vector<double> parse_values(const CommandLine& cli, const std::string& text);
// key=VALUES (seed, current or direction): flies each into out/<key>-<value>/, prints the table on
// stdout; returns the exit code of the worst outcome.
int sweep(const CommandLine& cli, const MissionConfig& mission, const std::string& spec, const std::string& out);

}  // namespace auv::sim
