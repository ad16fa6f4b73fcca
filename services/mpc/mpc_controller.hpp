// The MPC controller core: builds the tick's problem (paper Eq. 16) on the discretised yaw model and
// solves it with the configured solver; the first move is applied (receding horizon). The GA's first
// generation may be seeded with what the tick knows (the rudder in place held, zero) and with the
// previous plan shifted (warm start: history). Beyond the paper: offset-free control of the course
// over ground (a disturbance estimate: the crab angle a current imposes, added to the predicted
// heading, so the vehicle's track, not its heading, follows the reference).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "ga_optimizer.hpp"
#include "mpc_problem.hpp"

namespace auv::mpc {

struct MpcInput {
  std::uint64_t seq = 0;
  double x = 0, y = 0;                  // [m] measured position (the offset-free estimate uses its change)
  double psi = 0;                       // [rad] measured heading
  double r = 0;                         // [rad/s] measured yaw rate
  double u = 0;                         // [m/s] measured surge speed through the water (the speed schedule)
  double psi_ref = 0;                   // [rad] reference heading of the same tick
  std::vector<double> psi_ref_preview;  // [rad] foreseen for k+1, k+2, ... (mpc.reference_preview)
  double u_prev = 0;                    // [rad] rudder in place now
};

struct MpcOutput {
  double delta = 0;                                                // [rad] the first move, within the limit
  double cost = 0;                                                 // J of the chosen sequence
  double optimal_cost = std::numeric_limits<double>::quiet_NaN();  // exact optimum when known
  std::vector<double> sequence;
  double course_offset = 0;  // [rad] offset-free: estimated course over ground minus heading
};

// Throws ConfigError (key mpc.ga) when the GA's budget (population x (generations + 1) cost
// evaluations, at the cost per evaluation measured here on this machine) cannot finish within half
// a sample period: a tick would never be answered in time. Call before any DDS entity exists.
void check_ga_budget(const MissionConfig& mission);

class MpcController {
 public:
  MpcController(const MpcParams& params, double period_s);
  MpcOutput step(const MpcInput& in);
  const DiscreteYawModel& model() const { return model_; }

 private:
  // Offset-free: updates the estimate of course over ground minus heading from the last move.
  void update_course_offset(const MpcInput& in);

  MpcParams p_;
  double period_s_;
  DiscreteYawModel model_;
  double model_speed_ = -1;  // speed schedule: the speed model_ was made for (-1: none yet)
  GaOptimizer ga_;
  std::vector<double> previous_;  // last tick's move sequence (warm start)
  bool have_last_ = false;
  double last_x_ = 0, last_y_ = 0, last_psi_ = 0;
  double course_offset_ = 0;
};

}  // namespace auv::mpc
