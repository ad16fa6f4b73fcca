// The declaration table and the reader that checks a file against it.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "auv/common/angles.hpp"
#include "auv/common/params.hpp"

namespace auv::params {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::kNumber:
      return "number";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kBool:
      return "bool";
    case ParamType::kText:
      return "text";
    case ParamType::kEnum:
      return "enum";
    case ParamType::kPath:
      return "path";
    case ParamType::kMap:
      return "map";
    case ParamType::kList:
      return "list";
  }
  return "?";
}

namespace {
ParamDecl declared(const std::string& key, ParamType type) {
  ParamDecl d;
  d.key = key;
  d.type = type;
  return d;
}

std::string parent_of(const std::string& key) {
  const auto dot = key.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string parent = key.substr(0, dot);
  // "guidance.waypoints[].x_m" belongs to the list "guidance.waypoints".
  if (parent.size() > 2 && parent.compare(parent.size() - 2, 2, "[]") == 0) parent.resize(parent.size() - 2);
  return parent;
}
}  // namespace

ParamDecl number(const std::string& key) { return declared(key, ParamType::kNumber); }
ParamDecl integer(const std::string& key) { return declared(key, ParamType::kInteger); }
ParamDecl boolean(const std::string& key) { return declared(key, ParamType::kBool); }
ParamDecl text(const std::string& key) { return declared(key, ParamType::kText); }
ParamDecl choice(const std::string& key, std::vector<std::string> choices) {
  ParamDecl d = declared(key, ParamType::kEnum);
  d.choices = std::move(choices);
  return d;
}
ParamDecl path(const std::string& key) { return declared(key, ParamType::kPath); }
ParamDecl map(const std::string& key) { return declared(key, ParamType::kMap); }
ParamDecl list(const std::string& key) { return declared(key, ParamType::kList); }

ParamTable::ParamTable(std::vector<ParamDecl> decls) : decls_(std::move(decls)) {
  for (std::size_t i = 0; i < decls_.size(); ++i) {
    const ParamDecl& d = decls_[i];
    if (!index_.emplace(d.key, i).second) throw std::logic_error("parameter " + d.key + " is declared twice");
    const std::string parent = parent_of(d.key);
    if (!parent.empty() && !find(parent))
      throw std::logic_error("parameter " + d.key + " is declared before its map or list " + parent);
  }
}

const ParamDecl* ParamTable::find(const std::string& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &decls_[it->second];
}

std::vector<const ParamDecl*> ParamTable::children(const std::string& key) const {
  std::vector<const ParamDecl*> out;
  for (const ParamDecl& d : decls_)
    if (parent_of(d.key) == key) out.push_back(&d);
  return out;
}

const ParamTable& mission_params() {
  static const ParamTable table = [] {
    std::vector<ParamDecl> all;
    for (auto section : {mission_section_params, plant_section_params, goal_section_params, guidance_section_params,
                         mpc_section_params}) {
      std::vector<ParamDecl> part = section();
      all.insert(all.end(), part.begin(), part.end());
    }
    return ParamTable(std::move(all));
  }();
  return table;
}

std::string declared_key(const std::string& key_path) {
  std::string out;
  for (std::size_t i = 0; i < key_path.size(); ++i) {
    out += key_path[i];
    if (key_path[i] != '[') continue;
    while (i + 1 < key_path.size() && std::isdigit(static_cast<unsigned char>(key_path[i + 1]))) ++i;
  }
  return out;
}

// Defaults are written by the declaration files, not by users: one that does not parse is a
// programming error (the declaration test parses every one).
double default_number(const ParamDecl& d) {
  char* end = nullptr;
  const double v = std::strtod(d.default_yaml.c_str(), &end);
  if (d.default_yaml.empty() || *end != '\0') throw std::logic_error("default of " + d.key + " is not a number");
  return v;
}

std::int64_t default_integer(const ParamDecl& d) {
  char* end = nullptr;
  const long long v = std::strtoll(d.default_yaml.c_str(), &end, 10);
  if (d.default_yaml.empty() || *end != '\0') throw std::logic_error("default of " + d.key + " is not an integer");
  return v;
}

bool default_boolean(const ParamDecl& d) {
  if (d.default_yaml != "true" && d.default_yaml != "false")
    throw std::logic_error("default of " + d.key + " is not true or false");
  return d.default_yaml == "true";
}

ParamReader::ParamReader(const ConfigSection& section, const ParamTable& table)
    : ParamReader(section, std::make_shared<Context>(Context{&table, {}})) {}

ParamReader::ParamReader(const ConfigSection& section, std::shared_ptr<Context> context)
    : section_(section), context_(std::move(context)) {}

const ParamDecl& ParamReader::declaration(const std::string& key, ParamType expected) const {
  const std::string at = declared_key(section_.key_path().empty() ? key : section_.key_path() + "." + key);
  const ParamDecl* d = context_->table->find(at);
  if (!d) throw std::logic_error("the loader reads " + at + ", which no declaration names");
  if (d->type != expected)
    throw std::logic_error("the loader reads " + at + " as " + to_string(expected) + ", declared " +
                           to_string(d->type));
  if (!has(key) && !d->required && d->default_yaml.empty() && expected != ParamType::kMap &&
      expected != ParamType::kList && expected != ParamType::kPath)
    throw std::logic_error("the loader reads the absent " + at + ", declared without a default (test has() first)");
  return *d;
}

double ParamReader::number(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kNumber);
  if (use_default(key, d)) return default_number(d);
  double min = d.min;
  if (!d.min_of.empty()) {
    const auto other = context_->numbers_read.find(d.min_of);
    if (other == context_->numbers_read.end())
      throw std::logic_error(d.key + " is bounded by " + d.min_of + ", which the loader has not read before it");
    min = std::max(min, d.min_factor * other->second);
  }
  const double v = section_.number(key, min, d.max);
  if (d.max_exclusive && v >= d.max) {
    char bounds[64];
    std::snprintf(bounds, sizeof bounds, "[%g, %g)", min, d.max);
    fail(key, "value " + section_.text(key) + " is out of range " + bounds +
                  (d.max_reason.empty() ? "" : ": " + d.max_reason));
  }
  context_->numbers_read[d.key] = v;
  return v;
}

double ParamReader::radians(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kNumber);
  if (d.unit != "deg" && d.unit != "deg/s")
    throw std::logic_error(d.key + " is read in degrees, declared in " + d.unit);
  return deg2rad(number(key));
}

std::int64_t ParamReader::integer(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kInteger);
  if (use_default(key, d)) return default_integer(d);
  return section_.integer(key, d.int_min, d.int_max);
}

bool ParamReader::boolean(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kBool);
  if (use_default(key, d)) return default_boolean(d);
  return section_.boolean(key);
}

std::string ParamReader::text(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kText);
  if (use_default(key, d)) return d.default_yaml;
  return section_.text(key);
}

std::string ParamReader::choice(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kEnum);
  if (use_default(key, d)) return d.default_yaml;
  return section_.choice(key, d.choices);
}

std::string ParamReader::path(const std::string& key) const {
  declaration(key, ParamType::kPath);
  return section_.path(key);
}

ParamReader ParamReader::section(const std::string& key) const {
  declaration(key, ParamType::kMap);
  return ParamReader(section_.section(key), context_);
}

ParamReader ParamReader::section_or_empty(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kMap);
  if (d.required) throw std::logic_error(d.key + " is read as optional, declared required");
  ParamReader r(section_.section_or_empty(key), context_);
  r.map_absent_ = !has(key);
  return r;
}

std::vector<ParamReader> ParamReader::sections(const std::string& key) const {
  const ParamDecl& d = declaration(key, ParamType::kList);
  std::vector<ParamReader> out;
  for (const ConfigSection& s : section_.sections(key)) out.push_back(ParamReader(s, context_));
  if (out.size() < d.min_items) fail(key, d.too_few_items + ", has " + std::to_string(out.size()));
  return out;
}

}  // namespace auv::params
