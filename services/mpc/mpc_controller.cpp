#include "mpc_controller.hpp"

#include <algorithm>

#include "auv/common/random.hpp"

namespace auv::mpc {

MpcController::MpcController(const MpcParams& params, double period_s)
    : p_(params), model_(discretise_zoh(params.model, period_s)), ga_(params.ga) {}

MpcOutput MpcController::step(const MpcInput& in) {
  const MpcProblem prob = make_problem(model_, p_.prediction_horizon, p_.control_horizon, p_.q,
                                       p_.r, p_.rudder_limit_rad, in.psi, in.r, in.psi_ref,
                                       in.u_prev);
  MpcOutput out;
  const GaResult ga = ga_.solve(prob, Random::mix(p_.ga.seed, in.seq));
  out.sequence = ga.u;
  out.cost = ga.cost;
  out.delta = std::clamp(out.sequence.front(), -p_.rudder_limit_rad, p_.rudder_limit_rad);
  return out;
}

}  // namespace auv::mpc
