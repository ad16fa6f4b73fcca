#include "auv/common/config_dir.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>

namespace auv {

namespace {

std::string parent_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool is_directory(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

std::vector<ConfigDirCandidate> config_dir_candidates(const char* env_override, const std::string& executable) {
  if (env_override && *env_override) return {{env_override, "AUV_CONFIG_DIR"}};
  const std::string bin = parent_of(executable);
  return {{bin + "/../share/auv/config", "install prefix of " + executable},
          {bin + "/../../share/auv/config", "build tree of " + executable}};
}

std::string find_config_dir(const char* env_override, const std::string& executable,
                            const std::function<bool(const std::string&)>& is_dir) {
  const std::vector<ConfigDirCandidate> candidates = config_dir_candidates(env_override, executable);
  std::string tried;
  for (const auto& c : candidates) {
    if (is_dir(c.path)) return c.path;
    tried += (tried.empty() ? "" : ", ") + c.path + " (" + c.why + ")";
  }
  if (env_override && *env_override)
    throw ConfigDirError("AUV_CONFIG_DIR=" + std::string(env_override) + " is not a folder");
  throw ConfigDirError("no configuration folder: looked in " + tried +
                       "; install the package, or set AUV_CONFIG_DIR to a folder like the repository's config/");
}

std::string executable_path() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string config_dir() {
  const std::string found = find_config_dir(std::getenv("AUV_CONFIG_DIR"), executable_path(), is_directory);
  char* real = realpath(found.c_str(), nullptr);
  if (!real) return found;
  const std::string out = real;
  std::free(real);
  return out;
}

}  // namespace auv
