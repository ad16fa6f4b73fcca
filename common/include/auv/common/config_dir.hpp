// Where every program finds config/ (missions, models, vehicles, bridge links, QoS profiles): one rule.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace auv {

// No configuration folder where one was looked for; the message names every place and the override.
class ConfigDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ConfigDirCandidate {
  std::string path;  // a folder that may hold missions/, models/, qos/...
  std::string why;   // how it was found, for the error message: "AUV_CONFIG_DIR", "install prefix"...
};

// The places looked in, in order, for a program at executable (an absolute path):
//   1. $AUV_CONFIG_DIR when set and not empty: a site configuration, and then the only place (one
//      that is missing is an error, not a silent fall back to the shipped files);
//   2. <bin>/../share/auv/config: installed (PREFIX/bin/auv_sim finds PREFIX/share/auv/config);
//   3. <bin>/../../share/auv/config: the build tree (build/services/sim/auv_sim finds
//      build/share/auv/config, which CMake links to the source's config/).
std::vector<ConfigDirCandidate> config_dir_candidates(const char* env_override, const std::string& executable);

// The first candidate that is_directory accepts, as the candidate spells it; throws ConfigDirError.
std::string find_config_dir(const char* env_override, const std::string& executable,
                            const std::function<bool(const std::string&)>& is_directory);

// This process's config folder (canonical, symbolic links resolved): $AUV_CONFIG_DIR, else found from
// /proc/self/exe. Throws ConfigDirError.
std::string config_dir();

// The absolute path of this process's executable (/proc/self/exe), "" when it cannot be read.
std::string executable_path();

}  // namespace auv
