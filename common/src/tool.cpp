#include "auv/common/tool.hpp"

#include <cstdlib>

#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"

namespace auv {

std::vector<CliOption> tool_cli_options() {
  return {
      {"domain", "N", "DDS domain id (default: $AUV_DOMAIN_ID, else 0)"},
      {"qos", "FILE",
       "Fast DDS XML QoS profiles (default: $FASTRTPS_DEFAULT_PROFILES_FILE, else config/qos/auv_qos.xml)"},
      {"participant-profile", "NAME",
       "participant profile of the QoS file (default: $AUV_PARTICIPANT_PROFILE, else "
       "auv_participant: this host only)"},
      {"vehicle", "N",
       "hear vehicle N only (its DDS partition vehicle_N, and samples of that vehicle_id); default: every "
       "vehicle (the partition wildcard vehicle_*)"},
  };
}

ToolSetup setup_tool(const CommandLine& cli, const std::string& program) {
  ToolSetup s;
  long default_domain = 0;
  if (const char* env = std::getenv("AUV_DOMAIN_ID"); env && *env) {
    char* end = nullptr;
    default_domain = std::strtol(env, &end, 10);
    if (*end != '\0' || default_domain < 0 || default_domain > 232)
      cli.usage_error(std::string("AUV_DOMAIN_ID must be an integer in [0, 232], got '") + env + "'");
  }
  s.dds.domain_id = static_cast<int>(cli.integer_or("domain", default_domain, 0, 232));
  s.dds.qos_file = cli.value_or("qos", "");
  const char* env_profile = std::getenv("AUV_PARTICIPANT_PROFILE");
  s.dds.participant_profile =
      cli.value_or("participant-profile", env_profile && *env_profile ? env_profile : "auv_participant");
  if (cli.value("vehicle")) s.vehicle = static_cast<std::uint32_t>(cli.integer_or("vehicle", 0, 0, 4294967295L));
  s.dds.partition = s.vehicle ? vehicle_partition(*s.vehicle) : "vehicle_*";
  s.dds.user_data = announce(program, s.vehicle.value_or(0));
  return s;
}

}  // namespace auv
