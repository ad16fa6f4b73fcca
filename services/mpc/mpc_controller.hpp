// The MPC controller core: builds the tick's problem (paper Eq. 16) on the discretised yaw model and
// solves it with the configured solver; the first move is applied (receding horizon).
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
  double psi = 0;      // [rad] measured heading
  double r = 0;        // [rad/s] measured yaw rate
  double psi_ref = 0;  // [rad] reference heading of the same tick
  double u_prev = 0;   // [rad] rudder in place now
};

struct MpcOutput {
  double delta = 0;  // [rad] the first move, within the limit
  double cost = 0;   // J of the chosen sequence
  double optimal_cost = std::numeric_limits<double>::quiet_NaN();  // exact optimum when known
  std::vector<double> sequence;
};

class MpcController {
 public:
  MpcController(const MpcParams& params, double period_s);
  MpcOutput step(const MpcInput& in);
  const DiscreteYawModel& model() const { return model_; }

 private:
  MpcParams p_;
  DiscreteYawModel model_;
  GaOptimizer ga_;
};

}  // namespace auv::mpc
