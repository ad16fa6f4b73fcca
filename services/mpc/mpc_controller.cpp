#include "mpc_controller.hpp"

#include <algorithm>

#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/random.hpp"
#include "qp_solver.hpp"

namespace auv::mpc {

MpcController::MpcController(const MpcParams& params, double period_s)
    : p_(params), model_(discretise_zoh(params.model, period_s)), ga_(params.ga) {}

void MpcController::update_course_offset(const MpcInput& in) {
  if (have_last_) {
    const double dx = in.x - last_x_, dy = in.y - last_y_;
    if (std::hypot(dx, dy) > 1e-6) {
      // Course over the last period against the mean heading over it.
      const double course = std::atan2(dy, dx);
      const double heading = wrap_pi(last_psi_ + 0.5 * angle_diff(in.psi, last_psi_));
      course_offset_ = wrap_pi(course_offset_ + p_.offset_free.filter_gain *
                                                    angle_diff(angle_diff(course, heading), course_offset_));
    }
  }
  have_last_ = true;
  last_x_ = in.x;
  last_y_ = in.y;
  last_psi_ = in.psi;
}

MpcOutput MpcController::step(const MpcInput& in) {
  // Offset-free: the predicted course is the predicted heading plus the estimated offset, so the
  // heading is steered to psi_ref - offset.
  double psi_ref = in.psi_ref;
  if (p_.offset_free.enabled) {
    update_course_offset(in);
    psi_ref = wrap_pi(in.psi_ref - course_offset_);
  }
  const MpcProblem prob = make_problem(model_, p_.prediction_horizon, p_.control_horizon, p_.q,
                                       p_.r, p_.rudder_limit_rad, in.psi, in.r, psi_ref, in.u_prev);
  MpcOutput out;
  // The exact optimum is cheap (microseconds): computed every tick, it is the QP solver's answer
  // and, in GA mode, the yardstick of the GA's.
  const QpResult exact = solve_exact(prob);
  out.optimal_cost = exact.cost;
  if (p_.solver == SolverKind::kQp) {
    out.sequence.assign(exact.u.data(), exact.u.data() + exact.u.size());
    out.cost = exact.cost;
  } else {
    std::vector<std::vector<double>> initial;
    if (p_.ga.warm_start && !previous_.empty()) {
      // The previous plan one tick on: its second move first, the last one held.
      std::vector<double> shifted(previous_.begin() + 1, previous_.end());
      shifted.push_back(previous_.back());
      initial.push_back(std::move(shifted));
    }
    const GaResult ga = ga_.solve(prob, Random::mix(p_.ga.seed, in.seq), initial);
    out.sequence = ga.u;
    out.cost = ga.cost;
  }
  previous_ = out.sequence;
  out.course_offset = course_offset_;
  out.delta = std::clamp(out.sequence.front(), -p_.rudder_limit_rad, p_.rudder_limit_rad);
  return out;
}

}  // namespace auv::mpc
