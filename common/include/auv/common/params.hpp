// The mission file's parameters, each declared once (key, type, default, range, unit, meaning):
// the loader checks a file against these declarations, and --example, docs/parameters.md and
// config/mission.schema.json are generated from them, so that none of them can drift from the others.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "auv/common/config_reader.hpp"

namespace auv::params {

enum class ParamType {
  kNumber,   // a finite real number
  kInteger,  // a whole number
  kBool,     // true or false
  kText,     // any text
  kEnum,     // one of `choices`
  kPath,     // a file path, relative to the mission file's directory
  kMap,      // a map of keys (declared below it)
  kList,     // a list of maps (its entries' keys are declared as "key[].child")
};
const char* to_string(ParamType t);

// A key applies only when another key holds one of these values (e.g. plant.target.kind: cable).
struct Condition {
  std::string key;                  // dotted path from the top of the file
  std::vector<std::string> values;  // as written in the file
};

struct ParamDecl {
  std::string key;  // dotted path from the top of the file; a list's entries: "guidance.waypoints[].x_m"
  ParamType type = ParamType::kNumber;
  bool required = true;
  std::string default_yaml;  // when not required: the value an absent key takes, as written in YAML
  // Inclusive bounds of numbers and integers (max exclusive when max_exclusive).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool max_exclusive = false;
  std::string max_reason;
  std::int64_t int_min = std::numeric_limits<std::int64_t>::min();
  std::int64_t int_max = std::numeric_limits<std::int64_t>::max();
  // A lower bound from a value read earlier in the file: at least min_factor times that key's value
  // (e.g. a time of at least one sample period). `min` stays the bound that holds whatever it is.
  std::string min_of;
  double min_factor = 1;
  std::vector<std::string> choices;     // kEnum
  std::string unit;                     // "m", "deg", "s", "" when none
  std::string meaning;                  // one line
  std::vector<Condition> applies_when;  // all must hold; empty: always
  // --example: the value written (default_yaml when empty), or for a list its entries in flow style.
  std::string example;
  std::vector<std::string> example_items;
  std::string section_title;  // kMap at the top level: the section's heading in the docs
  // kList: the fewest entries, and what the error says when there are fewer ("needs at least ...").
  std::size_t min_items = 0;
  std::string too_few_items;
  // Not required and no default: what the absence of the key means ("no slew constraint").
  std::string absent_means;

  // The builder the declaration files use: number("mpc.q").range(0, 1e6).unit("1/rad^2").means("...").
  ParamDecl& range(double lo, double hi) {
    min = lo, max = hi;
    return *this;
  }
  // An exclusive upper bound, and why the bound itself is not allowed (said with the error).
  ParamDecl& below(double hi, const std::string& why) {
    max = hi, max_exclusive = true, max_reason = why;
    return *this;
  }
  ParamDecl& irange(std::int64_t lo, std::int64_t hi) {
    int_min = lo, int_max = hi;
    return *this;
  }
  ParamDecl& at_least(const std::string& other_key, double factor = 1) {
    min_of = other_key, min_factor = factor;
    return *this;
  }
  ParamDecl& optional(const std::string& fallback_yaml) {
    required = false, default_yaml = fallback_yaml;
    return *this;
  }
  // Optional without a value standing in for it: absent switches something off (said by `what`).
  ParamDecl& optional_none(const std::string& what) {
    required = false, absent_means = what;
    return *this;
  }
  // Required in its map, but the whole map absent gives it this value (e.g. offset_free.enabled).
  ParamDecl& or_when_map_absent(const std::string& fallback_yaml) {
    default_yaml = fallback_yaml;
    return *this;
  }
  ParamDecl& at_least_items(std::size_t n, const std::string& message) {
    min_items = n, too_few_items = message;
    return *this;
  }
  ParamDecl& in(const std::string& u) {
    unit = u;
    return *this;
  }
  ParamDecl& means(const std::string& m) {
    meaning = m;
    return *this;
  }
  ParamDecl& when(const std::string& other_key, std::vector<std::string> values) {
    applies_when.push_back({other_key, std::move(values)});
    return *this;
  }
  ParamDecl& eg(const std::string& value_yaml) {
    example = value_yaml;
    return *this;
  }
  ParamDecl& eg_items(std::vector<std::string> items) {
    example_items = std::move(items);
    return *this;
  }
  ParamDecl& titled(const std::string& t) {
    section_title = t;
    return *this;
  }
};

ParamDecl number(const std::string& key);
ParamDecl integer(const std::string& key);
ParamDecl boolean(const std::string& key);
ParamDecl text(const std::string& key);
ParamDecl choice(const std::string& key, std::vector<std::string> choices);
ParamDecl path(const std::string& key);
ParamDecl map(const std::string& key);
ParamDecl list(const std::string& key);

// Declarations in file order (a parent before its children), found by key.
class ParamTable {
 public:
  explicit ParamTable(std::vector<ParamDecl> decls);
  const std::vector<ParamDecl>& all() const { return decls_; }
  const ParamDecl* find(const std::string& key) const;  // nullptr when not declared
  // The declarations directly below key ("" for the top level), in declaration order.
  std::vector<const ParamDecl*> children(const std::string& key) const;

 private:
  std::vector<ParamDecl> decls_;
  std::map<std::string, std::size_t> index_;
};

// Each section's declarations (common/src/params/<section>_params.cpp), and all of them together.
std::vector<ParamDecl> mission_section_params();   // mission, vehicle
std::vector<ParamDecl> plant_section_params();     // plant
std::vector<ParamDecl> goal_section_params();      // goal
std::vector<ParamDecl> guidance_section_params();  // guidance
std::vector<ParamDecl> mpc_section_params();       // mpc
const ParamTable& mission_params();

// "guidance.waypoints[3].x_m" -> "guidance.waypoints[].x_m": the key a value's declaration has.
std::string declared_key(const std::string& key_path);

// A section of a file read through a table of declarations: each accessor finds the key's
// declaration and applies its type, range, allowed values and default. Reading a key that is not
// declared, or as another type than declared, is a programming error (std::logic_error), which the
// loader's tests reach. Errors in the file are ConfigError (file, key path, reason), as ConfigSection's.
class ParamReader {
 public:
  ParamReader(const ConfigSection& section, const ParamTable& table);

  double number(const std::string& key) const;
  // A key in degrees (unit "deg" or "deg/s"), returned in radians (per second).
  double radians(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string choice(const std::string& key) const;
  std::string path(const std::string& key) const;
  ParamReader section(const std::string& key) const;
  // An optional map: absent, a section of no keys (whose optional keys then read their defaults).
  ParamReader section_or_empty(const std::string& key) const;
  std::vector<ParamReader> sections(const std::string& key) const;

  bool has(const std::string& key) const { return section_.has(key); }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const { section_.fail(key, reason); }
  const std::string& file() const { return section_.file(); }

 private:
  struct Context {
    const ParamTable* table;
    std::map<std::string, double> numbers_read;  // key path -> value, for bounds taken from other keys
  };
  ParamReader(const ConfigSection& section, std::shared_ptr<Context> context);
  const ParamDecl& declaration(const std::string& key, ParamType expected) const;
  // Absent and optional: the declared default is used (required and absent: ConfigSection's error).
  bool use_default(const std::string& key, const ParamDecl& d) const {
    return !has(key) && !d.default_yaml.empty() && (!d.required || map_absent_);
  }

  ConfigSection section_;
  std::shared_ptr<Context> context_;
  bool map_absent_ = false;  // a section_or_empty of a map the file does not have
};

// A declared default as the loader uses it (the default of a number in degrees stays in degrees).
double default_number(const ParamDecl& d);
std::int64_t default_integer(const ParamDecl& d);
bool default_boolean(const ParamDecl& d);

// The annotated example mission, generated from the declarations: every key with its default or
// example value and its meaning; keys that do not apply to the example's choices commented out.
std::string example_mission();

}  // namespace auv::params
