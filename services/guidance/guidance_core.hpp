// The guidance core: from the vehicle's position and the target (or the waypoints), the reference
// heading. Pure pursuit / true proportional navigation with the paper's bias (cable tracking), and
// waypoint following inside a circle of acceptance, steering by pursuit of the waypoint or by
// Fossen's LOS / integral LOS along the leg. The geometry (LOS angle, leg, cross-track error) is
// shared; the laws differ only in how they turn it into psi_ref. No DDS, no clock, no I/O.
#pragma once

#include <cstdint>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "cable_line_estimate.hpp"
#include "current_estimate.hpp"

namespace auv::guidance {

// Line-of-sight angle of paper Eq. 6, lambda = atan2(h, r), h = dy, r = dx. At zero range there is
// no line of sight: returns fallback (the caller holds its heading).
double los_angle(double dx, double dy, double fallback);

// Signed cross-track error of (x, y) to the leg from (x0, y0) to (x1, y1): positive to the right
// (starboard side) of the leg's direction, as MSS's y_e.
double cross_track_error(double x0, double y0, double x1, double y1, double x, double y);

struct GuidanceInput {
  std::uint64_t seq = 0;
  double x = 0, y = 0;  // [m] vehicle position
  double psi = 0;       // [rad] vehicle heading
  double u = 0, v = 0;  // [m/s] surge and sway through the water
  bool target_valid = false;
  double target_x = 0, target_y = 0;  // [m] the latest echo
};

enum class Mode : std::uint32_t { kPursuit = 0, kPursuitBiased = 1, kWaypoint = 2, kHold = 3 };

struct GuidanceOutput {
  double psi_ref = 0;  // [rad] (-pi, pi]
  Mode mode = Mode::kHold;
  double los_angle = 0;     // [rad]
  int waypoint_index = -1;  // active waypoint, -1 when not following waypoints
  int waypoints_reached = 0;
  double cross_track = 0;  // [m] to the active leg, or (fleeing point) y - (y_target + bias), or
                           // (seabed cable) the offset from the estimated cable line - bias
  bool mission_complete = false;
  // Set on the tick a waypoint is accepted: its index and the distance to it then [m].
  int accepted_waypoint = -1;
  double accepted_distance = 0;
  // Waypoints with guidance.current: the active leg cannot be made good in the current as
  // estimated (its part across the leg at or above the vehicle's speed, or too little left
  // along it): the heading is then held into the current. What the estimate and the leg say:
  bool leg_unreachable = false;
  bool current_settled = false;
  double current_north = 0, current_east = 0;  // [m/s] the estimate
  double speed_made_good = 0;                  // [m/s] along the active leg, at best
  double current_cross = 0;                    // [m/s] the current's part across the active leg
  // [rad] the reference foreseen for ticks k+1 .. k+preview_ticks (waypoints by LOS / ILOS with
  // preview_ticks): this leg's until the circle of acceptance is reached at the speed made good,
  // then the next leg's course. Empty: none foreseen (no next leg, or no preview).
  std::vector<double> preview;
};

class Guidance {
 public:
  Guidance(const GuidanceParams& params, std::uint64_t mission_ticks, double period_s);
  // One tick. Ticks are expected in order; the result depends only on the inputs seen so far.
  GuidanceOutput step(const GuidanceInput& in);
  int active_waypoint() const { return active_; }
  // What guidance has made of a seabed cable's echoes (kind cable).
  const CableLineEstimate& cable_line() const { return line_; }
  const CurrentEstimate& current() const { return current_; }

 private:
  GuidanceOutput pursuit(const GuidanceInput& in);
  GuidanceOutput cable_pursuit(const GuidanceInput& in);
  GuidanceOutput waypoints(const GuidanceInput& in);
  void make_good_in_current(double path, GuidanceOutput& out);
  void preview_turn(const GuidanceInput& in, double path, GuidanceOutput& out) const;
  // The pursuit laws' turn towards an aim point at (r, h) from the vehicle (Eq. 5, 4): the LOS
  // angle and psi_ref into out.
  void steer_to(double r, double h, GuidanceOutput& out);
  // kind cable, steering ilos: integral LOS along the offset line towards the aim point; false
  // (out untouched) when the aim point is not ahead along the line.
  bool ilos_on_cable(const GuidanceInput& in, double cable_dir, double aim_x, double aim_y, GuidanceOutput& out);

  GuidanceParams p_;
  std::uint64_t ticks_;
  double period_s_;
  int active_ = 0;  // waypoint being steered to
  bool have_ref_ = false;
  double last_ref_ = 0;
  bool have_los_ = false;
  double last_los_ = 0;             // PNG: the LOS angle of the previous tick
  double ilos_int_ = 0;             // ILOS: integral state of the active leg, or of the cable's offset line [m]
  double leg_x0_ = 0, leg_y0_ = 0;  // start of the active leg
  CableLineEstimate line_;          // kind cable: the cable line seen so far
  CurrentEstimate current_;         // waypoints with guidance.current
  bool unreachable_ = false;        // the active leg found unreachable (left with hysteresis)
  bool have_echo_ = false;          // kind cable: a valid echo seen, the last at tick last_echo_seq_
  std::uint64_t last_echo_seq_ = 0;
  bool holding_without_line_ = false;  // kind cable: the bias due, no line yet, since tick hold_since_
  std::uint64_t hold_since_ = 0;
  bool done_ = false;
};

}  // namespace auv::guidance
