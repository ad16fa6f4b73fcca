#include "replay_compare.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

#include "auv/common/angles.hpp"
#include "recorded_flight.hpp"

namespace auv::replay {

bool same_bits(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

namespace {

struct FieldSpec {
  const char* name;
  bool angle;
  std::function<double(const recorder::TickRecord&)> get;
};

// Every field of auv/heading_ref and auv/rudder in log.csv, in its column order, and its missing bits.
const std::vector<FieldSpec>& specs() {
  using T = recorder::TickRecord;
  static const std::vector<FieldSpec> s = {
      {"psi_ref_rad", true, [](const T& t) { return t.ref.psi_ref(); }},
      {"mode", false, [](const T& t) { return static_cast<double>(t.ref.mode()); }},
      {"los_angle_rad", true, [](const T& t) { return t.ref.los_angle(); }},
      {"waypoint_index", false, [](const T& t) { return static_cast<double>(t.ref.waypoint_index()); }},
      {"waypoints_reached", false, [](const T& t) { return static_cast<double>(t.ref.waypoints_reached()); }},
      {"cross_track_error_m", false, [](const T& t) { return t.ref.cross_track_error(); }},
      {"mission_complete", false, [](const T& t) { return t.ref.mission_complete() ? 1.0 : 0.0; }},
      {"delta_cmd_rad", true, [](const T& t) { return t.rudder.delta(); }},
      {"solver", false, [](const T& t) { return static_cast<double>(t.rudder.solver()); }},
      {"cost", false, [](const T& t) { return t.rudder.cost(); }},
      {"optimal_cost", false, [](const T& t) { return t.rudder.optimal_cost(); }},
      {"failsafe", false, [](const T& t) { return t.rudder.failsafe() ? 1.0 : 0.0; }},
      {"missing", false, [](const T& t) { return static_cast<double>(t.missing); }},
  };
  return s;
}

double difference(double live, double recorded, bool angle) {
  if (std::isnan(live) || std::isnan(recorded)) return std::numeric_limits<double>::infinity();
  const double d = live - recorded;
  return std::abs(angle && std::isfinite(d) ? wrap_pi(d) : d);
}

}  // namespace

Comparison::Comparison() {
  for (const FieldSpec& spec : specs()) {
    FieldDifference f;
    f.name = spec.name;
    fields_.push_back(f);
  }
}

void Comparison::add(const recorder::TickRecord& recorded, const recorder::TickRecord& live) {
  const std::uint64_t seq = recorded.state.seq();
  ++compared_;
  for (std::size_t i = 0; i < specs().size(); ++i) {
    const FieldSpec& spec = specs()[i];
    const double a = spec.get(live), b = spec.get(recorded);
    if (same_bits(a, b)) continue;
    FieldDifference& f = fields_[i];
    ++f.ticks_differing;
    if (!f.first_tick) f.first_tick = seq;
    const double d = difference(a, b, spec.angle);
    // The first tick with the largest difference (a NaN on one side is the largest of all).
    if (f.ticks_differing == 1 || d > f.max_abs) {
      f.max_abs = d;
      f.max_tick = seq;
      f.recorded_at_max = field_text(b);
      f.live_at_max = field_text(a);
    }
    if (!first_tick_ || *first_tick_ == seq) {
      first_tick_ = seq;
      first_fields_.push_back(spec.name);
    }
  }
}

void Comparison::finish(std::uint64_t replayed, std::uint64_t recorded) {
  replayed_ = replayed;
  recorded_ = recorded;
  finished_ = true;
}

std::string Comparison::report() const {
  if (identical()) return "identical (" + std::to_string(compared_) + " ticks)";
  std::string o;
  if (first_tick_) {
    o += "different: the first divergent tick is " + std::to_string(*first_tick_) + " (";
    for (std::size_t i = 0; i < first_fields_.size(); ++i) o += (i ? ", " : "") + first_fields_[i];
    o += "); " + std::to_string(compared_) + " ticks compared\n";
    o += "largest difference per field (|live - recorded|, angles wrapped; at tick: recorded -> live):\n";
    for (const FieldDifference& f : fields_) {
      if (!f.ticks_differing) continue;
      char line[400];
      std::snprintf(line, sizeof line, "  %-20s %6llu ticks differ, from tick %llu; max %.6g at tick %llu: %s -> %s\n",
                    f.name.c_str(), static_cast<unsigned long long>(f.ticks_differing),
                    static_cast<unsigned long long>(*f.first_tick), f.max_abs,
                    static_cast<unsigned long long>(f.max_tick), f.recorded_at_max.c_str(), f.live_at_max.c_str());
      o += line;
    }
  } else {
    o += "different: the " + std::to_string(compared_) + " ticks compared are identical, but\n";
  }
  if (finished_ && replayed_ != recorded_)
    o += "  the replay covered " + std::to_string(replayed_) + " of the " + std::to_string(recorded_) +
         " recorded ticks\n";
  if (!o.empty() && o.back() == '\n') o.pop_back();
  return o;
}

}  // namespace auv::replay
