// The vehicle simulation core: Eq. 17 dynamics or the nonlinear NPS AUV (plant.model), kinematics
// with sea current, the steering actuator (saturation and rate limit), the Eq. 21 target and its
// sonar contact, and the rudder failsafe.
// Pure computation: no DDS, no clock, no I/O.
#pragma once

#include <cstdint>
#include <optional>

#include "auv/common/lateral_model.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/random.hpp"
#include "nps_auv_dynamics.hpp"

namespace auv::plant {

struct VehicleTruth {
  double t = 0;                       // [s] mission time
  double x = 0, y = 0;                // [m] earth frame (north, east)
  Vector5 lateral = Vector5::Zero();  // [v r psi p phi], v relative to the water, psi unwrapped
  double rudder = 0;                  // [rad] actual steering deflection
  double u = 0;        // [m/s] surge through the water: the vehicle's speed (linear), dynamic (nonlinear)
  double psi() const;  // wrapped to (-pi, pi]
};

// What one sample period did to the actuator, for the status flags.
struct StepReport {
  bool saturated = false;     // the command asked for more than the travel limit
  bool rate_limited = false;  // the actuator had not reached the command at the end of the period
};

class VehicleSimulator {
 public:
  VehicleSimulator(const VehicleParams& vehicle, const PlantParams& plant);
  const VehicleTruth& truth() const { return truth_; }
  const LateralModel& model() const { return model_; }
  // Holds the command over one sample period [s], integrating with fixed RK4 inner steps.
  StepReport step(double rudder_command_rad, double period_s);

 private:
  // One RK4 step of h [s] of the plant's model, the rudder at delta [rad].
  void linear_step(double delta, double h);
  void nonlinear_step(double delta, double h);

  VehicleParams vehicle_;
  PlantParams plant_;
  LateralModel model_;
  std::optional<NpsAuvModel> nonlinear_;  // plant.model nonlinear
  VehicleTruth truth_;
  double current_x_, current_y_;  // [m/s] earth-frame current
};

// The "fleeing" target of paper Eq. 21 and what the sonar reports of it.
struct Contact {
  double x = 0, y = 0;  // [m] the echo (the last one when not valid)
  bool valid = false;
  double range = 0;    // [m]
  double bearing = 0;  // [rad] earth frame
};

class TargetModel {
 public:
  explicit TargetModel(const TargetParams& p) : p_(p), last_x_(p.x0_m), last_y_(p.y0_m) {}
  double x(double t) const;
  double y(double t) const;
  // The echo seen from (vx, vy) at time t: valid within the sonar range.
  Contact contact(double t, double vx, double vy);

 private:
  TargetParams p_;
  double last_x_, last_y_;
};

// Measurement noise on what the plant publishes (not on the truth it integrates).
struct Measurement {
  double x, y, psi, r;
};
class MeasurementNoise {
 public:
  explicit MeasurementNoise(const NoiseParams& p) : p_(p), rng_(p.seed) {}
  // One measurement per sample period, in time order (the position drift advances one period).
  Measurement measure(const VehicleTruth& t);

 private:
  NoiseParams p_;
  Random rng_;
  bool drift_started_ = false;
  double drift_x_ = 0, drift_y_ = 0;  // position_correlation_s > 0: the position error [m]
};

// What the plant applies when a tick's rudder command is missing: hold the last command while it is
// younger than the deadline, then neutral with the failsafe flag, until commands return.
// One source of commands per vehicle: the vehicle side applies the commands of one writer of
// auv/rudder, the first whose command it took; another writer's are rejected (counted) while that
// one lives. When it is gone (its liveliness lost, unmatched: an MPC restarted), the node releases
// it and the next writer to answer takes over.
class CommandSource {
 public:
  // Whether commands of this writer may be applied (locks onto it when none is locked).
  bool admits(std::uint64_t writer) {
    if (!locked_) locked_ = writer;
    return *locked_ == writer;
  }
  void release() { locked_.reset(); }
  std::optional<std::uint64_t> locked() const { return locked_; }

 private:
  std::optional<std::uint64_t> locked_;
};

// Which command flew over a period, for VehicleState.applied_seq / applied_writer.
struct AppliedCommand {
  std::uint64_t seq = 0;
  std::uint64_t writer = 0;
  bool none = true;  // the failsafe put the rudder to neutral: no command flew
};

class RudderFailsafe {
 public:
  // deadline_s: the rudder reader's deadline (QoS); period_s: the sample period.
  RudderFailsafe(double deadline_s, double period_s);
  struct Decision {
    double command = 0;
    bool failsafe = false;
  };
  // Call once per tick: received tells whether this tick's command arrived, command is its value.
  Decision decide(bool received, double command);
  // Which command the last decision applied: the one received, the one held, or none (neutral).
  // received/seq/writer describe this tick's command as given to decide.
  AppliedCommand applied(bool received, std::uint64_t seq, std::uint64_t writer, const Decision& d);
  std::uint64_t failsafe_ticks() const { return failsafe_ticks_; }

 private:
  int hold_ticks_;  // how many consecutive missing ticks the last command may still be held
  int missing_ = 0;
  double last_ = 0;
  AppliedCommand last_applied_;
  std::uint64_t failsafe_ticks_ = 0;
};

}  // namespace auv::plant
