// The linear analysis of the heading loop: the MPC without its constraints is a linear feedback,
// u = k_psi (psi - psi_ref) + k_r r + k_u u_prev, and closed around the vehicle's linearisation at
// straight flight (paper Eq. 17 at the mission's speed, ZOH at T) it has poles whose magnitude and
// damping say how the loop rings before any limit is reached. The same loop closed around the MPC's
// own yaw model shows what the controller believes. Pure computation: no DDS, no I/O.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "auv/common/mission_config.hpp"

namespace auv::analysis {

// The unconstrained MPC as a feedback law: the first move for a small error, yaw rate and rudder
// in place (the exact QP of the mission's MPC, so horizons, weights and the model are its own).
struct FeedbackGains {
  double k_psi = 0;  // [rad per rad of heading error psi - psi_ref]
  double k_r = 0;    // [rad per rad/s of yaw rate]
  double k_u = 0;    // [rad per rad of the rudder in place]
};
FeedbackGains unconstrained_gains(const MpcParams& mpc, double period_s);

// A discrete closed-loop pole z; s = ln(z) / T its continuous equivalent.
struct Pole {
  std::complex<double> z;
  double magnitude = 0;  // |z|: above 1 grows
  double damping = 1;    // zeta = -Re(s) / |s| (1 for a real positive pole, < 0 growing)
  double period_s = 0;   // 2 pi / Im(s), 0 for a real pole
};
Pole make_pole(std::complex<double> z, double period_s);

struct LoopAnalysis {
  FeedbackGains gains;
  std::vector<Pole> poles;  // of the loop on the vehicle's linearisation, by magnitude (largest first)
  Pole dominant;            // the largest |z|
  Pole least_damped;        // the smallest damping among the oscillating poles (or dominant if none)
  bool stable = false;      // every |z| < 1
  Pole model_dominant;      // the loop on the MPC's own yaw model: its largest |z|
};

// The mission's MPC closed around its vehicle (MissionConfig::vehicle at vehicle.speed_mps).
LoopAnalysis analyse_loop(const MissionConfig& mission);

// What auv_loop_analysis --json prints (one line, no newline): the mission's name, speed, gains,
// stability and the dominant, least damped and model-dominant poles ({re, im, magnitude, damping,
// period_s}), numbers to 10 significant digits, null when not finite.
std::string to_json(const MissionConfig& mission, const LoopAnalysis& a);

}  // namespace auv::analysis
