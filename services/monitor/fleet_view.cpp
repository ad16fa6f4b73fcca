#include "fleet_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sample_format.hpp"

namespace auv::monitor {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr std::size_t kCostRatios = 100;
constexpr std::size_t kEvents = 8;

using echo::json_number;
using echo::json_string;

std::string degrees(double rad) { return json_number(rad * kDeg); }

// Map coordinates: centimetres are plenty for a page, and keep the snapshot small.
std::string coordinate(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string points_json(const std::vector<std::pair<double, double>>& pts) {
  std::string s = "[";
  for (std::size_t i = 0; i < pts.size(); ++i)
    s += (i ? ",[" : "[") + coordinate(pts[i].first) + "," + coordinate(pts[i].second) + "]";
  return s + "]";
}

double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void ThinnedTrack::add(double x, double y) {
  if (skipped_ + 1 < stride_) {
    ++skipped_;
    return;
  }
  skipped_ = 0;
  points_.emplace_back(x, y);
  if (points_.size() >= max_) {
    std::vector<std::pair<double, double>> kept;
    kept.reserve(max_ / 2 + 1);
    for (std::size_t i = 0; i < points_.size(); i += 2) kept.push_back(points_[i]);
    points_.swap(kept);
    stride_ *= 2;
  }
}

void ThinnedTrack::clear() {
  points_.clear();
  stride_ = 1;
  skipped_ = 0;
}

std::vector<std::string> status_flags(std::uint32_t status) {
  static const std::pair<std::uint32_t, const char*> kBits[] = {
      {msg::STATUS_FAILSAFE_RUDDER, "failsafe_rudder"}, {msg::STATUS_RUDDER_SATURATED, "rudder_saturated"},
      {msg::STATUS_RUDDER_RATE_LIMITED, "rudder_rate_limited"}, {msg::STATUS_HARDWARE, "hardware"},
      {msg::STATUS_LINK_LOST, "link_lost"}, {msg::STATUS_IMPLAUSIBLE, "implausible"}};
  std::vector<std::string> out;
  for (const auto& [bit, name] : kBits)
    if (status & bit) out.push_back(name);
  return out;
}

const char* mode_name(std::uint32_t mode) {
  switch (mode) {
    case msg::MODE_PURSUIT: return "pursuit";
    case msg::MODE_PURSUIT_BIASED: return "pursuit_biased";
    case msg::MODE_WAYPOINT: return "waypoint";
    case msg::MODE_HOLD: return "hold";
  }
  return "unknown";
}

std::optional<double> cost_ratio(const msg::RudderCommand& m) {
  if (!std::isfinite(m.cost()) || !std::isfinite(m.optimal_cost()) || m.optimal_cost() <= 0) return std::nullopt;
  return m.cost() / m.optimal_cost();
}

VehicleView& FleetView::at(std::uint32_t id) {
  auto it = vehicles_.find(id);
  if (it == vehicles_.end()) {
    it = vehicles_.emplace(id, VehicleView(params_)).first;
    it->second.id = id;
  }
  return it->second;
}

const VehicleView* FleetView::vehicle(std::uint32_t id) const {
  const auto it = vehicles_.find(id);
  return it == vehicles_.end() ? nullptr : &it->second;
}

void FleetView::set_overlay(std::uint32_t vehicle, MissionOverlay overlay) {
  at(vehicle).overlay = std::move(overlay);
  ++version_;
}

void FleetView::on_state(const msg::VehicleState& m, double now_s) {
  VehicleView& v = at(m.vehicle_id());
  if (v.state && m.seq() < v.state->seq()) {  // a new flight of this vehicle: start its drawing again
    v.track.clear();
    v.cable.clear();
    v.history.clear();
    v.arrivals.clear();
    v.cost_ratios.clear();
    v.ref.reset();
    v.rudder.reset();
    ++v.restarts;
  }
  if (v.state && m.seq() == v.state->seq()) {  // a repeat (a late joiner's history): nothing new
    v.last_state_s = now_s;
    return;
  }
  v.state = m;
  v.last_state_s = now_s;
  v.track.add(m.x(), m.y());
  v.arrivals.emplace_back(m.seq(), now_s);
  while (v.arrivals.size() > 2 && now_s - v.arrivals.front().second > params_.rate_window_s) v.arrivals.pop_front();
  v.history.push_back({m.seq(), m.psi(), kNaN, m.rudder(), kNaN});
  while (v.history.size() > params_.history_ticks) v.history.pop_front();
  ++version_;
}

void FleetView::on_target(const msg::TargetContact& m, double) {
  VehicleView& v = at(m.vehicle_id());
  v.target = m;
  if (m.valid()) v.cable.add(m.x(), m.y());
  ++version_;
}

void FleetView::on_ref(const msg::HeadingReference& m, double) {
  VehicleView& v = at(m.vehicle_id());
  v.ref = m;
  for (auto it = v.history.rbegin(); it != v.history.rend(); ++it)
    if (it->seq == m.seq()) {
      it->psi_ref = m.psi_ref();
      break;
    }
  ++version_;
}

void FleetView::on_rudder(const msg::RudderCommand& m, double) {
  VehicleView& v = at(m.vehicle_id());
  v.rudder = m;
  if (const auto ratio = cost_ratio(m)) {
    v.cost_ratios.push_back(*ratio);
    while (v.cost_ratios.size() > kCostRatios) v.cost_ratios.pop_front();
  }
  for (auto it = v.history.rbegin(); it != v.history.rend(); ++it)
    if (it->seq == m.seq()) {
      it->delta = m.delta();
      break;
    }
  ++version_;
}

void FleetView::on_event(const msg::MissionEvent& m, double) {
  VehicleView& v = at(m.vehicle_id());
  v.events.push_back(m);
  while (v.events.size() > kEvents) v.events.pop_front();
  ++version_;
}

double FleetView::tick_rate_hz(const VehicleView& v) const {
  if (v.arrivals.size() < 2) return 0;
  const double dt = v.arrivals.back().second - v.arrivals.front().second;
  if (dt <= 0) return 0;
  return static_cast<double>(v.arrivals.back().first - v.arrivals.front().first) / dt;
}

std::string FleetView::snapshot_json(double now_s) const {
  std::string out = "{\"now_s\":" + json_number(now_s) + ",\"silence_s\":" + json_number(params_.silence_s) +
                    ",\"vehicles\":[";
  bool first = true;
  for (const auto& [id, v] : vehicles_) {
    out += first ? "{" : ",{";
    first = false;
    const double limit = v.overlay && v.overlay->rudder_limit_rad > 0 ? v.overlay->rudder_limit_rad
                                                                        : params_.default_rudder_limit_rad;
    out += "\"id\":" + std::to_string(id);
    out += ",\"silent\":" + std::string(silent(v, now_s) ? "true" : "false");
    out += ",\"age_s\":" + (v.state ? json_number(now_s - v.last_state_s) : std::string("null"));
    out += ",\"tick_rate_hz\":" + json_number(tick_rate_hz(v));
    out += ",\"rudder_limit_deg\":" + degrees(limit);
    out += ",\"restarts\":" + std::to_string(v.restarts);
    if (v.state) {
      const auto& s = *v.state;
      out += ",\"seq\":" + std::to_string(s.seq()) + ",\"stamp\":" + json_number(s.stamp()) +
             ",\"x\":" + json_number(s.x()) + ",\"y\":" + json_number(s.y()) + ",\"psi_deg\":" + degrees(s.psi()) +
             ",\"u\":" + json_number(s.u()) + ",\"rudder_deg\":" + degrees(s.rudder()) +
             ",\"status\":" + std::to_string(s.status()) + ",\"flags\":[";
      const auto flags = status_flags(s.status());
      for (std::size_t i = 0; i < flags.size(); ++i) out += (i ? "," : "") + json_string(flags[i]);
      out += "]";
    } else {
      out += ",\"seq\":null";
    }
    if (v.ref) {
      const auto& r = *v.ref;
      out += ",\"ref_seq\":" + std::to_string(r.seq()) + ",\"psi_ref_deg\":" + degrees(r.psi_ref()) +
             ",\"mode\":" + json_string(mode_name(r.mode())) + ",\"cross_track_m\":" + json_number(r.cross_track_error()) +
             ",\"waypoint_index\":" + std::to_string(r.waypoint_index()) +
             ",\"waypoints_reached\":" + std::to_string(r.waypoints_reached()) +
             ",\"mission_complete\":" + (r.mission_complete() ? "true" : "false");
      if (v.state) out += ",\"heading_error_deg\":" + degrees(wrap(r.psi_ref() - v.state->psi()));
    }
    if (v.rudder) {
      const auto& c = *v.rudder;
      const auto ratio = cost_ratio(c);
      out += ",\"rudder_seq\":" + std::to_string(c.seq()) + ",\"delta_deg\":" + degrees(c.delta()) +
             ",\"solver\":" + json_string(c.solver() == msg::SOLVER_QP ? "qp" : "ga") +
             ",\"command_failsafe\":" + (c.failsafe() ? "true" : "false") +
             ",\"solve_time_us\":" + json_number(c.solve_time_us()) +
             ",\"cost_ratio\":" + (ratio ? json_number(*ratio) : std::string("null")) +
             ",\"cost_ratio_p50\":" + json_number(median({v.cost_ratios.begin(), v.cost_ratios.end()}));
    }
    out += ",\"track\":" + points_json(v.track.points());
    out += ",\"cable\":" + points_json(v.cable.points());
    if (v.target && v.target->valid()) out += ",\"target\":[" + coordinate(v.target->x()) + "," + coordinate(v.target->y()) + "]";
    if (v.overlay) {
      out += ",\"mission\":" + json_string(v.overlay->mission) + ",\"waypoints\":" + points_json(v.overlay->waypoints) +
             ",\"acceptance_m\":" + json_number(v.overlay->acceptance_radius_m);
    }
    std::string seq = "[", psi = "[", psi_ref = "[", rud = "[", delta = "[";
    for (std::size_t i = 0; i < v.history.size(); ++i) {
      const auto& h = v.history[i];
      const std::string sep = i ? "," : "";
      seq += sep + std::to_string(h.seq);
      psi += sep + degrees(h.psi);
      psi_ref += sep + degrees(h.psi_ref);
      rud += sep + degrees(h.rudder);
      delta += sep + degrees(h.delta);
    }
    out += ",\"history\":{\"seq\":" + seq + "],\"psi_deg\":" + psi + "],\"psi_ref_deg\":" + psi_ref +
           "],\"rudder_deg\":" + rud + "],\"delta_deg\":" + delta + "]}";
    out += ",\"events\":[";
    for (std::size_t i = 0; i < v.events.size(); ++i) {
      const auto& e = v.events[i];
      out += std::string(i ? "," : "") + "{\"seq\":" + std::to_string(e.seq()) + ",\"source\":" +
             json_string(e.source().to_string()) + ",\"severity\":" +
             json_string(e.severity() == msg::EVENT_ABORT ? "abort" : "warning") + ",\"code\":" +
             json_string(e.code().to_string()) + ",\"text\":" + json_string(e.text().to_string()) + "}";
    }
    out += "]}";
  }
  return out + "]}";
}

}  // namespace auv::monitor
