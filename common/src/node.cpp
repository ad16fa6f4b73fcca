#include "auv/common/node.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <utility>

#include "auv/common/config_reader.hpp"
#include "auv/common/failsafe.hpp"
#include "auv/common/vehicle_side.hpp"

namespace auv {

std::vector<CliOption> node_cli_options() {
  auto opts = dds_cli_options();
  opts.push_back({"without-recorder", "", "do not wait for auv_recorder's readers at start-up"});
  opts.push_back({"startup-timeout", "S", "seconds to wait for the other processes at start-up (default 30)"});
  return opts;
}

bool leaves_host(const std::string& participant_profile) {
  return participant_profile == "auv_participant_network" || participant_profile == "auv_participant_discovery_server";
}

std::string insecure_text(const std::string& participant_profile) {
  return "participant profile " + participant_profile +
         " carries the vehicle's control loop off this host without DDS-Security (--insecure): anyone on the "
         "network can read it, and join it with a copied announcement";
}

void require_security_off_host(const CommandLine& cli, const std::string& program, dds::DdsOptions& dds) {
  if (!leaves_host(dds.participant_profile) || !dds.security_dir.empty()) return;
  const char* env = std::getenv("AUV_INSECURE");
  const bool insecure = cli.flag("insecure") || (env && std::string(env) == "1");
  if (!insecure)
    cli.usage_error("participant profile " + dds.participant_profile +
                    " leaves this host: give DDS-Security credentials, --security-dir DIR or AUV_SECURITY_DIR (made "
                    "by scripts/make_security.sh DIR, the same DIR on every host), or, knowingly, --insecure (or "
                    "AUV_INSECURE=1)");
  std::cerr << program << ": warning: " << insecure_text(dds.participant_profile) << std::endl;
  dds.insecure_off_host = true;
}

NodeSetup setup_node(const CommandLine& cli, const std::string& program) {
  return setup_node(cli, program, load_mission_or_exit(cli, program));
}

NodeSetup setup_node(const CommandLine& cli, const std::string& program, MissionConfig mission) {
  NodeSetup s;
  s.mission = std::move(mission);
  const char* env_domain = std::getenv("AUV_DOMAIN_ID");
  long default_domain = 0;
  if (env_domain && *env_domain) {
    char* end = nullptr;
    default_domain = std::strtol(env_domain, &end, 10);
    if (*end != '\0' || default_domain < 0 || default_domain > 232)
      cli.usage_error(std::string("AUV_DOMAIN_ID must be an integer in [0, 232], got '") + env_domain + "'");
  }
  s.dds.domain_id = static_cast<int>(cli.integer_or("domain", default_domain, 0, 232));
  s.dds.qos_file = cli.value_or("qos", "");
  const char* env_security = std::getenv("AUV_SECURITY_DIR");
  s.dds.security_dir = cli.value_or("security-dir", env_security ? env_security : "");
  const char* env_profile = std::getenv("AUV_PARTICIPANT_PROFILE");
  s.dds.participant_profile =
      cli.value_or("participant-profile", env_profile && *env_profile ? env_profile : "auv_participant");
  require_security_off_host(cli, program, s.dds);
  s.dds.user_data = announce(program, s.mission.vehicle_id);
  s.dds.partition = vehicle_partition(s.mission.vehicle_id);
  s.dds.deadline_s = failsafe::deadline_s(s.mission.sample_period_s);
  // How vehicles are kept apart: the partition (default), or a content-filtered topic on the key
  // (AUV_ISOLATION=filter, to compare the two: scripts/bench_fleet.sh --isolation).
  if (const char* iso = std::getenv("AUV_ISOLATION"); iso && *iso) {
    if (std::string(iso) == "filter") {
      s.dds.filter_by_vehicle = true;
      s.dds.filter_vehicle = s.mission.vehicle_id;
    } else if (std::string(iso) != "partition") {
      cli.usage_error(std::string("AUV_ISOLATION must be partition or filter, got '") + iso + "'");
    }
  }
  if (const char* expected = std::getenv("AUV_EXPECTED_PEERS"); expected && *expected) {
    try {
      s.expected_peers = parse_expected_peers(expected);
    } catch (const std::invalid_argument& e) {
      cli.usage_error(std::string("AUV_EXPECTED_PEERS (the launcher's PROGRAM=PID list): ") + e.what());
    }
  }
  s.with_recorder = !cli.flag("without-recorder");
  s.startup_timeout = std::chrono::milliseconds(1000 * cli.integer_or("startup-timeout", 30, 1, 3600));
  return s;
}

std::string vehicle_partition(std::uint32_t vehicle_id) { return "vehicle_" + std::to_string(vehicle_id); }

std::string matched_text(std::vector<std::string> have, const std::vector<std::string>& expected) {
  std::sort(have.begin(), have.end());
  std::string text;
  for (const auto& h : have) text += (text.empty() ? "" : ", ") + h;
  if (text.empty()) text = "none";
  std::string missing;
  for (const auto& e : expected)
    if (std::find(have.begin(), have.end(), e) == have.end()) missing += (missing.empty() ? "" : ", ") + e;
  if (!missing.empty()) text += " (missing: " + missing + ")";
  return text;
}

unsigned long RateLimitedLog::warn(const std::string& key, const std::string& text) {
  const auto now = std::chrono::steady_clock::now();
  auto& entry = last_[key];
  ++entry.second;
  if (entry.second > 1 && now - entry.first < interval_) return 0;
  std::cerr << program_ << ": " << text;
  if (entry.second > 1) std::cerr << " (" << entry.second << " so far)";
  std::cerr << std::endl;
  entry.first = now;
  return entry.second;
}

}  // namespace auv
