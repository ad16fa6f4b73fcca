// Least-squares identification of the 2-state yaw model of paper Eq. 19,
//   [psi r]' = [a b; c d] [psi r] + [e f]' u,
// from sampled data (heading psi, yaw rate r, steering command u held over each sample period T).
// Pure computation on Eigen: no I/O, no clock.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "yaw_model.hpp"

namespace auv::identify {

// One identification record at sample period T: psi[k] and r[k] measured at t = kT, u[k] the
// command held over [kT, (k+1)T). All three have the same length; the last u is not used.
// psi may be wrapped to (-pi, pi]: the fit unwraps it.
struct YawRecord {
  double period_s = 0;
  std::vector<double> psi;  // [rad]
  std::vector<double> r;    // [rad/s]
  std::vector<double> u;    // [rad]
};

// Which parameters of Eq. 19 are fitted.
//  kFull:    all six, a..f.
//  kYawRate: a = c = 0 and b = 1 fixed (heading is the integral of the yaw rate, the kinematics that
//            the physics gives: paper Eq. 17's third row is psi' = r exactly), d, f and e fitted.
enum class Structure { kFull, kYawRate };
const char* to_string(Structure s);  // "full" | "yaw-rate"
// Parses "full" / "yaw-rate"; returns false for anything else.
bool parse_structure(const std::string& text, Structure* out);

// The default structure: kYawRate, the better conditioned one (measurements in
// yaw_identification.cpp):
//  - conditioning: its regressor [r u] is a column subset of the full one [psi r u], so its
//    condition number is never larger (interlacing of singular values); how much smaller depends on
//    the data: little on an open-loop PRBS record started at heading 0, a lot when the heading sits
//    far from 0 (raw) or on closed-loop data, where the heading column is tied to the command by the
//    controller;
//  - physics: a and c make the model depend on the absolute heading (c psi would be a yaw spring
//    towards north), which no vehicle has; Eq. 19 has no offset term, so the full fit is not even
//    invariant to where the heading origin is, and its a and c soak up heading drift, unmodelled
//    dynamics and (closed loop) the controller's feedback.
constexpr Structure kDefaultStructure = Structure::kYawRate;

// Unwraps a sequence of angles: removes the 2 pi jumps, so consecutive values differ by less than
// pi. The first value is kept.
std::vector<double> unwrap_angles(const std::vector<double>& wrapped);

struct YawFit {
  Structure structure = kDefaultStructure;
  YawModelParams model;            // a..f (speed_mps and produced_by are left to the caller)
  mpc::DiscreteYawModel discrete;  // the fitted model, discretised exactly (ZOH) at T
  std::size_t equations = 0;       // one-step equations used (samples - 1)
  double rms_psi_rad = 0;          // fit residual: RMS one-step prediction error on the record
  double rms_r_radps = 0;
  double condition = 0;      // 2-norm condition number of the regressor, columns scaled
                             // to unit norm (independent of units)
  double condition_raw = 0;  // the same of the regressor as is (rad, rad/s, rad)
};

// Fits Eq. 19 to the record. Throws std::invalid_argument when the record is unusable (sizes,
// fewer than 10 samples, non-finite values, a regressor of deficient rank, i.e. not exciting) and
// std::runtime_error when the fitted discrete model has no real continuous counterpart (an
// eigenvalue of the augmented ZOH matrix on the closed negative real axis).
YawFit fit_yaw_model(const YawRecord& record, Structure structure);

// RMS error of the steps-ahead prediction x[k+steps] by the discrete model from the measured
// x[k] = [psi r] and the commands u[k..k+steps-1], over every k of the record (psi unwrapped).
// steps = 1 gives the one-step fit residual; steps = Hp the error the MPC sees at its horizon.
struct PredictionError {
  double rms_psi_rad = 0;
  double rms_r_radps = 0;
  std::size_t count = 0;
};
PredictionError prediction_error(const mpc::DiscreteYawModel& model, const YawRecord& record, int steps);

// Yaw rate r[k], k = 0..samples-1, of the discrete model after a step of u at k = 0 from rest.
std::vector<double> step_response_r(const mpc::DiscreteYawModel& model, double u, std::size_t samples);

}  // namespace auv::identify
