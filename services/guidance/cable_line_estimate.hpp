// What guidance knows of a seabed cable: its sonar echoes, nothing else (it is never told the
// polyline). From them, an estimate of the line the cable lies on where the echoes are: its local
// direction and a point on it. Pure computation.
#pragma once

#include <deque>

namespace auv::guidance {

// The direction is that of the echoes' motion: the direction from an older echo to the newest,
// taken over a baseline of at least baseline_m metres, then low-pass filtered.
// - A baseline in metres, not in ticks: while the vehicle runs straight at the cable the echo
//   hardly moves, and two echoes a few ticks apart would give a direction made of noise. Over
//   baseline_m the echo noise (sigma) tilts the raw direction by about sigma * sqrt(2) / baseline_m.
// - The filter (gain per valid echo, on the unit vector, so no angle wraps) averages what is left
//   of that noise over about 1 / gain echoes; in a bend it lags by about half the baseline plus
//   1 / gain echoes' travel, which the vehicle (lookahead metres behind its echo) absorbs.
// - The line passes through the centroid of the echoes of the baseline window: on a straight cable
//   they all lie on it, and their mean is less noisy than any one of them.
// Sense: the direction points the way the echoes move, i.e. the way the vehicle goes along the
// cable; a bias is then to starboard of that. A vehicle that turned round on the cable would need
// the estimate restarted: the filter does not flip by itself (a reversed raw direction averages to
// the old one).
class CableLineEstimate {
 public:
  CableLineEstimate(double baseline_m, double filter_gain) : baseline_m_(baseline_m), gain_(filter_gain) {}
  // A valid echo (invalid contacts carry the last echo again and must not be added).
  void add_echo(double x, double y);
  bool has_line() const { return has_line_; }
  // [rad] the estimated local direction of the cable, along the echoes' motion.
  double direction() const;
  // Signed distance of (x, y) from the estimated line: positive to starboard of direction(), as
  // cross_track_error() of a leg.
  double offset_of(double x, double y) const;
  // The point of the estimated line nearest (x, y).
  void project(double x, double y, double& px, double& py) const;

 private:
  struct Echo {
    double x, y;
  };
  double baseline_m_, gain_;
  std::deque<Echo> window_;  // oldest first; the oldest is the newest's baseline partner
  bool has_line_ = false;
  double ux_ = 1, uy_ = 0;  // the filtered direction, a unit vector
  double cx_ = 0, cy_ = 0;  // centroid of the window when the direction was last updated
};

}  // namespace auv::guidance
