// The target of kind cable: a polyline lying still on the seabed, and the sonar that sees it.
// Pure computation: no DDS, no clock, no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "plant_core.hpp"

namespace auv::plant {

// A point of the cable, by its arc length from the cable's first point.
struct CablePosition {
  double s = 0;         // [m] along the cable
  double x = 0, y = 0;  // [m] earth frame
  double distance = 0;  // [m] from the point asked about (closest() only)
};

class CablePolyline {
 public:
  // At least 2 points and no zero-length segment (load_mission checks the same, naming the key):
  // throws std::invalid_argument otherwise.
  explicit CablePolyline(std::vector<CablePoint> points);
  double length() const { return arc_.back(); }
  // The cable's point closest to (x, y). Where two are equally close (a vehicle on the bisector
  // inside a bend) the one nearer the cable's start wins, so the answer is unique.
  CablePosition closest(double x, double y) const;
  // The point s metres along the cable; none before its start or beyond its end.
  std::optional<CablePosition> at(double s) const;

 private:
  std::vector<CablePoint> points_;
  std::vector<double> arc_;  // arc length at each point: arc_[0] = 0, arc_.back() = length
};

// The sonar of a seabed cable. The echo is the cable's point lookahead_m along the cable ahead of
// the point closest to the vehicle: it is tied to where the vehicle is along the cable, so a
// current can no more run it away than it can move the cable (the fleeing point of Eq. 21 can be
// overtaken or left behind). No echo when that point lies beyond the cable's end or farther than
// sonar_range_m from the vehicle, or when the ping is missed.
class CableSonar {
 public:
  explicit CableSonar(const TargetParams& p);
  // The ping of tick seq. (true_x, true_y) is where the vehicle is, which decides what the sonar
  // sees; (nav_x, nav_y) where its navigation says it is. The sonar measures the echo relative to
  // the vehicle, so the echo's earth position carries the navigation error, as on a real vehicle.
  // Each tick draws from its own random stream (seed mixed with seq), so asking again for the same
  // tick (the plant re-sends tick 0 during its start-up) gives the same contact.
  Contact ping(std::uint64_t seq, double true_x, double true_y, double nav_x, double nav_y);
  const CablePolyline& cable() const { return cable_; }

 private:
  TargetParams p_;
  CablePolyline cable_;
  double last_x_, last_y_;  // the last echo: what an invalid contact carries
};

}  // namespace auv::plant
