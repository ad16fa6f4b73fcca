// The JSON every program writes (metrics.json, auv_echo --json, the monitor's /api/state,
// auv_loop_analysis --json), built with nlohmann::ordered_json: keys stay in the order they are
// set, so the files diff well.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace auv {

using Json = nlohmann::ordered_json;

// j as text: on one line (indent < 0) or indented by indent spaces. Numbers are written exactly
// (the shortest text that reads back as the same double); NaN and infinities as null; a string
// that is not valid UTF-8 (a mission name from a file) gets U+FFFD for each bad byte, so the
// output is always valid JSON.
inline std::string dump_json(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace auv
