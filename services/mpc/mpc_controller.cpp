#include "mpc_controller.hpp"

#include <algorithm>

#include "auv/common/random.hpp"
#include "qp_solver.hpp"

namespace auv::mpc {

MpcController::MpcController(const MpcParams& params, double period_s)
    : p_(params), model_(discretise_zoh(params.model, period_s)), ga_(params.ga) {}

MpcOutput MpcController::step(const MpcInput& in) {
  const MpcProblem prob = make_problem(model_, p_.prediction_horizon, p_.control_horizon, p_.q,
                                       p_.r, p_.rudder_limit_rad, in.psi, in.r, in.psi_ref,
                                       in.u_prev);
  MpcOutput out;
  // The exact optimum is cheap (microseconds): computed every tick, it is the QP solver's answer
  // and, in GA mode, the yardstick of the GA's.
  const QpResult exact = solve_exact(prob);
  out.optimal_cost = exact.cost;
  if (p_.solver == SolverKind::kQp) {
    out.sequence.assign(exact.u.data(), exact.u.data() + exact.u.size());
    out.cost = exact.cost;
  } else {
    const GaResult ga = ga_.solve(prob, Random::mix(p_.ga.seed, in.seq));
    out.sequence = ga.u;
    out.cost = ga.cost;
  }
  out.delta = std::clamp(out.sequence.front(), -p_.rudder_limit_rad, p_.rudder_limit_rad);
  return out;
}

}  // namespace auv::mpc
