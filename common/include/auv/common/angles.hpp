// Angle helpers: wrapping to (-pi, pi] and degree/radian conversion.
#pragma once

#include <cmath>

namespace auv {

constexpr double kPi = 3.14159265358979323846;

constexpr double deg2rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad2deg(double rad) { return rad * (180.0 / kPi); }

// Wraps an angle to (-pi, pi]. -pi maps to +pi so every heading has exactly one representation.
inline double wrap_pi(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Smallest signed difference a - b, wrapped to (-pi, pi].
inline double angle_diff(double a_rad, double b_rad) { return wrap_pi(a_rad - b_rad); }

}  // namespace auv
