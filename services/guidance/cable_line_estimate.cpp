#include "cable_line_estimate.hpp"

#include <cmath>

namespace auv::guidance {

namespace {
// Echoes kept at most while none is a baseline away from the newest (the echo standing still
// while the vehicle closes on the cable head-on): 200 s at 2 Hz.
constexpr std::size_t kMaxWindow = 400;
}  // namespace

void CableLineEstimate::add_echo(double x, double y) {
  window_.push_back({x, y});
  if (window_.size() > kMaxWindow) window_.pop_front();
  // The newest echo's partner: the most recent older echo at least a baseline away from it.
  std::size_t partner = window_.size();
  for (std::size_t i = window_.size() - 1; i-- > 0;) {
    if (std::hypot(x - window_[i].x, y - window_[i].y) >= baseline_m_) {
      partner = i;
      break;
    }
  }
  if (partner == window_.size()) return;  // no baseline yet: the estimate stays as it was
  window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(partner));

  const double dx = x - window_.front().x, dy = y - window_.front().y;
  const double len = std::hypot(dx, dy);
  const double rx = dx / len, ry = dy / len;
  if (!has_line_) {
    ux_ = rx;
    uy_ = ry;
  } else {
    const double fx = (1 - gain_) * ux_ + gain_ * rx, fy = (1 - gain_) * uy_ + gain_ * ry;
    const double norm = std::hypot(fx, fy);
    if (norm > 1e-9) {  // zero only for a raw direction exactly reversed at gain 0.5: keep the old one
      ux_ = fx / norm;
      uy_ = fy / norm;
    }
  }
  double sx = 0, sy = 0;
  for (const Echo& e : window_) {
    sx += e.x;
    sy += e.y;
  }
  cx_ = sx / static_cast<double>(window_.size());
  cy_ = sy / static_cast<double>(window_.size());
  has_line_ = true;
}

double CableLineEstimate::direction() const { return std::atan2(uy_, ux_); }

double CableLineEstimate::offset_of(double x, double y) const { return -(x - cx_) * uy_ + (y - cy_) * ux_; }

void CableLineEstimate::project(double x, double y, double& px, double& py) const {
  const double along = (x - cx_) * ux_ + (y - cy_) * uy_;
  px = cx_ + along * ux_;
  py = cy_ + along * uy_;
}

}  // namespace auv::guidance
