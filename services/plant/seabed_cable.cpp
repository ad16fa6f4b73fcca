#include "seabed_cable.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "auv/common/random.hpp"

namespace auv::plant {

CablePolyline::CablePolyline(std::vector<CablePoint> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("a cable needs at least 2 points");
  arc_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double len = std::hypot(points_[i].x_m - points_[i - 1].x_m, points_[i].y_m - points_[i - 1].y_m);
    if (!(len > 0)) throw std::invalid_argument("cable point " + std::to_string(i) + " repeats the one before");
    arc_.push_back(arc_.back() + len);
  }
}

CablePosition CablePolyline::closest(double x, double y) const {
  CablePosition best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double ax = points_[i].x_m, ay = points_[i].y_m;
    const double dx = points_[i + 1].x_m - ax, dy = points_[i + 1].y_m - ay;
    const double len2 = dx * dx + dy * dy;
    const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0);
    const double px = ax + t * dx, py = ay + t * dy;
    const double d = std::hypot(x - px, y - py);
    if (d < best.distance) best = {arc_[i] + t * (arc_[i + 1] - arc_[i]), px, py, d};
  }
  return best;
}

std::optional<CablePosition> CablePolyline::at(double s) const {
  if (s < 0 || s > length()) return std::nullopt;
  // The segment holding s: the last point whose arc length is at most s (the last segment at the end).
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()) - 1, points_.size() - 2);
  const double t = (s - arc_[i]) / (arc_[i + 1] - arc_[i]);
  CablePosition p;
  p.s = s;
  p.x = points_[i].x_m + t * (points_[i + 1].x_m - points_[i].x_m);
  p.y = points_[i].y_m + t * (points_[i + 1].y_m - points_[i].y_m);
  return p;
}

CableSonar::CableSonar(const TargetParams& p)
    : p_(p), cable_(p.cable), last_x_(p.cable.front().x_m), last_y_(p.cable.front().y_m) {}

Contact CableSonar::ping(std::uint64_t seq, double true_x, double true_y, double nav_x, double nav_y) {
  // Every draw is made on every ping, echo or not, so the noise of one tick never depends on the
  // geometry of another.
  Random rng(Random::mix(p_.seed, seq));
  const bool missed = rng.uniform() < p_.miss_probability;
  const double noise_x = p_.echo_noise_m * rng.normal();
  const double noise_y = p_.echo_noise_m * rng.normal();

  const CablePosition nearest = cable_.closest(true_x, true_y);
  const std::optional<CablePosition> echo = cable_.at(nearest.s + p_.lookahead_m);
  Contact c;
  c.valid = echo && !missed && std::hypot(echo->x - true_x, echo->y - true_y) <= p_.sonar_range_m;
  if (c.valid) {
    last_x_ = echo->x + (nav_x - true_x) + noise_x;
    last_y_ = echo->y + (nav_y - true_y) + noise_y;
  }
  c.x = last_x_;
  c.y = last_y_;
  c.range = std::hypot(c.x - nav_x, c.y - nav_y);
  c.bearing = std::atan2(c.y - nav_y, c.x - nav_x);
  return c;
}

}  // namespace auv::plant
