#include "oscillation.hpp"

#include <algorithm>
#include <cmath>

namespace auv::recorder {

void OscillationDetector::add(double t, double x) {
  if (!started_) {
    low_ = high_ = x;
    low_t_ = high_t_ = t;
    started_ = true;
    judge(t);
    return;
  }
  // Turning points with a hysteresis of min_swing: a peak is confirmed once the signal has fallen
  // min_swing below it, a trough once it has risen min_swing above it. Noise smaller than that
  // never makes one.
  const double s = p_.min_swing;
  if (direction_ >= 0 && x > high_) high_ = x, high_t_ = t;
  if (direction_ <= 0 && x < low_) low_ = x, low_t_ = t;
  if (direction_ == 0) {
    if (x - low_ >= s) {
      turning_point(low_t_, low_);
      direction_ = 1, high_ = x, high_t_ = t;
    } else if (high_ - x >= s) {
      turning_point(high_t_, high_);
      direction_ = -1, low_ = x, low_t_ = t;
    }
  } else if (direction_ > 0 && high_ - x >= s) {
    turning_point(high_t_, high_);
    direction_ = -1, low_ = x, low_t_ = t;
  } else if (direction_ < 0 && x - low_ >= s) {
    turning_point(low_t_, low_);
    direction_ = 1, high_ = x, high_t_ = t;
  }
  judge(t);
}

void OscillationDetector::turning_point(double t, double value) {
  points_.push_back({t, value});
  const std::size_t keep = static_cast<std::size_t>(2 * p_.min_periods + 1);
  while (points_.size() > keep) points_.pop_front();
}

void OscillationDetector::judge(double now) {
  sustained_ = false;
  const std::size_t need = static_cast<std::size_t>(2 * p_.min_periods + 1);
  if (points_.size() < need) return;
  const double half_period_max = 0.5 * p_.max_period_s;
  if (now - points_.back().t > half_period_max) return;  // it has stopped swinging
  double smallest = INFINITY, largest = 0, sum = 0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (points_[i].t - points_[i - 1].t > half_period_max) return;
    const double swing = std::abs(points_[i].value - points_[i - 1].value);
    smallest = std::min(smallest, swing);
    largest = std::max(largest, swing);
    sum += swing;
  }
  if (smallest < p_.min_amplitude_ratio * largest) return;  // decaying (or growing into one: not yet steady)
  const double halves = static_cast<double>(points_.size() - 1);
  sustained_ = true;
  amplitude_ = 0.5 * sum / halves;
  period_s_ = 2.0 * (points_.back().t - points_.front().t) / halves;
}

}  // namespace auv::recorder
