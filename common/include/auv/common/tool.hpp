// What the operator tools (auv_echo, auv_monitor) share: they hear every vehicle (the DDS partition
// wildcard vehicle_*) or one (--vehicle N: the partition vehicle_N, and samples of another
// vehicle_id dropped); they announce themselves in discovery under their own program name, which
// is never a vehicle side and never counted as serving a vehicle (so they never make a launch
// refuse); and they write nothing on the control topics.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/dds.hpp"

namespace auv {

struct ToolSetup {
  dds::DdsOptions dds;
  std::optional<std::uint32_t> vehicle;  // --vehicle N; none: every vehicle
  // Whether a sample of this vehicle_id is one the tool was asked for.
  bool wants(std::uint32_t vehicle_id) const { return !vehicle || *vehicle == vehicle_id; }
};

// --domain, --qos, --participant-profile, --vehicle (as the tools mean it).
std::vector<CliOption> tool_cli_options();

// Exits with a usage error (2) on a bad value.
ToolSetup setup_tool(const CommandLine& cli, const std::string& program);

}  // namespace auv
