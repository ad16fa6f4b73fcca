// The identification experiment on the plant: the plant core (the VehicleSimulator that auv_plant and
// auv_sim run) driven open loop by a command sequence from the mission's initial state, with heading
// and yaw rate sampled at the mission's sample period as the plant would publish them.
// Pure computation: no I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "auv/common/angles.hpp"
#include "auv/common/mission_config.hpp"
#include "yaw_identification.hpp"

namespace auv::identify {

// The defaults of auv_identify, and why (numbers from the NPS AUV at 1.5 m/s, cable_tracking):
//  samples 2000 = 1000 s at 2 Hz: some 300 time constants of the yaw rate (about 3-4.5 s), so the
//    random error of the fit is small (d and f vary by about +-1 % and +-0.4 % over seeds 1..10).
//  amplitude +-2 deg: the plant's actuator is rate limited (20 deg/s), so each reversal of the PRBS
//    takes 2 A / 20 deg/s = 0.2 s, 40 % of a sample period, and the fitted model absorbs that lag
//    (the nonlinearity makes the fit amplitude dependent: d = -0.336, -0.313, -0.252, -0.180 1/s at
//    1, 2, 5, 10 deg). 2 deg keeps the fit close to the linear dynamics of Eq. 17 (d = -0.349 with
//    the rate limit removed) while giving 4 times the signal-to-noise of 1 deg (equation-error
//    least squares is biased by yaw-rate noise as var(noise)/var(r)). Of the models fitted at 1, 2,
//    5 deg (hold 4) and 10 deg (hold 16), it gave the smallest 5-step (MPC horizon) heading
//    prediction error on a closed-loop auv_sim cable_tracking run: 0.14 deg, against 0.17, 0.25,
//    0.40 deg, and 0.38 deg for the Nomoto model.
//  hold >= 4 samples (2 s): the PRBS power is flat up to about 0.15 Hz and falls to zero at 0.5 Hz,
//    covering the yaw dynamics (poles at 0.15 and 0.55 rad/s) and the MPC horizon (Hp T = 2.5 s);
//    longer holds weight the low frequencies (the fitted steady turn rate tends to Nomoto's K).
struct ExperimentSpec {
  std::size_t samples = 2000;
  double amplitude_rad = deg2rad(2.0);
  int min_hold_samples = 4;
  std::uint64_t seed = 1;
};

struct PlantRecord {
  YawRecord record;      // psi (wrapped, as published), r, and the command u
  int rate_limited = 0;  // periods at whose end the actuator had not reached the command
  int saturated = 0;     // periods whose command exceeded the travel
};

// Runs mission.vehicle / mission.plant (initial state, current, RK4 inner steps, rudder limits;
// sensor noise as in mission.plant.noise but seeded with noise_seed) open loop: u[k] is held over
// [kT, (k+1)T), psi[k] and r[k] are measured at kT, T = mission.sample_period_s.
PlantRecord record_open_loop(const MissionConfig& mission, const std::vector<double>& u, std::uint64_t noise_seed);

// The PRBS of spec (prbs.hpp) through record_open_loop, noise seeded by the mission's noise seed.
PlantRecord run_experiment(const MissionConfig& mission, const ExperimentSpec& spec);

// The true yaw rate of the plant at t = kT, k = 0..samples-1, after a step of the command to u at
// t = 0 from the mission's initial state (no noise).
std::vector<double> plant_step_response_r(const MissionConfig& mission, double u, std::size_t samples);

// The Nomoto-derived model of vehicle-models.md 2b (as config/models/nps_auv_u1_5.yaml):
// a = 0, b = 1, c = 0, d = -1/T, e = 0, f = K/T of nomoto_from_sway_yaw at the vehicle's speed.
YawModelParams nomoto_yaw_model(const VehicleParams& vehicle);

}  // namespace auv::identify
