#include "auv/common/config_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "auv/common/angles.hpp"

namespace auv {
namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

std::string range_text(double min, double max) {
  std::ostringstream s;
  s << "[" << min << ", " << max << "]";
  return s.str();
}

// Strict number parsing: the whole scalar must be a finite number (no NaN, no inf, no "1.5 m").
double parse_number(const std::string& file, const std::string& at, const YAML::Node& n, double min, double max) {
  if (!n.IsScalar()) throw ConfigError(file, at, "expected a number, got " + describe(n));
  const std::string& s = n.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw ConfigError(file, at, "expected a number, got " + describe(n));
  if (!std::isfinite(v)) throw ConfigError(file, at, "expected a finite number, got " + describe(n));
  if (v < min || v > max) throw ConfigError(file, at, "value " + s + " is out of range " + range_text(min, max));
  return v;
}

}  // namespace

ConfigError::ConfigError(const std::string& file, const std::string& key_path, const std::string& reason)
    : std::runtime_error(file + ": " + (key_path.empty() ? std::string("(top level)") : key_path) + ": " + reason),
      file_(file),
      key_path_(key_path),
      reason_(reason) {}

namespace {
// YAML allows a key twice in a map and yaml-cpp keeps the first silently: a mission file edited by
// hand must not fly a value other than the one its author last wrote, so a repeat is an error.
void check_no_duplicate_keys(const std::string& file, const YAML::Node& node, const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, int> seen;  // key -> line (1-based)
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = seen.emplace(key, line);
      if (!fresh)
        throw ConfigError(file, child,
                          "duplicate key, on line " + std::to_string(it->second) + " and on line " +
                              std::to_string(line) + " (YAML keeps only the first: write it once)");
      check_no_duplicate_keys(file, kv.second, child);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      check_no_duplicate_keys(file, node[i], path + "[" + std::to_string(i) + "]");
  }
}
}  // namespace

namespace {
constexpr std::size_t kMaxFileBytes = 4u << 20;  // a mission is a few kB
constexpr std::size_t kMaxNodes = 100000;        // as expanded
constexpr int kMaxDepth = 32;                    // the missions nest 4 deep
constexpr std::size_t kMaxTextBytes = 4096;      // a name, a path

std::string read_file_text(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ConfigError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw ConfigError(path, "", std::string("cannot read the file: ") + std::strerror(err));
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMaxFileBytes) {
      ::close(fd);
      throw ConfigError(path, "", "larger than 4 MiB: not a configuration file");
    }
  }
  ::close(fd);
  return text;
}

// The offset of the first byte that is not valid UTF-8 (or a NUL), or npos.
std::size_t invalid_text_at(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t len = c == 0                     ? 0
                            : c < 0x80                 ? 1
                            : (c >= 0xC2 && c <= 0xDF) ? 2
                            : (c & 0xF0) == 0xE0       ? 3
                            : (c >= 0xF0 && c <= 0xF4) ? 4
                                                       : 0;
    if (len == 0 || i + len > s.size()) return i;
    for (std::size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return i;
    i += len;
  }
  return std::string::npos;
}

std::string line_of(const std::string& text, std::size_t offset) {
  return std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// Walks the document as the readers will, aliases expanded, and stops at the limits.
void check_expansion(const std::string& file, const YAML::Node& n, int depth, std::size_t& nodes) {
  if (++nodes > kMaxNodes)
    throw ConfigError(file, "",
                      "expands to more than " + std::to_string(kMaxNodes) +
                          " nodes, aliases counted each time they are used (an alias bomb, or not a configuration)");
  if (depth > kMaxDepth) throw ConfigError(file, "", "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (n.IsMap())
    for (const auto& kv : n) {
      check_expansion(file, kv.first, depth + 1, nodes);
      check_expansion(file, kv.second, depth + 1, nodes);
    }
  else if (n.IsSequence())
    for (const auto& e : n) check_expansion(file, e, depth + 1, nodes);
}
}  // namespace

YAML::Node load_yaml_file(const std::string& path) {
  if (const std::string why = unreadable_file_reason(path); !why.empty()) throw ConfigError(path, "", why);
  const std::string text = read_file_text(path);
  if (const std::size_t at = invalid_text_at(text); at != std::string::npos)
    throw ConfigError(path, "",
                      std::string(text[at] == 0 ? "a NUL byte" : "not valid UTF-8") + " on line " + line_of(text, at) +
                          ": not a text file");
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (docs.size() > 1)
    throw ConfigError(path, "",
                      "holds " + std::to_string(docs.size()) +
                          " YAML documents ('---'): a configuration is one, and the others would be ignored");
  YAML::Node doc = docs.empty() ? YAML::Node() : docs.front();
  std::size_t nodes = 0;
  check_expansion(path, doc, 0, nodes);
  return doc;
}

ConfigFile::ConfigFile(const std::string& file_path)
    : file_(file_path), read_(std::make_shared<std::set<std::string>>()) {
  const auto slash = file_path.find_last_of('/');
  dir_ = slash == std::string::npos ? "." : file_path.substr(0, slash);
  doc_ = load_yaml_file(file_path);
  if (!doc_.IsMap()) throw ConfigError(file_path, "", "the top level must be a map of keys");
  check_no_duplicate_keys(file_path, doc_, "");
}

ConfigSection ConfigFile::root() const { return ConfigSection(this, doc_, ""); }

namespace {
void check_map(const ConfigFile& f, const YAML::Node& node, const std::string& path,
               const std::set<std::string>& read) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string child = path.empty() ? key : path + "." + key;
    if (!read.count(child)) throw ConfigError(f.file(), child, "unknown key (misspelt, or not used here)");
    if (kv.second.IsMap()) check_map(f, kv.second, child, read);
    if (kv.second.IsSequence()) {
      for (std::size_t i = 0; i < kv.second.size(); ++i) {
        if (kv.second[i].IsMap()) check_map(f, kv.second[i], child + "[" + std::to_string(i) + "]", read);
      }
    }
  }
}
}  // namespace

void ConfigFile::check_no_unknown_keys() const { check_map(*this, doc_, "", *read_); }

ConfigSection::ConfigSection(const ConfigFile* file, YAML::Node node, std::string path)
    : file_(file), node_(std::move(node)), path_(std::move(path)) {}

const std::string& ConfigSection::file() const { return file_->file(); }

std::string ConfigSection::child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void ConfigSection::fail(const std::string& key, const std::string& reason) const {
  throw ConfigError(file_->file(), key.empty() ? path_ : child_path(key), reason);
}

bool ConfigSection::has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node ConfigSection::value(const std::string& key) const {
  YAML::Node n = node_[key];
  if (!n.IsDefined()) fail(key, "missing required key");
  if (n.IsNull()) fail(key, "has no value");
  file_->mark_read(child_path(key));
  return n;
}

double ConfigSection::number(const std::string& key, double min, double max) const {
  return parse_number(file_->file(), child_path(key), value(key), min, max);
}

double ConfigSection::angle_deg(const std::string& key, double min_deg, double max_deg) const {
  return deg2rad(number(key, min_deg, max_deg));
}

std::int64_t ConfigSection::integer(const std::string& key, std::int64_t min, std::int64_t max) const {
  const YAML::Node n = value(key);
  if (!n.IsScalar()) fail(key, "expected an integer, got " + describe(n));
  const std::string& s = n.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) fail(key, "expected an integer, got " + describe(n));
  if (v < min || v > max)
    fail(key, "value " + s + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v;
}

bool ConfigSection::boolean(const std::string& key) const {
  const YAML::Node n = value(key);
  if (n.IsScalar()) {
    if (n.Scalar() == "true") return true;
    if (n.Scalar() == "false") return false;
  }
  fail(key, "expected true or false, got " + describe(n));
}

std::string ConfigSection::text(const std::string& key) const {
  const YAML::Node n = value(key);
  if (!n.IsScalar()) fail(key, "expected a text, got " + describe(n));
  const std::string& s = n.Scalar();
  if (s.size() > kMaxTextBytes) fail(key, "longer than " + std::to_string(kMaxTextBytes) + " bytes");
  // An escape ("\0", "\n") can put one in: a NUL would end a path early and read another file.
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      fail(key, "holds a control character (code " + std::to_string(static_cast<unsigned char>(c)) + ")");
  if (invalid_text_at(s) != std::string::npos) fail(key, "not valid UTF-8");
  return s;
}

std::string ConfigSection::choice(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string v = text(key);
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "'" + v + "' is not one of: " + list);
}

std::vector<double> ConfigSection::numbers(const std::string& key, double min, double max) const {
  const YAML::Node n = value(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers, got " + describe(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(parse_number(file_->file(), child_path(key) + "[" + std::to_string(i) + "]", n[i], min, max));
  return out;
}

std::string unreadable_file_reason(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT ? "no such file: " + path : "cannot read " + path + ": " + std::strerror(errno);
  if (S_ISDIR(st.st_mode)) return path + " is a directory, expected a file";
  if (!S_ISREG(st.st_mode)) return path + " is not a regular file";
  if (::access(path.c_str(), R_OK) != 0) return "cannot read " + path + ": " + std::strerror(errno);
  return "";
}

std::string ConfigSection::path(const std::string& key) const {
  const std::string p = text(key);
  if (p.empty()) fail(key, "expected a file path, got an empty text");
  const std::string full = p.front() == '/' ? p : file_->directory() + "/" + p;
  if (const std::string why = unreadable_file_reason(full); !why.empty()) fail(key, why);
  return full;
}

ConfigSection ConfigSection::section(const std::string& key) const {
  const YAML::Node n = value(key);
  if (!n.IsMap()) fail(key, "expected a map of keys, got " + describe(n));
  return ConfigSection(file_, n, child_path(key));
}

ConfigSection ConfigSection::section_or_empty(const std::string& key) const {
  if (has(key)) return section(key);
  return ConfigSection(file_, YAML::Node(YAML::NodeType::Map), child_path(key));
}

std::vector<ConfigSection> ConfigSection::sections(const std::string& key) const {
  const YAML::Node n = value(key);
  if (!n.IsSequence()) fail(key, "expected a list, got " + describe(n));
  std::vector<ConfigSection> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string at = child_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw ConfigError(file_->file(), at, "expected a map of keys, got " + describe(n[i]));
    out.push_back(ConfigSection(file_, n[i], at));
  }
  return out;
}

double ConfigSection::number_or(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? number(key, min, max) : fallback;
}

std::int64_t ConfigSection::integer_or(const std::string& key, std::int64_t fallback, std::int64_t min,
                                       std::int64_t max) const {
  return has(key) ? integer(key, min, max) : fallback;
}

bool ConfigSection::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

std::string ConfigSection::choice_or(const std::string& key, const std::string& fallback,
                                     const std::vector<std::string>& allowed) const {
  return has(key) ? choice(key, allowed) : fallback;
}

}  // namespace auv
