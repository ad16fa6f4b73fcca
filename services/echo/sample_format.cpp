#include "sample_format.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace auv::echo {

std::string text_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string text_string(const std::string& s) { return dump_json(Json(s)); }

namespace {

struct Builder {
  std::vector<Field> out;
  Builder& real(const char* name, double v) {
    out.push_back({name, Json(v), text_number(v)});
    return *this;
  }
  template <typename Int>
  Builder& integer(const char* name, Int v) {
    out.push_back({name, Json(v), std::to_string(v)});
    return *this;
  }
  Builder& boolean(const char* name, bool v) {
    out.push_back({name, Json(v), v ? "true" : "false"});
    return *this;
  }
  Builder& text(const char* name, const std::string& v) {
    out.push_back({name, Json(v), text_string(v)});
    return *this;
  }
};

template <typename Msg>
Builder header(const Msg& m) {
  Builder b;
  b.integer("vehicle_id", m.vehicle_id()).integer("seq", m.seq()).real("stamp", m.stamp());
  return b;
}

}  // namespace

std::vector<Field> fields(const msg::VehicleState& m) {
  return header(m)
      .real("x", m.x())
      .real("y", m.y())
      .real("psi", m.psi())
      .real("u", m.u())
      .real("v", m.v())
      .real("r", m.r())
      .real("p", m.p())
      .real("phi", m.phi())
      .real("rudder", m.rudder())
      .integer("status", m.status())
      .integer("applied_seq", m.applied_seq())
      .integer("applied_writer", m.applied_writer())
      .out;
}

std::vector<Field> fields(const msg::TargetContact& m) {
  return header(m)
      .real("x", m.x())
      .real("y", m.y())
      .boolean("valid", m.valid())
      .real("range", m.range())
      .real("bearing", m.bearing())
      .out;
}

std::vector<Field> fields(const msg::HeadingReference& m) {
  return header(m)
      .real("psi_ref", m.psi_ref())
      .integer("mode", m.mode())
      .real("los_angle", m.los_angle())
      .integer("waypoint_index", m.waypoint_index())
      .integer("waypoints_reached", m.waypoints_reached())
      .real("cross_track_error", m.cross_track_error())
      .boolean("mission_complete", m.mission_complete())
      .integer("psi_ref_preview_ticks", static_cast<long long>(m.psi_ref_preview().size()))
      .out;
}

std::vector<Field> fields(const msg::RudderCommand& m) {
  return header(m)
      .real("delta", m.delta())
      .integer("solver", m.solver())
      .real("cost", m.cost())
      .real("optimal_cost", m.optimal_cost())
      .real("solve_time_us", m.solve_time_us())
      .boolean("failsafe", m.failsafe())
      .out;
}

std::vector<Field> fields(const msg::MissionEvent& m) {
  return header(m)
      .text("source", m.source().to_string())
      .integer("severity", m.severity())
      .text("code", m.code().to_string())
      .text("text", m.text().to_string())
      .out;
}

std::vector<Field> fields(const msg::ProcessCounters& m) {
  Builder b;
  b.integer("vehicle_id", m.vehicle_id())
      .text("source", m.source().to_string())
      .integer("seq", m.seq())
      .real("stamp", m.stamp())
      .boolean("final_figures", m.final_figures());
  Json json = Json::array();
  std::string text = "{";
  for (std::size_t i = 0; i < m.counters().size(); ++i) {
    const msg::Counter& c = m.counters()[i];
    json.push_back({{"name", c.name().to_string()}, {"value", c.value()}});
    text += (i == 0 ? "" : ", ") + c.name().to_string() + "=" + std::to_string(c.value());
  }
  b.out.push_back({"counters", json, text + "}"});
  return b.out;
}

std::string to_text(const std::string& topic, const std::vector<Field>& fields) {
  std::string line = topic;
  for (const Field& f : fields) line += " " + f.name + "=" + f.text;
  return line;
}

std::string to_json(const std::string& topic, const std::string& type, const std::vector<Field>& fields) {
  Json obj = {{"topic", topic}, {"type", type}};
  for (const Field& f : fields) obj[f.name] = f.json;
  return dump_json(obj);
}

}  // namespace auv::echo
