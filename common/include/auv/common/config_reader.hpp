// Strict YAML config reading: every key must be known, present, of the right type and in range.
// A problem is reported as ConfigError naming the file, the key path and the reason.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "auv/common/exit_codes.hpp"

namespace auv {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key_path, const std::string& reason);
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, key_path_, reason_;
};

// Why path cannot be read as a config file (missing, a directory, not a regular file, no
// permission), or "" when it can.
std::string unreadable_file_reason(const std::string& path);

// The one YAML document of a file, read within limits (ConfigError naming the file and the cause):
// at most 4 MiB, valid UTF-8 without NUL, one document, nested at most 32 deep, at most 100,000
// nodes as expanded (an alias counts every time it is used: a 700-byte alias bomb expands to
// billions). Every YAML file the programs read goes through it.
YAML::Node load_yaml_file(const std::string& path);

// kExitConfigError: the exit code of every program when its configuration is rejected.

// One YAML file opened for strict reading. Keep the ConfigFile alive while its sections are read;
// call check_no_unknown_keys() after the last read so a misspelt key is an error, not a default.
class ConfigFile;

class ConfigSection {
 public:
  // Required values; min/max are inclusive bounds.
  double number(const std::string& key, double min, double max) const;
  // A value in degrees in the file (key ends in _deg), returned in radians.
  double angle_deg(const std::string& key, double min_deg, double max_deg) const;
  std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::vector<double> numbers(const std::string& key, double min, double max) const;
  // A path relative to the directory of this file (absolute paths are kept), which must name a
  // readable regular file.
  std::string path(const std::string& key) const;
  ConfigSection section(const std::string& key) const;
  // The map at key, or a map of no keys at that path when the file has none (an optional map).
  ConfigSection section_or_empty(const std::string& key) const;
  // Sequences of maps (e.g. a waypoint list).
  std::vector<ConfigSection> sections(const std::string& key) const;

  // Optional values: absent means the default; present but wrong is still an error.
  bool has(const std::string& key) const;
  double number_or(const std::string& key, double fallback, double min, double max) const;
  std::int64_t integer_or(const std::string& key, std::int64_t fallback, std::int64_t min, std::int64_t max) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed) const;

  const std::string& key_path() const { return path_; }
  const std::string& file() const;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  friend class ConfigFile;
  ConfigSection(const ConfigFile* file, YAML::Node node, std::string path);
  YAML::Node value(const std::string& key) const;  // marks the key as read; throws when missing
  std::string child_path(const std::string& key) const;

  const ConfigFile* file_;
  YAML::Node node_;
  std::string path_;  // "" at the root, "mpc.ga" below
};

class ConfigFile {
 public:
  // Throws ConfigError when the file is missing or is not valid YAML, or its top level is not a map.
  explicit ConfigFile(const std::string& file_path);
  ConfigSection root() const;
  const std::string& file() const { return file_; }
  const std::string& directory() const { return dir_; }
  // Throws ConfigError naming the first key that no reader asked for.
  void check_no_unknown_keys() const;

 private:
  friend class ConfigSection;
  void mark_read(const std::string& key_path) const { read_->insert(key_path); }
  std::string file_, dir_;
  YAML::Node doc_;
  std::shared_ptr<std::set<std::string>> read_;
};

}  // namespace auv
