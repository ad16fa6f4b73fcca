#include "current_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace auv::guidance {

CurrentEstimate::CurrentEstimate(double filter_s, double period_s)
    : period_s_(period_s),
      gain_(std::min(1.0, period_s / filter_s)),
      settle_samples_(static_cast<std::uint64_t>(std::ceil(filter_s / period_s))) {}

void CurrentEstimate::update(std::uint64_t seq, double x, double y, double psi, double u, double v) {
  // Body to earth: the water velocity in north / east.
  const double wx = u * std::cos(psi) - v * std::sin(psi);
  const double wy = u * std::sin(psi) + v * std::cos(psi);
  if (have_last_ && seq == last_seq_ + 1) {
    // Over the period the vehicle moved (dx, dy) over the ground and, through the water, about the
    // mean of the two samples' water velocities times T (trapezoid); the rest is the current's.
    const double gx = (x - last_x_) / period_s_ - 0.5 * (wx + last_wx_);
    const double gy = (y - last_y_) / period_s_ - 0.5 * (wy + last_wy_);
    ++samples_;
    const double gain = std::max(gain_, 1.0 / static_cast<double>(samples_));
    cx_ += gain * (gx - cx_);
    cy_ += gain * (gy - cy_);
  }
  have_last_ = true;
  last_seq_ = seq;
  last_x_ = x, last_y_ = y, last_wx_ = wx, last_wy_ = wy;
}

double CurrentEstimate::speed() const { return std::hypot(cx_, cy_); }
double CurrentEstimate::direction() const { return std::atan2(cy_, cx_); }

CourseSolution solve_course(double chi, double speed_through_water, double current_north, double current_east) {
  CourseSolution s;
  const double along = current_north * std::cos(chi) + current_east * std::sin(chi);
  s.cross = -current_north * std::sin(chi) + current_east * std::cos(chi);
  const double U = std::max(speed_through_water, 1e-6);
  if (std::abs(s.cross) >= U) {
    // The current across is at least the vehicle's speed: no heading holds the course. The best
    // made good along it is with the vehicle square across, against the current's part across.
    s.heading = chi;
    s.speed_made_good = along;
    return s;
  }
  const double crab = std::asin(s.cross / U);  // heading to port of chi for a current to starboard
  s.heading = chi - crab;
  s.speed_made_good = U * std::cos(crab) + along;
  s.feasible = s.speed_made_good > 0;
  return s;
}

}  // namespace auv::guidance
