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

Guidance::Guidance(const GuidanceParams& params, std::uint64_t mission_ticks, double period_s)
    : p_(params),
      ticks_(mission_ticks),
      period_s_(period_s),
      line_(params.cable_direction_baseline_m, params.cable_direction_filter_gain),
      current_(params.current.filter_s, period_s) {}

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
  if (p_.target_kind == TargetKind::kCable) return cable_pursuit(in);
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
  steer_to(r, h, out);
  out.mode = biased ? Mode::kPursuitBiased : Mode::kPursuit;
  out.cross_track = in.y - (in.target_y + bias);
  return out;
}

void Guidance::steer_to(double r, double h, GuidanceOutput& out) {
  out.los_angle = los_angle(r, h, have_los_ ? last_los_ : last_ref_);
  if (p_.law == GuidanceLaw::kPng && have_los_) {
    // True proportional navigation: the reference turns N times as fast as the line of sight.
    out.psi_ref = wrap_pi(last_ref_ + p_.navigation_constant * angle_diff(out.los_angle, last_los_));
  } else if (p_.law == GuidanceLaw::kPng) {
    out.psi_ref = out.los_angle;  // first tick: start on the line of sight
  } else {
    out.psi_ref = wrap_pi(p_.navigation_constant * out.los_angle);  // Eq. 3, k = 1: pure pursuit
  }
  last_los_ = out.los_angle;
  have_los_ = true;
}

// How long a bias due without a cable direction holds the heading before pursuing the echo [s]:
// twice what a 15 m baseline takes at 1.5 m/s.
constexpr double kHoldWithoutLineS = 20.0;

// A seabed cable: the paper's law on the echo, pursuit and then the bias, but the bias
// perpendicular to the cable's direction as guidance estimates it from the echoes (it knows no
// polyline). For a cable along +x that is the paper's bias on h; for any other the paper's bias on
// y would pull the vehicle partly along the cable instead of beside it, and for a cable along y
// not aside at all.
GuidanceOutput Guidance::cable_pursuit(const GuidanceInput& in) {
  GuidanceOutput out;
  if (in.target_valid) {
    line_.add_echo(in.target_x, in.target_y);
    have_echo_ = true;
    last_echo_seq_ = in.seq;
  }
  const bool bias_due = in.seq >= static_cast<std::uint64_t>(p_.bias_after_samples);
  const bool biased = bias_due && line_.has_line();
  if (!in.target_valid) {
    // No echo: hold the reference (DESIGN section 7). A missed ping does not lose the cable: while
    // the last echo is recent (not yet an echo_lost warning) the vehicle still follows the line
    // estimate at its bias, and the offset error is still measured from it.
    out.psi_ref = last_ref_;
    out.los_angle = last_ref_;
    const bool recent = have_echo_ && static_cast<double>(in.seq - last_echo_seq_) * period_s_ <= p_.echo_lost_warn_s;
    out.mode = biased && recent ? Mode::kPursuitBiased : Mode::kHold;
    if (out.mode == Mode::kPursuitBiased) out.cross_track = line_.offset_of(in.x, in.y) - p_.bias_m;
    return out;
  }
  if (bias_due && !biased) {
    // The bias is due but has no direction to be perpendicular to yet (the echoes have not moved a
    // baseline along the cable): hold the heading, rather than pursue the echo itself onto the
    // cable the bias is there to keep the vehicle off; once the vehicle moves along the cable the
    // echo moves with it, and the line comes within baseline / speed. But for kHoldWithoutLineS at
    // most: when a current sets the vehicle back the echoes never span the baseline, and a held
    // heading never ends (1 m/s towards 135 deg held it for a whole mission, across the cable and
    // on). Then pursue the echo, unbiased: it leads along the cable, and the baseline comes.
    if (!holding_without_line_) holding_without_line_ = true, hold_since_ = in.seq;
    if (static_cast<double>(in.seq - hold_since_) * period_s_ < kHoldWithoutLineS) {
      out.psi_ref = last_ref_;
      out.los_angle = last_ref_;
      out.mode = Mode::kHold;
      out.cross_track = std::hypot(in.target_x - in.x, in.target_y - in.y);
      return out;
    }
  }
  if (biased) holding_without_line_ = false;
  double aim_x = in.target_x, aim_y = in.target_y;
  if (biased) {
    // The echo where the line estimate puts it: its place along the cable kept, its lateral noise
    // averaged away (a calmer reference); then the bias to starboard of the cable's direction.
    line_.project(in.target_x, in.target_y, aim_x, aim_y);
    const double cable_dir = line_.direction();
    aim_x -= p_.bias_m * std::sin(cable_dir);
    aim_y += p_.bias_m * std::cos(cable_dir);
    if (p_.steering == Steering::kIlos && ilos_on_cable(in, cable_dir, aim_x, aim_y, out)) return out;
  }
  steer_to(aim_x - in.x, aim_y - in.y, out);
  out.mode = biased ? Mode::kPursuitBiased : Mode::kPursuit;
  // Without a line yet, the distance to the echo: all a vehicle knows then of how far the cable is.
  out.cross_track = biased             ? line_.offset_of(in.x, in.y) - p_.bias_m
                    : line_.has_line() ? line_.offset_of(in.x, in.y)
                                       : std::hypot(in.target_x - in.x, in.target_y - in.y);
  return out;
}

// Pursuit of the biased echo is LOS steering along the offset line with the echo's distance along
// the cable as the lookahead: psi_ref = dir - atan(e / Delta). A current across the cable then
// leaves a standing offset, Delta * tan(crab) (7 m at 0.5 m/s across, 18 m at 1 m/s). Integral
// LOS (Borhaug, Pavlov, Pettersen 2008) on that same geometry learns the crab: kappa = 0 is the
// pursuit above exactly.
bool Guidance::ilos_on_cable(const GuidanceInput& in, double cable_dir, double aim_x, double aim_y,
                             GuidanceOutput& out) {
  const double ux = std::cos(cable_dir), uy = std::sin(cable_dir);
  // The lookahead: how far ahead along the cable the aim point lies. Under kMinLookaheadM (the
  // vehicle level with its echo or past it: set back by a current along the cable) there is no
  // line ahead to steer along: pursuit turns back towards the aim, and the integral waits.
  constexpr double kMinLookaheadM = 5.0;
  const double delta = (aim_x - in.x) * ux + (aim_y - in.y) * uy;
  if (delta < kMinLookaheadM) return false;
  const double ye = line_.offset_of(in.x, in.y) - p_.bias_m;
  const double shifted = ye + p_.ilos_kappa * ilos_int_;
  out.psi_ref = wrap_pi(cable_dir - std::atan(shifted / delta));
  out.los_angle = out.psi_ref;
  out.mode = Mode::kPursuitBiased;
  out.cross_track = ye;
  // Integrated only within a lookahead of the line: on the approach from far off the error is the
  // distance still to go, not a drift, and integrating it would overshoot the line (conditional
  // integration, the usual anti-windup).
  if (std::abs(ye) < delta) ilos_int_ += period_s_ * delta * ye / (delta * delta + shifted * shifted);
  last_los_ = out.los_angle;
  have_los_ = true;
  return true;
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
    ilos_int_ = 0;  // a new leg: its drift is learnt afresh
    unreachable_ = false;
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
  if (p_.current.enabled) current_.update(in.seq, in.x, in.y, in.psi, in.u, in.v);
  out.los_angle = los_angle(w.x_m - in.x, w.y_m - in.y, last_ref_);
  out.cross_track = cross_track_error(leg_x0_, leg_y0_, w.x_m, w.y_m, in.x, in.y);
  const double path = std::atan2(w.y_m - leg_y0_, w.x_m - leg_x0_);
  const double delta = p_.lookahead_m, ye = out.cross_track;
  switch (p_.steering) {
    case Steering::kPursuit:  // the paper: head for the active waypoint
      out.psi_ref = wrap_pi(out.los_angle);
      break;
    case Steering::kLos:  // Fossen: aim a lookahead distance down the leg
      out.psi_ref = wrap_pi(path - std::atan(ye / delta));
      break;
    case Steering::kIlos: {  // Borhaug, Pavlov, Pettersen (2008): integral action against drift
      const double shifted = ye + p_.ilos_kappa * ilos_int_;
      out.psi_ref = wrap_pi(path - std::atan(shifted / delta));
      ilos_int_ += period_s_ * delta * ye / (delta * delta + shifted * shifted);
      break;
    }
  }
  // Along a leg past its waypoint (outside the circle, the turn overshot) LOS would follow the
  // leg's extension for ever: head back for the waypoint instead.
  const double along = (in.x - leg_x0_) * std::cos(path) + (in.y - leg_y0_) * std::sin(path);
  if (p_.steering != Steering::kPursuit && along > std::hypot(w.x_m - leg_x0_, w.y_m - leg_y0_))
    out.psi_ref = wrap_pi(out.los_angle);
  if (p_.current.enabled) make_good_in_current(path, out);
  if (p_.preview_ticks > 0 && p_.steering != Steering::kPursuit && !out.leg_unreachable) preview_turn(in, path, out);
  return out;
}

// Along a leg LOS's reference is steady; what changes it is the waypoint's acceptance, when the
// next leg's course takes over in one step. Seen coming, the MPC starts the turn before it.
void Guidance::preview_turn(const GuidanceInput& in, double path, GuidanceOutput& out) const {
  const auto& wps = p_.waypoints;
  const std::size_t next = static_cast<std::size_t>(active_) + 1;
  if (next >= wps.size()) return;  // the last leg: nothing ahead to turn to
  const Waypoint& w = wps[static_cast<std::size_t>(active_)];
  const bool current = p_.current.enabled && p_.current.compensate && current_.usable();
  const double U = p_.speed_through_water_mps;
  double made_good = U;
  if (current) {
    const CourseSolution leg = solve_course(path, U, current_.north(), current_.east());
    if (leg.feasible) made_good = leg.speed_made_good;
  }
  const double to_circle = std::max(0.0, std::hypot(w.x_m - in.x, w.y_m - in.y) - p_.acceptance_radius_m);
  const double ticks_to_switch = to_circle / (std::max(made_good, 0.1) * period_s_);
  const double next_path = std::atan2(wps[next].y_m - w.y_m, wps[next].x_m - w.x_m);
  double next_ref = next_path;
  if (current) {
    const CourseSolution c = solve_course(next_path, U, current_.north(), current_.east());
    if (c.feasible) next_ref = c.heading;
  }
  out.preview.resize(static_cast<std::size_t>(p_.preview_ticks));
  for (int j = 1; j <= p_.preview_ticks; ++j)
    out.preview[static_cast<std::size_t>(j - 1)] =
        static_cast<double>(j) < ticks_to_switch ? out.psi_ref : wrap_pi(next_ref);
}

// The steering's psi_ref is the course to make good; in a current the heading differs from it by
// the crab angle, which the estimate gives at once, on every leg, instead of each leg's drift
// learnt afresh (ILOS) or a course error left standing (pursuit, LOS). And a leg the current
// makes unreachable is said, and the heading held into the current, rather than flailed at.
void Guidance::make_good_in_current(double path, GuidanceOutput& out) {
  out.current_settled = current_.settled();
  out.current_north = current_.north();
  out.current_east = current_.east();
  if (!current_.usable()) return;
  const double U = p_.speed_through_water_mps;
  const CourseSolution leg = solve_course(path, U, current_.north(), current_.east());
  out.speed_made_good = leg.speed_made_good;
  out.current_cross = leg.cross;
  // In at min_speed_made_good, out at twice it: an estimate near the line does not flicker.
  const double min_made_good = p_.current.min_speed_made_good_mps;
  const bool can = leg.feasible && leg.speed_made_good > (unreachable_ ? 2 * min_made_good : min_made_good);
  unreachable_ = !can && current_.settled();  // said only on a settled estimate
  out.leg_unreachable = unreachable_;
  if (unreachable_) {
    out.psi_ref = wrap_pi(current_.direction() + kPi);  // stem the current: the least drift
    return;
  }
  if (!p_.current.compensate) return;
  // The steering's course may be one the current does not allow (LOS back to the leg square
  // across a strong current) while the leg's own course is: then the course nearest the
  // steering's that can be made good, between the two (bisection; the leg's end is feasible).
  const double turn = angle_diff(out.psi_ref, path);
  CourseSolution course = solve_course(out.psi_ref, U, current_.north(), current_.east());
  if (!course.feasible || course.speed_made_good < min_made_good) {
    double lo = 0, hi = 1;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      const CourseSolution c = solve_course(path + mid * turn, U, current_.north(), current_.east());
      (c.feasible && c.speed_made_good >= min_made_good ? lo : hi) = mid;
    }
    course = solve_course(path + lo * turn, U, current_.north(), current_.east());
  }
  out.psi_ref = wrap_pi(course.heading);
}

}  // namespace auv::guidance
