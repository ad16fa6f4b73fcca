#include "fleet_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "auv/common/json.hpp"
#include "sample_format.hpp"

namespace auv::monitor {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr std::size_t kCostRatios = 100;
constexpr std::size_t kEvents = 8;

// A number of the snapshot: exact; NaN and infinities are written null.
Json number(double v) { return Json(v); }
Json degrees(double rad) { return number(rad * kDeg); }

// Map coordinates: centimetres are plenty for a page, and keep the snapshot small (the double
// nearest v rounded to 2 decimals, which is written with at most 2 decimals).
Json coordinate(double v) {
  if (!std::isfinite(v)) return Json(nullptr);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return Json(std::strtod(buf, nullptr));
}

Json points_json(const std::vector<std::pair<double, double>>& pts) {
  Json a = Json::array();
  for (const auto& [x, y] : pts) a.push_back(Json::array({coordinate(x), coordinate(y)}));
  return a;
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
      {msg::STATUS_FAILSAFE_RUDDER, "failsafe_rudder"},
      {msg::STATUS_RUDDER_SATURATED, "rudder_saturated"},
      {msg::STATUS_RUDDER_RATE_LIMITED, "rudder_rate_limited"},
      {msg::STATUS_HARDWARE, "hardware"},
      {msg::STATUS_LINK_LOST, "link_lost"},
      {msg::STATUS_IMPLAUSIBLE, "implausible"}};
  std::vector<std::string> out;
  for (const auto& [bit, name] : kBits)
    if (status & bit) out.push_back(name);
  return out;
}

const char* mode_name(std::uint32_t mode) {
  switch (mode) {
    case msg::MODE_PURSUIT:
      return "pursuit";
    case msg::MODE_PURSUIT_BIASED:
      return "pursuit_biased";
    case msg::MODE_WAYPOINT:
      return "waypoint";
    case msg::MODE_HOLD:
      return "hold";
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
  Json vehicles = Json::array();
  for (const auto& [id, v] : vehicles_) {
    const double limit =
        v.overlay && v.overlay->rudder_limit_rad > 0 ? v.overlay->rudder_limit_rad : params_.default_rudder_limit_rad;
    Json o;
    o["id"] = id;
    o["silent"] = silent(v, now_s);
    o["age_s"] = v.state ? number(now_s - v.last_state_s) : Json(nullptr);
    o["tick_rate_hz"] = number(tick_rate_hz(v));
    o["rudder_limit_deg"] = degrees(limit);
    o["restarts"] = v.restarts;
    if (v.state) {
      const auto& s = *v.state;
      o["seq"] = s.seq();
      o["stamp"] = number(s.stamp());
      o["x"] = number(s.x());
      o["y"] = number(s.y());
      o["psi_deg"] = degrees(s.psi());
      o["u"] = number(s.u());
      o["rudder_deg"] = degrees(s.rudder());
      o["status"] = s.status();
      o["flags"] = status_flags(s.status());
    } else {
      o["seq"] = nullptr;
    }
    if (v.ref) {
      const auto& r = *v.ref;
      o["ref_seq"] = r.seq();
      o["psi_ref_deg"] = degrees(r.psi_ref());
      o["mode"] = mode_name(r.mode());
      o["cross_track_m"] = number(r.cross_track_error());
      o["waypoint_index"] = r.waypoint_index();
      o["waypoints_reached"] = r.waypoints_reached();
      o["mission_complete"] = r.mission_complete();
      if (v.state) o["heading_error_deg"] = degrees(wrap(r.psi_ref() - v.state->psi()));
    }
    if (v.rudder) {
      const auto& c = *v.rudder;
      const auto ratio = cost_ratio(c);
      o["rudder_seq"] = c.seq();
      o["delta_deg"] = degrees(c.delta());
      o["solver"] = c.solver() == msg::SOLVER_QP ? "qp" : "ga";
      o["command_failsafe"] = c.failsafe();
      o["solve_time_us"] = number(c.solve_time_us());
      o["cost_ratio"] = ratio ? number(*ratio) : Json(nullptr);
      o["cost_ratio_p50"] = number(median({v.cost_ratios.begin(), v.cost_ratios.end()}));
    }
    o["track"] = points_json(v.track.points());
    o["cable"] = points_json(v.cable.points());
    if (v.target && v.target->valid())
      o["target"] = Json::array({coordinate(v.target->x()), coordinate(v.target->y())});
    if (v.overlay) {
      o["mission"] = v.overlay->mission;
      o["waypoints"] = points_json(v.overlay->waypoints);
      o["acceptance_m"] = number(v.overlay->acceptance_radius_m);
    }
    Json seq = Json::array(), psi = Json::array(), psi_ref = Json::array(), rud = Json::array(), delta = Json::array();
    for (const auto& h : v.history) {
      seq.push_back(h.seq);
      psi.push_back(degrees(h.psi));
      psi_ref.push_back(degrees(h.psi_ref));
      rud.push_back(degrees(h.rudder));
      delta.push_back(degrees(h.delta));
    }
    o["history"] = {{"seq", std::move(seq)},
                    {"psi_deg", std::move(psi)},
                    {"psi_ref_deg", std::move(psi_ref)},
                    {"rudder_deg", std::move(rud)},
                    {"delta_deg", std::move(delta)}};
    Json events = Json::array();
    for (const auto& e : v.events)
      events.push_back({{"seq", e.seq()},
                        {"source", e.source().to_string()},
                        {"severity", e.severity() == msg::EVENT_ABORT ? "abort" : "warning"},
                        {"code", e.code().to_string()},
                        {"text", e.text().to_string()}});
    o["events"] = std::move(events);
    vehicles.push_back(std::move(o));
  }
  Json out;
  out["now_s"] = number(now_s);
  out["silence_s"] = number(params_.silence_s);
  out["vehicles"] = std::move(vehicles);
  return dump_json(out);
}

}  // namespace auv::monitor
