#include "mission_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "auv/common/angles.hpp"
#include "auv/common/json.hpp"
#include "auv/common/runtime.hpp"

namespace auv::recorder {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = p / 100.0 * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

namespace {
template <typename Msg>
Msg stamped_like(const msg::VehicleState& s) {
  Msg m;
  m.vehicle_id(s.vehicle_id());
  m.seq(s.seq());
  m.stamp(s.stamp());
  return m;
}
}  // namespace

msg::TargetContact missing_contact(const msg::VehicleState& s) {
  auto c = stamped_like<msg::TargetContact>(s);
  const double nan = std::nan("");
  c.x(nan);
  c.y(nan);
  c.range(nan);
  c.bearing(nan);
  c.valid(false);
  return c;
}

msg::HeadingReference missing_ref(const msg::VehicleState& s) {
  auto r = stamped_like<msg::HeadingReference>(s);
  const double nan = std::nan("");
  r.psi_ref(nan);
  r.mode(msg::MODE_HOLD);
  r.los_angle(nan);
  r.waypoint_index(-1);
  r.cross_track_error(nan);
  return r;
}

msg::RudderCommand missing_rudder(const msg::VehicleState& s) {
  auto u = stamped_like<msg::RudderCommand>(s);
  const double nan = std::nan("");
  u.delta(nan);
  u.cost(nan);
  u.optimal_cost(nan);
  u.solve_time_us(nan);
  u.failsafe(true);
  return u;
}

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kGoalReached:
      return "goal_reached";
    case Outcome::kTickLimit:
      return "tick_limit";
    case Outcome::kAborted:
      return "aborted";
    case Outcome::kGoalMissed:
      return "goal_missed";
    default:
      return "in_progress";
  }
}

int exit_code(Outcome o) {
  switch (o) {
    case Outcome::kGoalReached:
      return kExitOk;
    case Outcome::kTickLimit:
    case Outcome::kGoalMissed:
      return kExitTickLimit;
    default:
      return kExitAborted;
  }
}

namespace {
OscillationParams oscillation(double swing_rad, const GoalParams& g) {
  OscillationParams p;
  p.min_swing = rad2deg(swing_rad);
  p.min_periods = g.limit_cycle_periods;
  p.max_period_s = g.limit_cycle_max_period_s;
  return p;
}
}  // namespace

Metrics::Metrics(const MissionConfig& mission)
    : mission_(mission),
      window_ticks_(static_cast<std::size_t>(std::ceil(mission.goal.hold_s / mission.sample_period_s - 1e-9))),
      rudder_osc_(oscillation(mission.goal.limit_cycle_rudder_swing_rad, mission.goal)),
      heading_osc_(oscillation(mission.goal.limit_cycle_heading_swing_rad, mission.goal)) {}

void Metrics::watch_hold(const TickRecord& t) {
  const double tolerance = mission_.goal.offset_tolerance_m;
  const double moved = have_hold_position_ ? std::hypot(t.state.x() - hold_x_, t.state.y() - hold_y_) : INFINITY;
  bool held;
  if (t.missing & kMissingRef) {
    // No guidance answer reached the recorder (lost under packet loss): the tick says nothing about
    // the offset. It keeps the hold only when the vehicle could not have left the tolerance: the
    // last known |offset error| plus the distance moved since is still within it.
    hold_bound_m_ += moved;
    held = held_ticks_ > 0 && std::isfinite(hold_bound_m_) && hold_bound_m_ <= tolerance;
    if (held) ++bridged_in_hold_;
  } else {
    hold_bound_m_ = std::abs(t.ref.cross_track_error());
    held = t.ref.mode() == msg::MODE_PURSUIT_BIASED && hold_bound_m_ <= tolerance;
  }
  held_ticks_ = held ? held_ticks_ + 1 : 0;
  if (!held) bridged_in_hold_ = 0;
  have_hold_position_ = std::isfinite(t.state.x()) && std::isfinite(t.state.y());
  hold_x_ = t.state.x();
  hold_y_ = t.state.y();
}

void Metrics::add(const TickRecord& t, const TickTiming& timing) {
  ++ticks_;
  last_stamp_ = t.state.stamp();
  last_seq_ = t.state.seq();
  watch_calm(t);
  watch_hold(t);
  if (t.missing) ++rows_with_missing_;
  if (t.discontinuity) {
    ++discontinuities_;
    if (discontinuity_ticks_.size() < 100) discontinuity_ticks_.push_back(t.state.seq());
  }
  if (t.rudder.failsafe() || (t.state.status() & msg::STATUS_FAILSAFE_RUDDER)) ++failsafe_ticks_;
  if (std::isfinite(t.state.u())) distance_m_ += std::abs(t.state.u()) * mission_.sample_period_s;
  if (t.missing & kMissingRudder) return;  // nothing commanded, nothing to average
  if (!rudder_deg_.empty()) rudder_moves_deg_ += std::abs(rad2deg(t.rudder.delta()) - rudder_deg_.back());
  rudder_deg_.push_back(rad2deg(t.rudder.delta()));
  if (timing.solve_time_us > 0) solve_us_.push_back(timing.solve_time_us);
  if (std::isfinite(t.rudder.optimal_cost()) && t.rudder.optimal_cost() > 1e-12 && std::isfinite(t.rudder.cost()))
    ratio_.push_back(t.rudder.cost() / t.rudder.optimal_cost());
  const auto mode = t.ref.mode();
  if (mode == msg::MODE_WAYPOINT || mode == msg::MODE_PURSUIT_BIASED)
    xte2_.push_back(t.ref.cross_track_error() * t.ref.cross_track_error());
  if (mode == msg::MODE_PURSUIT_BIASED) offset_.push_back(t.ref.cross_track_error());
  const auto& wps = mission_.guidance.waypoints;
  while (waypoints_reached_ < t.ref.waypoints_reached() && waypoints_reached_ < wps.size()) {
    const Waypoint& w = wps[waypoints_reached_];
    accept_distance_m_.push_back(std::hypot(w.x_m - t.state.x(), w.y_m - t.state.y()));
    ++waypoints_reached_;
    last_waypoint_seq_ = t.state.seq();
  }
}

void Metrics::watch_calm(const TickRecord& t) {
  const double nan = std::nan("");
  const double rudder = (t.missing & kMissingRudder) ? nan : rad2deg(t.rudder.delta());
  const double heading = (t.missing & kMissingRef) ? nan : rad2deg(angle_diff(t.state.psi(), t.ref.psi_ref()));
  // Waypoints: the window is the last hold_s on the legs, short of each waypoint's approach (within
  // kApproachRadii acceptance radii), where pursuit's line of sight turns ever faster as the range
  // closes: a manoeuvre, not unrest. The limit-cycle watch below sees every tick.
  constexpr double kApproachRadii = 3.0;
  const auto& wps = mission_.guidance.waypoints;
  const int active = t.ref.waypoint_index();
  const bool approach = mission_.guidance.law == GuidanceLaw::kWaypoints && !(t.missing & kMissingRef) && active >= 0 &&
                        active < static_cast<int>(wps.size()) &&
                        std::hypot(wps[active].x_m - t.state.x(), wps[active].y_m - t.state.y()) <=
                            kApproachRadii * mission_.guidance.acceptance_radius_m;
  if (!approach) window_.push_back({t.state.seq(), rudder, heading});
  while (window_.size() > std::max<std::size_t>(window_ticks_, 1)) window_.pop_front();
  const double time = t.state.stamp();
  if (std::isfinite(rudder)) rudder_osc_.add(time, rudder);
  if (std::isfinite(heading)) heading_osc_.add(time, heading);
  const bool now = rudder_osc_.sustained() || heading_osc_.sustained();
  if (now) {
    // The rudder's, when both swing: it is what wears the actuator and what a person sees first.
    limit_cycle_of_rudder_ = rudder_osc_.sustained();
    const OscillationDetector& d = limit_cycle_of_rudder_ ? rudder_osc_ : heading_osc_;
    limit_cycle_amplitude_deg_ = d.amplitude();
    limit_cycle_period_s_ = d.period_s();
    ++limit_cycle_ticks_;
    limit_cycle_last_seq_ = t.state.seq();
    if (!in_limit_cycle_) {
      limit_cycle_first_seq_ = t.state.seq();
      limit_cycle_seen_ = true;
      limit_cycle_notes_.push_back({"limit_cycle", "a sustained oscillation (limit cycle) from tick " +
                                                       std::to_string(t.state.seq()) + ": " + limit_cycle_text()});
    }
  } else if (in_limit_cycle_) {
    char text[200];
    std::snprintf(text, sizeof text, "the oscillation (%s) ended at tick %llu, after %llu ticks",
                  limit_cycle_text().c_str(), static_cast<unsigned long long>(t.state.seq()),
                  static_cast<unsigned long long>(t.state.seq() - limit_cycle_first_seq_));
    limit_cycle_notes_.push_back({"limit_cycle_ended", text});
  }
  in_limit_cycle_ = now;
}

std::string Metrics::limit_cycle_text() const {
  if (!limit_cycle_seen_) return "";
  char text[120];
  std::snprintf(text, sizeof text, "%s +/-%.1f deg, period %.1f s", limit_cycle_of_rudder_ ? "rudder" : "heading error",
                limit_cycle_amplitude_deg_, limit_cycle_period_s_);
  return text;
}

bool Metrics::limit_cycle_in_window() const {
  const std::uint64_t window_start = window_.empty() ? 0 : window_.front().seq;
  return limit_cycle_seen_ && limit_cycle_last_seq_ >= window_start;
}

std::vector<Metrics::Note> Metrics::take_limit_cycle_notes() {
  std::vector<Note> notes;
  notes.swap(limit_cycle_notes_);
  return notes;
}

namespace {
// max - min of the finite values of one field of the window; NaN when it holds none.
template <typename Field>
double swing(const std::deque<Metrics::Sample>& w, Field field) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : w) {
    const double v = field(s);
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return hi >= lo ? hi - lo : std::nan("");
}
}  // namespace

double Metrics::rudder_swing_deg() const {
  return swing(window_, [](const Sample& s) { return s.rudder_deg; });
}
double Metrics::heading_swing_deg() const {
  return swing(window_, [](const Sample& s) { return s.heading_error_deg; });
}

std::string Metrics::calm_problem() const {
  const GoalParams& g = mission_.goal;
  char text[400];
  if (limit_cycle_in_window()) {
    std::snprintf(text, sizeof text, "a sustained limit cycle (%s) from tick %llu to %llu, within the last %g s",
                  limit_cycle_text().c_str(), static_cast<unsigned long long>(limit_cycle_first_seq_),
                  static_cast<unsigned long long>(limit_cycle_last_seq_), g.hold_s);
    return text;
  }
  const double rudder = rudder_swing_deg(), heading = heading_swing_deg();
  if (std::isfinite(rudder) && rudder > rad2deg(g.rudder_swing_max_rad)) {
    std::snprintf(text, sizeof text,
                  "the rudder swung %.1f deg (max - min) over the last %g s, more than the goal's %g deg", rudder,
                  g.hold_s, rad2deg(g.rudder_swing_max_rad));
    return text;
  }
  if (std::isfinite(heading) && heading > rad2deg(g.heading_swing_max_rad)) {
    std::snprintf(text, sizeof text,
                  "the heading error swung %.1f deg (max - min) over the last %g s, more than the goal's %g deg",
                  heading, g.hold_s, rad2deg(g.heading_swing_max_rad));
    return text;
  }
  return "";
}

void Metrics::add_event(const msg::MissionEvent& e) {
  ++events_by_code_[e.source().to_string() + "." + e.code().to_string()];
  if (e.severity() == msg::EVENT_ABORT && aborts_.size() < 20)
    aborts_.push_back(e.source().to_string() + ": " + e.text().to_string());
}

void Metrics::set_process_counters(const msg::ProcessCounters& c) {
  ProcessFigures& entry = processes_[c.source().to_string()];
  entry.seq = c.seq();
  entry.final_figures = c.final_figures();
  entry.counters.clear();
  for (const auto& k : c.counters()) entry.counters.emplace_back(k.name().to_string(), k.value());
}

std::vector<std::string> Metrics::counters_not_final(std::uint64_t last_seq, bool aborted) const {
  std::vector<std::string> pending;
  for (const auto& [source, entry] : processes_)
    if (!entry.final_figures && !(aborted && entry.seq >= last_seq)) pending.push_back(source);
  return pending;
}

// "; 1 tick without a reference, within the tolerance by the distance moved", or "" for none.
std::string Metrics::bridged_text() const {
  if (bridged_in_hold_ == 0) return "";
  char text[160];
  std::snprintf(text, sizeof text, "; %llu tick%s without a reference, within the tolerance by the distance moved",
                static_cast<unsigned long long>(bridged_in_hold_), bridged_in_hold_ == 1 ? "" : "s");
  return text;
}

// "; 2 ticks lost to a flood ..." or "" for none: the vehicle side's count (its counter
// flooded_ticks; its "flood" warnings are rate-limited, so they say that it happened, not how often).
std::string Metrics::flood_text() const {
  std::uint64_t n = 0;
  for (const char* source : {"auv_plant", "auv_bridge"}) {
    std::uint64_t counted = 0;
    if (const auto it = events_by_code_.find(std::string(source) + ".flood"); it != events_by_code_.end())
      counted = it->second;
    if (const auto p = processes_.find(source); p != processes_.end())
      for (const auto& [name, value] : p->second.counters)
        if (name == "flooded_ticks") counted = std::max(counted, value);
    n += counted;
  }
  if (n == 0) return "";
  char text[200];
  std::snprintf(text, sizeof text,
                "; %llu tick%s lost to a flood (no command in time while commands the vehicle does not take "
                "arrived: events \"flood\")",
                static_cast<unsigned long long>(n), n == 1 ? "" : "s");
  return text;
}

MissionOutcome Metrics::judge_end() const {
  MissionOutcome o = judge_goal();
  o.reason += flood_text();
  return o;
}

MissionOutcome Metrics::judge_goal() const {
  MissionOutcome o;
  char text[320];
  const auto& wps = mission_.guidance.waypoints;
  if (mission_.guidance.law == GuidanceLaw::kWaypoints) {
    const bool all = waypoints_reached_ >= wps.size();
    if (all)
      std::snprintf(text, sizeof text, "%u/%zu waypoints reached (the last at tick %llu)", waypoints_reached_,
                    wps.size(), static_cast<unsigned long long>(last_waypoint_seq_));
    else
      std::snprintf(text, sizeof text, "%u/%zu waypoints reached when the mission's %llu ticks ran out",
                    waypoints_reached_, wps.size(), static_cast<unsigned long long>(mission_.ticks));
    o.outcome = all ? Outcome::kGoalReached : Outcome::kTickLimit;
    o.reason = text;
    if (const std::string unrest = calm_problem(); !unrest.empty()) {
      if (all) o.outcome = Outcome::kGoalMissed;
      o.reason += (all ? ", but the vehicle was not calm: " : "; and ") + unrest;
    }
    return o;
  }
  // Cable: the offset reached and held over the last hold_s of the mission.
  const auto need = static_cast<std::uint64_t>(std::ceil(mission_.goal.hold_s / mission_.sample_period_s - 1e-9));
  const double final_error = offset_.empty() ? std::nan("") : offset_.back();
  const double held_s = static_cast<double>(held_ticks_) * mission_.sample_period_s;
  const std::string unrest = calm_problem();
  if (held_ticks_ >= need && need <= ticks_ && unrest.empty()) {
    std::snprintf(text, sizeof text, "the offset error stayed within %g m over the last %g s (final %.2f m)",
                  mission_.goal.offset_tolerance_m, mission_.goal.hold_s, final_error);
    o.outcome = Outcome::kGoalReached;
    o.reason = text + bridged_text();
    return o;
  } else if (held_ticks_ >= need && need <= ticks_) {
    std::snprintf(text, sizeof text,
                  "the offset error stayed within %g m over the last %g s (final %.2f m%s), but the vehicle was "
                  "not calm when the mission's %llu ticks ran out: ",
                  mission_.goal.offset_tolerance_m, mission_.goal.hold_s, final_error, bridged_text().c_str(),
                  static_cast<unsigned long long>(mission_.ticks));
    o.outcome = Outcome::kTickLimit;
    o.reason = text + unrest;
    return o;
  } else {
    std::snprintf(text, sizeof text,
                  "the offset error was not held within %g m over the last %g s when the mission's %llu ticks "
                  "ran out (final %.2f m, within the tolerance for the last %g s)",
                  mission_.goal.offset_tolerance_m, mission_.goal.hold_s,
                  static_cast<unsigned long long>(mission_.ticks), final_error, held_s);
    o.outcome = Outcome::kTickLimit;
  }
  o.reason = text;
  if (o.outcome != Outcome::kGoalReached && !unrest.empty()) o.reason += "; and " + unrest;
  return o;
}

namespace {
// A figure of metrics.json: 10 significant digits (the double nearest its %.10g text), null when
// not finite.
Json num(double v) {
  if (!std::isfinite(v)) return Json(nullptr);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return Json(std::strtod(buf, nullptr));
}
double mean(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return std::nan("");
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
double max_abs(const std::vector<double>& v) {
  double m = v.empty() ? std::nan("") : 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
}  // namespace

Summary Metrics::summary() const {
  Summary s;
  const double nan = std::nan("");
  s.ticks = ticks_;
  s.cross_track_mse_m2 = mean(xte2_);
  s.rudder_std_deg = stddev(rudder_deg_);
  s.rudder_std_last_100_deg = stddev(
      std::vector<double>(rudder_deg_.end() - std::min<std::size_t>(100, rudder_deg_.size()), rudder_deg_.end()));
  s.distance_m = distance_m_;
  s.rudder_effort_deg_per_km = distance_m_ > 0 ? rudder_moves_deg_ / (distance_m_ / 1000.0) : nan;
  s.rudder_max_abs_deg = max_abs(rudder_deg_);
  s.waypoints_reached = waypoints_reached_;
  s.waypoints_total = static_cast<std::uint32_t>(mission_.guidance.waypoints.size());
  const std::vector<double> last(offset_.end() - std::min<std::size_t>(100, offset_.size()), offset_.end());
  double ms = 0;
  for (double x : last) ms += x * x;
  s.offset_final_m = offset_.empty() ? nan : offset_.back();
  s.offset_rms_last_100_m = last.empty() ? nan : std::sqrt(ms / static_cast<double>(last.size()));
  s.ratio_p50 = percentile(ratio_, 50);
  s.ratio_p99 = percentile(ratio_, 99);
  s.solve_us_p50 = percentile(solve_us_, 50);
  s.failsafe_ticks = failsafe_ticks_;
  s.rows_with_missing = rows_with_missing_;
  s.discontinuities = discontinuities_;
  s.calm_rudder_swing_deg = rudder_swing_deg();
  s.calm_heading_swing_deg = heading_swing_deg();
  s.limit_cycle_ticks = limit_cycle_ticks_;
  s.limit_cycle_amplitude_deg = limit_cycle_seen_ ? limit_cycle_amplitude_deg_ : nan;
  s.limit_cycle_period_s = limit_cycle_seen_ ? limit_cycle_period_s_ : nan;
  return s;
}

std::string Metrics::json(const MissionOutcome& outcome, std::uint64_t skipped_ticks) const {
  const Summary sum = summary();
  const bool cable = mission_.guidance.law != GuidanceLaw::kWaypoints;
  Json o;
  o["mission"] = mission_.name;
  o["ticks"] = ticks_;
  o["outcome"] = to_string(outcome.outcome);
  o["reason"] = outcome.reason;
  o["completed"] = outcome.outcome == Outcome::kGoalReached;
  o["incomplete_ticks"] = skipped_ticks + rows_with_missing_;
  o["ticks_missing_samples"] = rows_with_missing_;
  o["ticks_skipped"] = skipped_ticks;
  o["mission_time_s"] = num(ticks_ ? last_stamp_ + mission_.sample_period_s : 0.0);
  o["sample_period_s"] = num(mission_.sample_period_s);
  o["guidance_law"] = to_string(mission_.guidance.law);
  o["steering"] = cable ? "-" : to_string(mission_.guidance.steering);
  o["solver"] = to_string(mission_.mpc.solver);
  o["ga_warm_start"] = mission_.mpc.ga.warm_start;
  o["offset_free"] = mission_.mpc.offset_free.enabled;
  o["rudder_deg"] = {{"mean", num(mean(rudder_deg_))},
                     {"std", num(sum.rudder_std_deg)},
                     {"max_abs", num(sum.rudder_max_abs_deg)},
                     {"std_last_100", num(sum.rudder_std_last_100_deg)},
                     {"effort_per_km", num(sum.rudder_effort_deg_per_km)}};
  o["distance_through_water_m"] = num(sum.distance_m);
  o["cross_track_mse_m2"] = num(sum.cross_track_mse_m2);
  o["waypoints_reached"] = sum.waypoints_reached;
  o["waypoints_total"] = sum.waypoints_total;
  o["rudder_limit_deg"] = num(rad2deg(mission_.mpc.rudder_limit_rad));
  o["acceptance_radius_m"] = num(mission_.guidance.acceptance_radius_m);
  Json waypoints = Json::array();
  for (const auto& w : mission_.guidance.waypoints) waypoints.push_back(Json::array({num(w.x_m), num(w.y_m)}));
  o["waypoints"] = std::move(waypoints);
  Json accept = Json::array();
  for (const double d : accept_distance_m_) accept.push_back(num(d));
  o["waypoint_accept_distance_m"] = std::move(accept);
  if (cable)
    o["offset_error_m"] = {{"final", num(sum.offset_final_m)},
                           {"rms_last_100", num(sum.offset_rms_last_100_m)},
                           {"bias_m", num(mission_.guidance.bias_m)},
                           {"goal_tolerance", num(mission_.goal.offset_tolerance_m)},
                           {"goal_hold_s", num(mission_.goal.hold_s)},
                           {"held_s", num(static_cast<double>(held_ticks_) * mission_.sample_period_s)},
                           {"held_ticks_without_reference", bridged_in_hold_}};
  o["mpc_solve_us"] = {
      {"p50", num(sum.solve_us_p50)},
      {"p99", num(percentile(solve_us_, 99))},
      {"max", num(solve_us_.empty() ? std::nan("") : *std::max_element(solve_us_.begin(), solve_us_.end()))}};
  if (!ratio_.empty())
    o["ga_qp_cost_ratio"] = {{"p50", num(sum.ratio_p50)},
                             {"p99", num(sum.ratio_p99)},
                             {"max", num(*std::max_element(ratio_.begin(), ratio_.end()))}};
  const GoalParams& goal = mission_.goal;
  o["calm"] = {{"window_s", num(goal.hold_s)},
               {"rudder_swing_deg", num(sum.calm_rudder_swing_deg)},
               {"rudder_swing_max_deg", num(rad2deg(goal.rudder_swing_max_rad))},
               {"heading_swing_deg", num(sum.calm_heading_swing_deg)},
               {"heading_swing_max_deg", num(rad2deg(goal.heading_swing_max_rad))}};
  o["limit_cycle"] = {{"seen", limit_cycle_seen_},
                      {"ticks", limit_cycle_ticks_},
                      {"first_tick", limit_cycle_seen_ ? Json(limit_cycle_first_seq_) : Json(nullptr)},
                      {"last_tick", limit_cycle_seen_ ? Json(limit_cycle_last_seq_) : Json(nullptr)},
                      {"in_goal_window", limit_cycle_in_window()},
                      {"what", limit_cycle_text()},
                      {"amplitude_deg", num(sum.limit_cycle_amplitude_deg)},
                      {"period_s", num(sum.limit_cycle_period_s)}};
  o["discontinuities"] = discontinuities_;
  o["discontinuity_ticks"] = discontinuity_ticks_;
  Json events = Json::object();
  for (const auto& [code, n] : events_by_code_) events[code] = n;
  o["events"] = std::move(events);
  o["aborts"] = aborts_;
  Json processes = Json::object();
  for (const auto& [source, entry] : processes_) {
    Json p = {{"seq", entry.seq}, {"final", entry.final_figures}};
    for (const auto& [name, value] : entry.counters) p[name] = value;
    processes[source] = std::move(p);
  }
  o["processes"] = std::move(processes);
  o["failsafe_ticks"] = failsafe_ticks_;
  return dump_json(o, 2) + "\n";
}

const char* MissionLog::header() {
  return "seq,stamp_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,p_radps,phi_rad,rudder_rad,status,"
         "target_x_m,target_y_m,target_valid,target_range_m,target_bearing_rad,"
         "psi_ref_rad,mode,los_angle_rad,waypoint_index,waypoints_reached,cross_track_error_m,"
         "mission_complete,delta_cmd_rad,solver,cost,optimal_cost,failsafe,missing,discontinuity,applied_seq";
}

const char* MissionLog::events_header() { return "seq,stamp_s,source,severity,code,text"; }

MissionLog::MissionLog(const MissionConfig& mission, const std::string& out_dir)
    : dir_(out_dir),
      reserve_(out_dir + "/.metrics.reserve", 64 * 1024),  // metrics.json is a few kB
      log_(out_dir + "/log.csv"),
      timing_(out_dir + "/timing.csv"),
      events_(out_dir + "/events.csv"),
      metrics_(mission) {
  log_.append(std::string(header()) + "\n");
  timing_.append("seq,solve_time_us,state_rx_mono_ns,rudder_rx_mono_ns,rudder_writer\n");
  events_.append(std::string(events_header()) + "\n");
}

void MissionLog::write(const TickRecord& t, const TickTiming& timing) {
  // %.17g: every double round-trips exactly, so two runs compare bit for bit.
  const auto& s = t.state;
  const auto& c = t.contact;
  const auto& r = t.ref;
  const auto& u = t.rudder;
  char row[2048];
  std::snprintf(row, sizeof row,
                "%llu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%u,"
                "%.17g,%.17g,%d,%.17g,%.17g,"
                "%.17g,%u,%.17g,%d,%u,%.17g,"
                "%d,%.17g,%u,%.17g,%.17g,%d,%u,%u,%lld\n",
                static_cast<unsigned long long>(s.seq()), s.stamp(), s.x(), s.y(), s.psi(), s.u(), s.v(), s.r(), s.p(),
                s.phi(), s.rudder(), s.status(), c.x(), c.y(), c.valid() ? 1 : 0, c.range(), c.bearing(), r.psi_ref(),
                r.mode(), r.los_angle(), r.waypoint_index(), r.waypoints_reached(), r.cross_track_error(),
                r.mission_complete() ? 1 : 0, u.delta(), u.solver(), u.cost(), u.optimal_cost(), u.failsafe() ? 1 : 0,
                t.missing, t.discontinuity,
                s.applied_seq() == msg::APPLIED_NONE ? -1LL : static_cast<long long>(s.applied_seq()));
  char trow[160];
  std::snprintf(trow, sizeof trow, "%llu,%.3f,%lld,%lld,%016llx\n", static_cast<unsigned long long>(s.seq()),
                timing.solve_time_us, static_cast<long long>(timing.state_rx_ns),
                static_cast<long long>(timing.rudder_rx_ns), static_cast<unsigned long long>(timing.rudder_writer));
  log_.append(row);
  timing_.append(trow);
  metrics_.add(t, timing);
}

namespace {
// A CSV field: quoted, with inner quotes doubled, newlines flattened.
std::string csv_field(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += "\"\"";
    else if (c == '\n' || c == '\r') o += ' ';
    else o += c;
  }
  return o + "\"";
}
}  // namespace

void MissionLog::write_event(const msg::MissionEvent& e) {
  metrics_.add_event(e);
  char head[96];
  std::snprintf(head, sizeof head, "%llu,%.17g,", static_cast<unsigned long long>(e.seq()), e.stamp());
  events_.append(std::string(head) + csv_field(e.source().to_string()) + "," +
                 (e.severity() == msg::EVENT_ABORT ? "abort" : "warning") + "," + csv_field(e.code().to_string()) +
                 "," + csv_field(e.text().to_string()) + "\n");
}

void MissionLog::write_metrics(const MissionOutcome& outcome, std::uint64_t skipped_ticks) {
  write_file_atomically(dir_ + "/metrics.json", metrics_.json(outcome, skipped_ticks));
}

void MissionLog::write_final_metrics(const MissionOutcome& outcome, std::uint64_t skipped_ticks) {
  try {
    write_metrics(outcome, skipped_ticks);
  } catch (const StorageError&) {
    reserve_.release();
    write_metrics(outcome, skipped_ticks);  // a StorageError again: the disk is failing, not full
  }
  reserve_.release();
}

}  // namespace auv::recorder
