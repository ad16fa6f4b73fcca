// Samples of the six topics as text (one line, for a person) and as JSON (one object a line, for a
// program): every field, by its IDL name. No DDS here: unit-tested on the plain message structs.
#pragma once

#include <string>
#include <vector>

#include "auv/common/json.hpp"
#include "auv_msgs/auv_msgs.h"

namespace auv::echo {

// One field of a sample: its IDL name, as a JSON value and as text.
struct Field {
  std::string name;
  Json json;         // its JSON value: doubles written exactly (shortest round trip), NaN/inf null
  std::string text;  // for a person: doubles with 10 significant digits, nan/inf as such
};

std::vector<Field> fields(const msg::VehicleState& m);
std::vector<Field> fields(const msg::TargetContact& m);
std::vector<Field> fields(const msg::HeadingReference& m);
std::vector<Field> fields(const msg::RudderCommand& m);
std::vector<Field> fields(const msg::MissionEvent& m);
std::vector<Field> fields(const msg::ProcessCounters& m);

// "auv/state vehicle_id=1 seq=12 stamp=6 x=..." (strings quoted).
std::string to_text(const std::string& topic, const std::vector<Field>& fields);
// {"topic":"auv/state","type":"auv::msg::VehicleState","vehicle_id":1,"seq":12,...}
std::string to_json(const std::string& topic, const std::string& type, const std::vector<Field>& fields);

std::string text_number(double v);              // %.10g
std::string text_string(const std::string& s);  // quoted and escaped as a JSON string

}  // namespace auv::echo
