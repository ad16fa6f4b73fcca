// Sees a sustained oscillation in one signal (the rudder, the heading error) from its turning points.
// A limit cycle is what a lightly damped or mismatched loop flies instead of settling: the rudder
// swinging between its limits, the heading weaving about the reference. A transient that decays,
// or a few waypoint turns, is not one. Pure computation: samples in, a verdict out.
#pragma once

#include <cstddef>
#include <deque>

namespace auv::recorder {

struct OscillationParams {
  double min_swing = 10;             // peak to peak [signal units] a half cycle must reach: the hysteresis
  int min_periods = 3;               // full periods (2 half cycles each) before it counts as sustained
  double max_period_s = 60;          // slower swings are manoeuvres, not a limit cycle
  double min_amplitude_ratio = 0.6;  // smallest over largest half cycle: a decaying transient is below
};

class OscillationDetector {
 public:
  explicit OscillationDetector(const OscillationParams& p) : p_(p) {}
  // One sample at time t [s], in time order.
  void add(double t, double value);
  // Whether the signal is in a sustained oscillation now: the last 2 * min_periods half cycles
  // each swung at least min_swing, each within half of max_period_s, none much smaller than the
  // largest (not decaying), and the last turning point is no older than half of max_period_s.
  bool sustained() const { return sustained_; }
  // Of the half cycles that decided sustained(): half the mean peak-to-peak, and the mean period.
  double amplitude() const { return amplitude_; }
  double period_s() const { return period_s_; }

 private:
  struct TurningPoint {
    double t, value;
  };
  void turning_point(double t, double value);
  void judge(double now);

  OscillationParams p_;
  int direction_ = 0;  // +1 rising towards a peak, -1 falling towards a trough, 0 not yet known
  double low_ = 0, low_t_ = 0, high_ = 0, high_t_ = 0;  // extremes since the last turning point
  bool started_ = false;
  std::deque<TurningPoint> points_;
  bool sustained_ = false;
  double amplitude_ = 0, period_s_ = 0;
};

}  // namespace auv::recorder
