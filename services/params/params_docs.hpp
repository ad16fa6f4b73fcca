// The reference documents written from the mission file's parameter declarations: the Markdown
// tables of docs/parameters.md and the JSON Schema of config/mission.schema.json. No I/O.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "auv/common/params.hpp"

namespace auv::params {

// One table per top-level section (key, type, default, range, unit, meaning).
std::string markdown(const ParamTable& table);

// A JSON Schema (draft-07) of the mission file: every map closed (additionalProperties: false),
// enums, bounds, descriptions, required keys. Conditions between keys (a key that applies to one
// guidance law only) are in the descriptions; the loader enforces them.
nlohmann::ordered_json json_schema(const ParamTable& table);

// The schema as written to config/mission.schema.json (two-space indent, final newline).
std::string json_schema_text(const ParamTable& table);

}  // namespace auv::params
