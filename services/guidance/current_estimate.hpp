// What guidance knows of the sea current: the difference between how the vehicle moves over the
// ground (its navigated position) and through the water (heading, surge and sway), low-pass
// filtered. The vehicle measures both (an INS-DVL navigator gives the track, the DVL's water
// track or the flow model the speed through the water); the current is never told. Pure.
#pragma once

#include <cstdint>

namespace auv::guidance {

class CurrentEstimate {
 public:
  // filter_s: the filter's time constant. A current is steady over minutes; the navigated
  // position's own wander (0.5 m over 300 s) is a few cm/s of apparent current at 30 s.
  CurrentEstimate(double filter_s, double period_s);
  // One navigation sample: position [m], heading [rad], surge and sway through the water [m/s].
  // A gap in the ticks (a sample lost) restarts the difference, not the estimate.
  void update(std::uint64_t seq, double x, double y, double psi, double u, double v);
  // The filter starts as the running mean of the samples (no start value to forget) and becomes
  // the first-order filter once it has a time constant of them: usable for a heading after
  // kUsableS, settled (its noise down to the filter's) after one time constant.
  static constexpr double kUsableS = 10.0;
  bool usable() const { return static_cast<double>(samples_) * period_s_ >= kUsableS; }
  bool settled() const { return samples_ >= settle_samples_; }
  double north() const { return cx_; }  // [m/s] towards +x
  double east() const { return cy_; }   // [m/s] towards +y
  double speed() const;                 // [m/s]
  double direction() const;             // [rad] the way it flows (towards), clockwise from north

 private:
  double period_s_, gain_;
  std::uint64_t settle_samples_;
  bool have_last_ = false;
  std::uint64_t last_seq_ = 0;
  double last_x_ = 0, last_y_ = 0, last_wx_ = 0, last_wy_ = 0;  // the last sample and its water velocity
  std::uint64_t samples_ = 0;
  double cx_ = 0, cy_ = 0;
};

// How a vehicle at speed_through_water makes good a course chi in the current c: the heading that
// cancels the current's part across the course, and the speed then made good along it. Feasible
// when that part across is below the vehicle's speed and the speed along is positive.
struct CourseSolution {
  bool feasible = false;
  double heading = 0;          // [rad] to fly (chi when not feasible)
  double speed_made_good = 0;  // [m/s] along chi over the ground (the best possible when not feasible)
  double cross = 0;            // [m/s] the current's part across chi, positive to starboard of it
};
CourseSolution solve_course(double chi, double speed_through_water, double current_north, double current_east);

}  // namespace auv::guidance
