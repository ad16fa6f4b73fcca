#include "params_docs.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace auv::params {
namespace {

std::string number_text(double v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : separator) + i;
  return out;
}

std::string conditions_text(const ParamDecl& d) {
  std::vector<std::string> parts;
  for (const Condition& c : d.applies_when) parts.push_back(c.key + ": " + joined(c.values, " | "));
  return joined(parts, ", ");
}

bool has_range(const ParamDecl& d) {
  return (d.type == ParamType::kNumber && (std::isfinite(d.min) || std::isfinite(d.max))) ||
         (d.type == ParamType::kInteger && (d.int_min != std::numeric_limits<std::int64_t>::min() ||
                                            d.int_max != std::numeric_limits<std::int64_t>::max()));
}

std::string range_text(const ParamDecl& d) {
  if (d.type == ParamType::kNumber && has_range(d)) {
    std::string out = "[" + number_text(d.min) + ", " + number_text(d.max) + (d.max_exclusive ? ")" : "]");
    if (!d.min_of.empty())
      out += ", at least " + (d.min_factor == 1 ? "" : number_text(d.min_factor) + " x ") + d.min_of;
    return out;
  }
  if (d.type == ParamType::kInteger && has_range(d))
    return "[" + std::to_string(d.int_min) + ", " + std::to_string(d.int_max) + "]";
  if (d.type == ParamType::kList && d.min_items > 0) return "at least " + std::to_string(d.min_items) + " entries";
  return "";
}

std::string type_text(const ParamDecl& d) {
  if (d.type == ParamType::kEnum) return "enum: " + joined(d.choices, " | ");
  if (d.type == ParamType::kList) return "list of maps";
  return to_string(d.type);
}

std::string default_text(const ParamDecl& d) {
  if (d.type == ParamType::kMap && d.required) return "required";
  if (d.required && !d.default_yaml.empty()) return "required (its map absent: " + d.default_yaml + ")";
  if (d.required) return "required";
  if (!d.default_yaml.empty()) return d.default_yaml;
  return "absent: " + (d.absent_means.empty() ? std::string("none") : d.absent_means);
}

std::string meaning_text(const ParamDecl& d) {
  std::string out = d.meaning;
  if (!d.applies_when.empty()) out += " (when " + conditions_text(d) + ")";
  return out;
}

// Markdown table cells: a | inside would split the cell.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

void table_rows(std::ostringstream& out, const ParamTable& table, const std::string& parent) {
  for (const ParamDecl* d : table.children(parent)) {
    out << "| `" << d->key << "` | " << cell(type_text(*d)) << " | " << cell(default_text(*d)) << " | "
        << cell(range_text(*d)) << " | " << cell(d->unit) << " | " << cell(meaning_text(*d)) << " |\n";
    table_rows(out, table, d->key);
  }
}

nlohmann::ordered_json schema_of(const ParamTable& table, const ParamDecl* d, const std::string& key);

// A map: its declared children as properties, nothing else allowed.
nlohmann::ordered_json object_schema(const ParamTable& table, const std::string& key) {
  nlohmann::ordered_json o;
  o["type"] = "object";
  nlohmann::ordered_json properties = nlohmann::ordered_json::object();
  nlohmann::ordered_json required = nlohmann::ordered_json::array();
  for (const ParamDecl* child : table.children(key)) {
    const auto dot = child->key.find_last_of('.');
    const std::string name = dot == std::string::npos ? child->key : child->key.substr(dot + 1);
    properties[name] = schema_of(table, child, child->key);
    // A key that applies under a condition only is not required by the schema (the loader says
    // when it is missing); an unconditional required key is.
    if (child->required && child->applies_when.empty()) required.push_back(name);
  }
  o["properties"] = properties;
  if (!required.empty()) o["required"] = required;
  o["additionalProperties"] = false;
  return o;
}

nlohmann::ordered_json schema_of(const ParamTable& table, const ParamDecl* d, const std::string& key) {
  nlohmann::ordered_json s;
  switch (d->type) {
    case ParamType::kMap:
      s = object_schema(table, key);
      break;
    case ParamType::kList:
      s["type"] = "array";
      s["items"] = object_schema(table, key);  // the entries' keys are declared as key[].child
      if (d->min_items > 0) s["minItems"] = d->min_items;
      break;
    case ParamType::kNumber:
      s["type"] = "number";
      if (std::isfinite(d->min)) s["minimum"] = d->min;
      if (std::isfinite(d->max)) s[d->max_exclusive ? "exclusiveMaximum" : "maximum"] = d->max;
      break;
    case ParamType::kInteger:
      s["type"] = "integer";
      if (d->int_min != std::numeric_limits<std::int64_t>::min()) s["minimum"] = d->int_min;
      if (d->int_max != std::numeric_limits<std::int64_t>::max()) s["maximum"] = d->int_max;
      break;
    case ParamType::kBool:
      s["type"] = "boolean";
      break;
    case ParamType::kText:
      s["type"] = "string";
      break;
    case ParamType::kPath:
      s["type"] = "string";
      s["minLength"] = 1;
      break;
    case ParamType::kEnum:
      s["enum"] = d->choices;
      break;
  }
  std::string description = (d->unit.empty() ? "" : "[" + d->unit + "] ") + meaning_text(*d);
  if (!d->min_of.empty()) description += "; " + range_text(*d);
  if (!d->required && d->default_yaml.empty() && !d->absent_means.empty())
    description += " (absent: " + d->absent_means + ")";
  nlohmann::ordered_json out;
  out["description"] = description;
  if (!d->required && !d->default_yaml.empty()) {
    // The default as the type it has in the file.
    if (d->type == ParamType::kNumber) out["default"] = default_number(*d);
    else if (d->type == ParamType::kInteger) out["default"] = default_integer(*d);
    else if (d->type == ParamType::kBool) out["default"] = default_boolean(*d);
    else out["default"] = d->default_yaml;
  }
  out.update(s);
  return out;
}

}  // namespace

std::string markdown(const ParamTable& table) {
  std::ostringstream out;
  out << "# Mission file parameters\n\n"
         "<!-- Generated by `auv_params --markdown` from the declarations in common/src/params/; do not edit.\n"
         "     Regenerate: build/services/params/auv_params --markdown > docs/parameters.md -->\n\n"
         "Every key of a mission file (`config/missions/*.yaml`), as the loader checks it. A key under a\n"
         "map is written `map.key`; the entries of a list `list[].key`. *required* keys must be present (a key\n"
         "with a condition: when the condition holds); any other key, or a key whose condition does not hold,\n"
         "is an error naming the file, the key and the reason. Angles are in degrees in the file (`_deg`),\n"
         "radians inside the programs. Relative paths are relative to the mission file. An annotated example:\n"
         "`auv_params --example` (every program's `--example`); editors can check a mission with\n"
         "`config/mission.schema.json` (JSON Schema draft-07).\n";
  for (const ParamDecl* top : table.children("")) {
    out << "\n## " << (top->section_title.empty() ? top->key : top->section_title) << "\n\n"
        << top->meaning << ".\n\n"
        << "| key | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
    if (top->type == ParamType::kMap) {
      table_rows(out, table, top->key);
    } else {
      out << "| `" << top->key << "` | " << cell(type_text(*top)) << " | " << cell(default_text(*top)) << " | "
          << cell(range_text(*top)) << " | " << cell(top->unit) << " | " << cell(meaning_text(*top)) << " |\n";
    }
  }
  return out.str();
}

nlohmann::ordered_json json_schema(const ParamTable& table) {
  nlohmann::ordered_json root;
  root["$schema"] = "http://json-schema.org/draft-07/schema#";
  root["title"] = "AUV mission file";
  root["description"] =
      "A mission file of config/missions/. Generated by auv_params --schema from the declarations in "
      "common/src/params/; do not edit. The reference: docs/parameters.md.";
  const nlohmann::ordered_json body = object_schema(table, "");
  for (auto it = body.begin(); it != body.end(); ++it) root[it.key()] = it.value();
  return root;
}

std::string json_schema_text(const ParamTable& table) { return json_schema(table).dump(2) + "\n"; }

}  // namespace auv::params
