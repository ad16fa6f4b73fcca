#include "mission_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "auv/common/angles.hpp"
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

Metrics::Metrics(const MissionConfig& mission) : mission_(mission) {}

void Metrics::add(const TickRecord& t, const TickTiming& timing) {
  ++ticks_;
  last_stamp_ = t.state.stamp();
  if (t.missing) ++rows_with_missing_;
  if (t.rudder.failsafe() || (t.state.status() & msg::STATUS_FAILSAFE_RUDDER)) ++failsafe_ticks_;
  if (t.missing & kMissingRudder) return;  // nothing commanded, nothing to average
  rudder_deg_.push_back(rad2deg(t.rudder.delta()));
  if (timing.solve_time_us > 0) solve_us_.push_back(timing.solve_time_us);
  if (std::isfinite(t.rudder.optimal_cost()) && t.rudder.optimal_cost() > 1e-12 &&
      std::isfinite(t.rudder.cost()))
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
  }
}

namespace {
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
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
  return s;
}

std::string Metrics::json(bool completed, std::uint64_t skipped_ticks) const {
  const Summary sum = summary();
  std::ostringstream o;
  const bool cable = mission_.guidance.law != GuidanceLaw::kWaypoints;
  o << "{\n"
    << "  \"mission\": \"" << mission_.name << "\",\n"
    << "  \"ticks\": " << ticks_ << ",\n"
    << "  \"completed\": " << (completed ? "true" : "false") << ",\n"
    << "  \"incomplete_ticks\": " << skipped_ticks + rows_with_missing_ << ",\n"
    << "  \"ticks_missing_samples\": " << rows_with_missing_ << ",\n"
    << "  \"ticks_skipped\": " << skipped_ticks << ",\n"
    << "  \"mission_time_s\": " << num(ticks_ ? last_stamp_ + mission_.sample_period_s : 0.0) << ",\n"
    << "  \"sample_period_s\": " << num(mission_.sample_period_s) << ",\n"
    << "  \"guidance_law\": \"" << to_string(mission_.guidance.law) << "\",\n"
    << "  \"steering\": \"" << (cable ? "-" : to_string(mission_.guidance.steering)) << "\",\n"
    << "  \"solver\": \"" << to_string(mission_.mpc.solver) << "\",\n"
    << "  \"ga_warm_start\": " << (mission_.mpc.ga.warm_start ? "true" : "false") << ",\n"
    << "  \"offset_free\": " << (mission_.mpc.offset_free.enabled ? "true" : "false") << ",\n"
    << "  \"rudder_deg\": {\"mean\": " << num(mean(rudder_deg_)) << ", \"std\": " << num(sum.rudder_std_deg)
    << ", \"max_abs\": " << num(sum.rudder_max_abs_deg) << "},\n"
    << "  \"cross_track_mse_m2\": " << num(sum.cross_track_mse_m2) << ",\n"
    << "  \"waypoints_reached\": " << sum.waypoints_reached << ",\n"
    << "  \"waypoints_total\": " << sum.waypoints_total << ",\n"
    << "  \"rudder_limit_deg\": " << num(rad2deg(mission_.mpc.rudder_limit_rad)) << ",\n"
    << "  \"acceptance_radius_m\": " << num(mission_.guidance.acceptance_radius_m) << ",\n"
    << "  \"waypoints\": [";
  for (std::size_t i = 0; i < mission_.guidance.waypoints.size(); ++i)
    o << (i ? ", " : "") << "[" << num(mission_.guidance.waypoints[i].x_m) << ", "
      << num(mission_.guidance.waypoints[i].y_m) << "]";
  o << "],\n"
    << "  \"waypoint_accept_distance_m\": [";
  for (std::size_t i = 0; i < accept_distance_m_.size(); ++i)
    o << (i ? ", " : "") << num(accept_distance_m_[i]);
  o << "],\n";
  if (cable)
    o << "  \"offset_error_m\": {\"final\": " << num(sum.offset_final_m)
      << ", \"rms_last_100\": " << num(sum.offset_rms_last_100_m)
      << ", \"bias_m\": " << num(mission_.guidance.bias_m) << "},\n";
  o << "  \"mpc_solve_us\": {\"p50\": " << num(sum.solve_us_p50) << ", \"p99\": "
    << num(percentile(solve_us_, 99)) << ", \"max\": "
    << num(solve_us_.empty() ? std::nan("") : *std::max_element(solve_us_.begin(), solve_us_.end())) << "},\n";
  if (!ratio_.empty())
    o << "  \"ga_qp_cost_ratio\": {\"p50\": " << num(sum.ratio_p50) << ", \"p99\": "
      << num(sum.ratio_p99) << ", \"max\": "
      << num(*std::max_element(ratio_.begin(), ratio_.end())) << "},\n";
  o << "  \"failsafe_ticks\": " << failsafe_ticks_ << "\n}\n";
  return o.str();
}

const char* MissionLog::header() {
  return "seq,stamp_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,p_radps,phi_rad,rudder_rad,status,"
         "target_x_m,target_y_m,target_valid,target_range_m,target_bearing_rad,"
         "psi_ref_rad,mode,los_angle_rad,waypoint_index,waypoints_reached,cross_track_error_m,"
         "mission_complete,delta_cmd_rad,solver,cost,optimal_cost,failsafe,missing";
}

MissionLog::MissionLog(const MissionConfig& mission, const std::string& out_dir)
    : dir_(out_dir), metrics_(mission) {
  log_ = std::fopen((dir_ + "/log.csv").c_str(), "w");
  timing_ = std::fopen((dir_ + "/timing.csv").c_str(), "w");
  if (!log_ || !timing_)
    throw std::runtime_error("cannot create the log files in " + dir_ + ": " + std::strerror(errno));
  std::fprintf(log_, "%s\n", header());
  std::fprintf(timing_, "seq,solve_time_us,state_rx_mono_ns,rudder_rx_mono_ns\n");
  std::fflush(log_);
  std::fflush(timing_);
}

MissionLog::~MissionLog() {
  if (log_) std::fclose(log_);
  if (timing_) std::fclose(timing_);
}

void MissionLog::write(const TickRecord& t, const TickTiming& timing) {
  // %.17g: every double round-trips exactly, so two runs compare bit for bit.
  const auto& s = t.state;
  const auto& c = t.contact;
  const auto& r = t.ref;
  const auto& u = t.rudder;
  std::fprintf(log_,
               "%llu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%u,"
               "%.17g,%.17g,%d,%.17g,%.17g,"
               "%.17g,%u,%.17g,%d,%u,%.17g,"
               "%d,%.17g,%u,%.17g,%.17g,%d,%u\n",
               static_cast<unsigned long long>(s.seq()), s.stamp(), s.x(), s.y(), s.psi(), s.u(),
               s.v(), s.r(), s.p(), s.phi(), s.rudder(), s.status(), c.x(), c.y(),
               c.valid() ? 1 : 0, c.range(), c.bearing(), r.psi_ref(), r.mode(), r.los_angle(),
               r.waypoint_index(), r.waypoints_reached(), r.cross_track_error(),
               r.mission_complete() ? 1 : 0, u.delta(), u.solver(), u.cost(), u.optimal_cost(),
               u.failsafe() ? 1 : 0, t.missing);
  std::fprintf(timing_, "%llu,%.3f,%lld,%lld\n", static_cast<unsigned long long>(s.seq()),
               timing.solve_time_us, static_cast<long long>(timing.state_rx_ns),
               static_cast<long long>(timing.rudder_rx_ns));
  std::fflush(log_);
  std::fflush(timing_);
  metrics_.add(t, timing);
}

void MissionLog::write_metrics(bool completed, std::uint64_t skipped_ticks) {
  write_file_atomically(dir_ + "/metrics.json", metrics_.json(completed, skipped_ticks));
}

}  // namespace auv::recorder
