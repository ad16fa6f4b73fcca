// The mission configuration: one YAML mission file (plus the vehicle and yaw-model files it names),
// read strictly by every process so that all of them fly the same mission.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace auv {

enum class ClockMode { kLockstep, kRealtime };

// Hydrodynamic data of a vehicle in the prime (non-dimensional) system of Healey & Lienard / MSS.
struct VehicleParams {
  std::string name;
  std::string source;
  double length_m = 0;
  double rho_kgpm3 = 0;
  double g_mps2 = 0;
  double weight_n = 0;
  double zg_m = 0;  // centre of gravity below the centre of buoyancy (origin)
  double ix_kgm2 = 0;
  double iz_kgm2 = 0;
  double ixz_kgm2 = 0;   // product of inertia
  double speed_mps = 0;  // surge speed through the water: held (linear plant), equilibrium (nonlinear)
  struct Prime {
    double yvdot, yrdot, ypdot, nvdot, nrdot, npdot, kvdot, krdot, kpdot;
    double yv, yr, yp, nv, nr, np, kv, kr, kp;
    double ydr, ndr, kdr;  // per rad of the steering command (all surfaces together)
  } prime{};
  int steering_surfaces = 1;           // surfaces driven by the one command (the bow canards)
  double rudder_limit_rad = 0;         // mechanical travel, each side
  double rudder_rate_limit_radps = 0;  // slew rate of the actuator
  // What the nonlinear plant (services/plant/nps_auv_dynamics.hpp) needs beyond prime: vehicle file
  // section nonlinear, optional (absent: the vehicle can fly the linear plant only).
  struct Nonlinear {
    double xudot, xvv, xrr, xvr, xvp, xpp, xpr;  // prime surge derivatives
    double xrdr, xvdr, xdrdr;                    // prime surge, with the steering command
    double kpn;                                  // prime roll damping of the propeller (times its epsilon)
    double ixy_kgm2, iyz_kgm2;                   // the other products of inertia (ixz_kgm2 above)
    double cdy, hx_m;                            // cross-flow drag: coefficient, average section height
    double cd0;                                  // propulsion: Xprop' = cd0 (|eta| eta - 1)
    double advance_m_per_rad;                    // eta = advance n / u, n the shaft speed [rad/s]
    double thrust_ct;                            // thrust constant of the propeller's epsilon
  };
  std::optional<Nonlinear> nonlinear;
};

// The identified 2-state yaw model of paper Eq. 19: [psi r]' = [a b; c d][psi r] + [e f]' u.
struct YawModelParams {
  double a = 0, b = 1, c = 0, d = 0, e = 0, f = 0;
  double speed_mps = 0;  // the speed it was derived or identified at
  std::string produced_by;
};

struct Waypoint {
  double x_m = 0;
  double y_m = 0;
};

// What the sonar target is. fleeing_point: the paper's Eq. 21 point moving at a constant velocity
// (the paper's world, kept exactly as it was). cable: a polyline lying on the seabed
// (services/plant/seabed_cable.hpp).
enum class TargetKind { kFleeingPoint, kCable };

struct CablePoint {
  double x_m = 0;
  double y_m = 0;
};

// The target: the latest sonar echo of the cable.
struct TargetParams {
  bool enabled = false;
  // fleeing_point: the echo moves as paper Eq. 21.
  double x0_m = 0, y0_m = 0;
  double speed_mps = 0;
  double heading_rad = 0;
  double sonar_range_m = 0;  // no echo beyond this range (both kinds)
  TargetKind kind = TargetKind::kFleeingPoint;
  // cable: the echo is the cable's point lookahead_m along the cable ahead of its point closest to
  // the vehicle, so it stays tied to where the vehicle is along the cable.
  std::vector<CablePoint> cable;  // at least 2 points, no zero-length segment
  double lookahead_m = 0;
  double echo_noise_m = 0;      // standard deviation of the echo position, on x and on y
  double miss_probability = 0;  // of a ping that returns no echo, in [0, 1)
  std::uint64_t seed = 0;       // the sonar's own random streams (one per tick)
};

// Sea current, constant and irrotational, in the earth frame.
struct CurrentParams {
  double speed_mps = 0;
  double direction_rad = 0;  // direction the water flows towards, clockwise from north (+y = 90 deg)
};

struct NoiseParams {
  bool enabled = false;
  std::uint64_t seed = 0;
  double position_m = 0;  // standard deviations of the measurement noise
  double heading_rad = 0;
  double yaw_rate_radps = 0;
  // The position error's correlation time [s]: 0 white (a fresh error every sample); above, a
  // first-order Gauss-Markov drift of standard deviation position_m, as an aided INS wanders
  // (its output is smooth from one sample to the next; its error changes over minutes).
  double position_correlation_s = 0;
  double sample_period_s = 0.5;  // the mission's T, at which the drift is sampled
};

// What the plant integrates: the linear paper Eq. 17 model at the constant surge speed, or the
// nonlinear NPS AUV (surge dynamics, cross-flow drag; services/plant/nps_auv_dynamics.hpp).
enum class PlantModel { kLinear, kNonlinear };

struct PlantParams {
  PlantModel model = PlantModel::kLinear;
  double x0_m = 0, y0_m = 0, psi0_rad = 0;
  int inner_steps = 10;  // RK4 steps per sample period
  CurrentParams current;
  TargetParams target;
  NoiseParams noise;
};

// pure_pursuit: psi_ref = k * lambda (paper Eq. 3). png: true proportional navigation,
// psi_ref rate = N * lambda rate. waypoints: follow a list of waypoints (steering below).
enum class GuidanceLaw { kPurePursuit, kPng, kWaypoints };

// How waypoint legs are flown: pursuit of the active waypoint (the paper), or Fossen's
// line-of-sight path following along the leg, with or without integral action (ILOS).
enum class Steering { kPursuit, kLos, kIlos };

struct GuidanceParams {
  GuidanceLaw law = GuidanceLaw::kPurePursuit;
  double navigation_constant = 1;  // k of paper Eq. 3 (pure pursuit), N (png)
  double bias_m = 0;               // added to h (Eq. 4): the vehicle settles at y_target + bias
  int bias_after_samples = 0;
  std::vector<Waypoint> waypoints;
  double acceptance_radius_m = 0;  // circle of acceptance
  Steering steering = Steering::kPursuit;
  double lookahead_m = 20;  // LOS / ILOS lookahead distance Delta
  double ilos_kappa = 1;    // ILOS integral gain
  // Waypoints: the current as guidance estimates it (services/guidance/current_estimate.hpp),
  // from the track over the ground and the speed through the water. Absent (the paper): none.
  struct CurrentWatch {
    bool enabled = false;
    double filter_s = 30;                  // the estimate's time constant
    bool compensate = true;                // fly the heading that makes good the steering's course
    double min_speed_made_good_mps = 0.1;  // a leg made good slower than this is unreachable
    double unreachable_abort_s = 60;       // unreachable for longer: the mission is aborted
  } current;
  double speed_through_water_mps = 0;  // the vehicle's (its speed_mps)
  // Waypoints steered by LOS / ILOS: how many ticks ahead to preview the reference (the MPC's
  // prediction horizon when mpc.reference_preview; 0: none).
  int preview_ticks = 0;
  // Pursuit laws. What the echo is of (plant.target.kind): for a cable the bias is applied
  // perpendicular to the cable's direction, which guidance estimates from its echoes
  // (services/guidance/cable_line_estimate.hpp).
  TargetKind target_kind = TargetKind::kFleeingPoint;
  double cable_direction_baseline_m = 15;    // a direction comes from echoes at least this far apart
  double cable_direction_filter_gain = 0.1;  // first-order filter of that direction, per valid echo
  // No valid contact for longer than this: a warning (echo_lost), then an abort of the mission.
  double echo_lost_warn_s = 5;
  double echo_lost_abort_s = 30;
};

enum class SolverKind { kGa, kQp };

// How an individual (the Hc rudder moves) is written: binary, the paper's "encoded strings" (each
// move a bits_per_gene-bit code over [-u_max, u_max], optionally Gray-coded, the string their
// concatenation), or real (each move a double).
enum class GaEncoding { kBinary, kReal };
// Parent selection: roulette wheel (RWS) or stochastic universal sampling (SUS), the paper's two,
// on a fitness made from the cost; or binary tournament on the cost.
enum class GaSelection { kRoulette, kSus, kTournament };
// The wheel's fitness from the cost J of Eq. 16: 1 / J (inverse), or worst J of the generation - J
// (window).
enum class GaFitness { kInverse, kWindow };

// The defaults are the shipped missions' GA; Table 1 gives population, generations and the two
// probabilities.
struct GaParams {
  int population = 100;
  int generations = 10;
  double mutation_probability = 0.05;  // binary: per bit; real: per gene (reset uniformly)
  double crossover_probability = 0.1;  // per pair: single-point crossover on the string
  int elites = 1;
  std::uint64_t seed = 1;
  GaEncoding encoding = GaEncoding::kBinary;
  int bits_per_gene = 12;
  bool gray_code = true;
  GaSelection selection = GaSelection::kSus;
  GaFitness fitness = GaFitness::kInverse;  // roulette and sus only
  // The first generation: random (the paper), plus any of these individuals.
  bool seed_hold = true;    // the rudder in place, held over the control horizon
  bool seed_zero = true;    // the rudder neutral over the control horizon
  bool warm_start = false;  // the previous tick's plan shifted one tick (history: a restarted MPC differs)
};

// Offset-free MPC: an estimate of the difference between course over ground and heading (the
// crab angle a current imposes), so the MPC steers the course to the reference, not the heading.
struct OffsetFreeParams {
  bool enabled = false;
  double filter_gain = 0.3;  // first-order estimate update per tick, (0, 1]
};

struct MpcParams {
  SolverKind solver = SolverKind::kGa;
  int prediction_horizon = 5;
  int control_horizon = 3;
  double q = 1;
  double r = 0.5;
  double rudder_limit_rad = 0;
  // The rudder's slew rate as a constraint of the optimisation (|u_j - u_{j-1}| <= rate x T, the
  // first move from the rudder in place), in the GA and in the exact QP; 0: none (Table 1).
  double rudder_rate_limit_radps = 0;
  // Fly the reference guidance previews over the horizon (HeadingReference.psi_ref_preview): a
  // waypoint's turn is seen coming. false: psi_ref held over the horizon (the paper).
  bool reference_preview = false;
  GaParams ga;
  OffsetFreeParams offset_free;
  YawModelParams model;  // at the vehicle's speed
  // mpc.model_schedule: the yaw model by surge speed, model and the schedule's models together,
  // sorted by speed; the MPC interpolates between them at the measured speed through the water.
  // Empty: model at every speed (the paper).
  std::vector<YawModelParams> schedule;
};

// The schedule's model at speed_mps: each of a..f linear in the speed between the two entries
// around it, the end entry's beyond the ends.
YawModelParams scheduled_model(const std::vector<YawModelParams>& schedule, double speed_mps);

// When a mission counts as a success (metrics.json outcome goal_reached). Waypoint missions: every
// waypoint accepted. Cable missions: the offset error held within the tolerance over the last
// hold_s of the mission. Both: a calm vehicle over that last hold_s (no goal on a limit cycle).
struct GoalParams {
  double offset_tolerance_m = 1.0;
  double hold_s = 50.0;
  // Over the last hold_s: how far the rudder command and the heading error (psi - psi_ref) may
  // swing, max - min. A swing, not a magnitude: a steady crab angle in a current is no unrest.
  double rudder_swing_max_rad = 0.1745329251994330;   // 10 deg
  double heading_swing_max_rad = 0.1047197551196598;  // 6 deg
  // A sustained oscillation (recorder/oscillation.hpp) of the rudder or of the heading error:
  // half cycles of at least these peak-to-peak swings, for min_periods periods of at most
  // max_period_s. Seen anywhere: an event; within the last hold_s: the goal is not reached.
  double limit_cycle_rudder_swing_rad = 0.1745329251994330;  // 10 deg
  double limit_cycle_heading_swing_rad = 0.0698131700798;    // 4 deg
  int limit_cycle_periods = 3;
  double limit_cycle_max_period_s = 60.0;
};

struct MissionConfig {
  std::string name;
  std::string file;
  double sample_period_s = 0.5;
  std::uint64_t ticks = 0;  // the sample count: the mission ends at the latest on tick ticks-1
  ClockMode clock = ClockMode::kLockstep;
  std::uint32_t vehicle_id = 1;
  // The loop may not stand still longer than this: the vehicle side ends the mission (aborted)
  // when no command closes a tick for this long, the recorder when no new state comes.
  double stall_timeout_s = 10.0;
  GoalParams goal;
  VehicleParams vehicle;
  PlantParams plant;
  GuidanceParams guidance;
  MpcParams mpc;
};

// Each throws ConfigError (file, key path, reason) on the first problem.
VehicleParams load_vehicle(const std::string& path);
YawModelParams load_yaw_model(const std::string& path);
MissionConfig load_mission(const std::string& path);

const char* to_string(ClockMode c);
const char* to_string(GuidanceLaw g);
const char* to_string(Steering s);
const char* to_string(SolverKind s);
const char* to_string(TargetKind k);  // fleeing_point, cable
const char* to_string(PlantModel p);

}  // namespace auv
