// The mission configuration: one YAML mission file (plus the vehicle and yaw-model files it names),
// read strictly by every process so that all of them fly the same mission.
#pragma once

#include <cstdint>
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
  double zg_m = 0;      // centre of gravity below the centre of buoyancy (origin)
  double ix_kgm2 = 0;
  double iz_kgm2 = 0;
  double ixz_kgm2 = 0;  // product of inertia
  double speed_mps = 0; // surge speed through the water, held by the speed controller
  struct Prime {
    double yvdot, yrdot, ypdot, nvdot, nrdot, npdot, kvdot, krdot, kpdot;
    double yv, yr, yp, nv, nr, np, kv, kr, kp;
    double ydr, ndr, kdr;  // per rad of the steering command (all surfaces together)
  } prime{};
  int steering_surfaces = 1;          // surfaces driven by the one command (the bow canards)
  double rudder_limit_rad = 0;        // mechanical travel, each side
  double rudder_rate_limit_radps = 0; // slew rate of the actuator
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

// The "fleeing" target: the latest sonar echo of the cable, moving as paper Eq. 21.
struct TargetParams {
  bool enabled = false;
  double x0_m = 0, y0_m = 0;
  double speed_mps = 0;
  double heading_rad = 0;
  double sonar_range_m = 0;  // no echo beyond this range
};

// Sea current, constant and irrotational, in the earth frame.
struct CurrentParams {
  double speed_mps = 0;
  double direction_rad = 0;  // direction the water flows towards, clockwise from north (+y = 90 deg)
};

struct NoiseParams {
  bool enabled = false;
  std::uint64_t seed = 0;
  double position_m = 0;   // standard deviations of the measurement noise
  double heading_rad = 0;
  double yaw_rate_radps = 0;
};

struct PlantParams {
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
  double lookahead_m = 20;         // LOS / ILOS lookahead distance Delta
  double ilos_kappa = 1;           // ILOS integral gain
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
  double mutation_probability = 0.05;   // binary: per bit; real: per gene (reset uniformly)
  double crossover_probability = 0.1;   // per pair: single-point crossover on the string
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
  GaParams ga;
  OffsetFreeParams offset_free;
  YawModelParams model;
};

// When a mission counts as a success (metrics.json outcome goal_reached). Waypoint missions: every
// waypoint accepted. Cable missions: the offset error held within the tolerance over the last
// hold_s of the mission.
struct GoalParams {
  double offset_tolerance_m = 1.0;
  double hold_s = 50.0;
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

}  // namespace auv
