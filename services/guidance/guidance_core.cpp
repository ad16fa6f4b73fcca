#include "guidance_core.hpp"

#include <cmath>

#include "auv/common/angles.hpp"

namespace auv::guidance {

double los_angle(double dx, double dy, double fallback) {
  if (std::hypot(dx, dy) < 1e-9) return fallback;
  return std::atan2(dy, dx);
}

double cross_track_error(double x0, double y0, double x1, double y1, double x, double y) {
  const double path = std::atan2(y1 - y0, x1 - x0);
  return -(x - x0) * std::sin(path) + (y - y0) * std::cos(path);
}

Guidance::Guidance(const GuidanceParams& params, std::uint64_t mission_ticks)
    : p_(params), ticks_(mission_ticks) {}

GuidanceOutput Guidance::step(const GuidanceInput& in) {
  if (!have_ref_) {
    last_ref_ = wrap_pi(in.psi);  // nothing to steer to yet: hold the heading we have
    leg_x0_ = in.x;
    leg_y0_ = in.y;
    have_ref_ = true;
  }
  GuidanceOutput out = p_.law == GuidanceLaw::kWaypoints ? waypoints(in) : pursuit(in);
  out.waypoints_reached = p_.law == GuidanceLaw::kWaypoints ? active_ : 0;
  last_ref_ = out.psi_ref;
  if (in.seq + 1 >= ticks_) done_ = true;
  out.mission_complete = done_;
  return out;
}

GuidanceOutput Guidance::pursuit(const GuidanceInput& in) {
  GuidanceOutput out;
  if (!in.target_valid) {
    out.mode = Mode::kHold;
    out.psi_ref = last_ref_;
    out.los_angle = last_ref_;
    return out;
  }
  // Paper Eq. 4-6 with the bias on h after bias_after_samples: the vehicle aims at a point bias_m
  // beside the echo, so it follows the cable at that offset instead of intercepting it.
  const bool biased = in.seq >= static_cast<std::uint64_t>(p_.bias_after_samples);
  const double bias = biased ? p_.bias_m : 0.0;
  const double h = in.target_y + bias - in.y;
  const double r = in.target_x - in.x;
  out.los_angle = los_angle(r, h, last_ref_);
  out.psi_ref = wrap_pi(p_.navigation_constant * out.los_angle);  // Eq. 3, k = 1: pure pursuit
  out.mode = biased ? Mode::kPursuitBiased : Mode::kPursuit;
  out.cross_track = in.y - (in.target_y + bias);
  return out;
}

GuidanceOutput Guidance::waypoints(const GuidanceInput& in) {
  GuidanceOutput out;
  out.mode = Mode::kWaypoint;
  const auto& wps = p_.waypoints;
  const double R = p_.acceptance_radius_m;
  // Accept every waypoint whose circle of acceptance we are inside (one tick may pass several).
  while (active_ < static_cast<int>(wps.size())) {
    const double d = std::hypot(wps[active_].x_m - in.x, wps[active_].y_m - in.y);
    if (d > R) break;
    out.accepted_waypoint = active_;
    out.accepted_distance = d;
    leg_x0_ = wps[active_].x_m;
    leg_y0_ = wps[active_].y_m;
    ++active_;
  }
  if (active_ >= static_cast<int>(wps.size())) {
    done_ = true;
    out.waypoint_index = static_cast<int>(wps.size()) - 1;
    out.psi_ref = last_ref_;
    out.los_angle = last_ref_;
    return out;
  }
  const Waypoint& w = wps[active_];
  out.waypoint_index = active_;
  out.los_angle = los_angle(w.x_m - in.x, w.y_m - in.y, last_ref_);
  out.psi_ref = wrap_pi(out.los_angle);  // pure pursuit of the active waypoint
  out.cross_track = cross_track_error(leg_x0_, leg_y0_, w.x_m, w.y_m, in.x, in.y);
  return out;
}

}  // namespace auv::guidance
