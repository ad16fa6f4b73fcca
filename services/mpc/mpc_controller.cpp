#include "mpc_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/random.hpp"
#include "qp_solver.hpp"

namespace auv::mpc {

MpcController::MpcController(const MpcParams& params, double period_s)
    : p_(params), period_s_(period_s), model_(discretise_zoh(params.model, period_s)), ga_(params.ga) {}

void MpcController::update_course_offset(const MpcInput& in) {
  if (have_last_) {
    const double dx = in.x - last_x_, dy = in.y - last_y_;
    if (std::hypot(dx, dy) > 1e-6) {
      // Course over the last period against the mean heading over it.
      const double course = std::atan2(dy, dx);
      const double heading = wrap_pi(last_psi_ + 0.5 * angle_diff(in.psi, last_psi_));
      course_offset_ = wrap_pi(course_offset_ +
                               p_.offset_free.filter_gain * angle_diff(angle_diff(course, heading), course_offset_));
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
  if (!p_.schedule.empty()) {
    // The yaw model at the measured speed: the turn rate a rudder angle gives grows with the
    // speed (about as U^2), and the nonlinear vehicle slows by up to 40 % in a hard turn. Rounded
    // to the centimetre per second: the same speed, the same model, no rebuild for noise.
    const double speed = std::round(std::clamp(in.u, 0.0, 10.0) * 100.0) / 100.0;
    if (speed != model_speed_) {
      model_ = discretise_zoh(scheduled_model(p_.schedule, speed), period_s_);
      model_speed_ = speed;
    }
  }
  MpcProblem prob = make_problem(model_, p_.prediction_horizon, p_.control_horizon, p_.q, p_.r, p_.rudder_limit_rad,
                                 in.psi, in.r, psi_ref, in.u_prev);
  prob.du_max = p_.rudder_rate_limit_radps * period_s_;
  if (p_.reference_preview && !in.psi_ref_preview.empty()) {
    // The foreseen reference, as offsets from this tick's (the offset-free shift applies to all);
    // past the preview's end its last value is held.
    prob.ref_preview.resize(static_cast<std::size_t>(prob.hp));
    for (int i = 0; i < prob.hp; ++i) {
      const std::size_t k = std::min(static_cast<std::size_t>(i), in.psi_ref_preview.size() - 1);
      prob.ref_preview[static_cast<std::size_t>(i)] = angle_diff(in.psi_ref_preview[k], in.psi_ref);
    }
  }
  MpcOutput out;
  // The exact optimum is cheap (microseconds): computed every tick, it is the QP solver's answer
  // and, in GA mode, the yardstick of the GA's.
  const QpResult exact = solve_exact(prob);
  out.optimal_cost = exact.cost;
  if (p_.solver == SolverKind::kQp) {
    out.sequence.assign(exact.u.data(), exact.u.data() + exact.u.size());
    out.cost = exact.cost;
  } else {
    // The first generation's seeds beside the random strings: what is known at this tick.
    std::vector<std::vector<double>> initial;
    if (p_.ga.seed_hold) initial.emplace_back(prob.hc, prob.u_prev);
    if (p_.ga.seed_zero) initial.emplace_back(prob.hc, 0.0);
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

namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

void check_ga_budget(const MissionConfig& mission) {
  const MpcParams& p = mission.mpc;
  if (p.solver != SolverKind::kGa) return;
  MpcProblem prob = make_problem(discretise_zoh(p.model, mission.sample_period_s), p.prediction_horizon,
                                 p.control_horizon, p.q, p.r, p.rudder_limit_rad, 0.3, 0.0, 0.0, 0.0);
  prob.du_max = p.rudder_rate_limit_radps * mission.sample_period_s;
  // One generation of the configured GA at its population, repeated until the clock can tell (1 ms
  // of this thread's CPU time: time the process spends preempted on a loaded machine is not the
  // GA's cost, and wall time swung 5x with load); the fastest of five such trials.
  GaParams probe = p.ga;
  probe.generations = 1;
  const GaOptimizer ga(probe);
  double per_evaluation_s = 1e300;
  std::uint64_t stream = 0;
  for (int trial = 0; trial < 5; ++trial) {
    long long evaluations = 0;
    const double t0 = thread_cpu_s();
    double elapsed = 0;
    while (elapsed < 0.001) {
      evaluations += ga.solve(prob, stream++).evaluations;
      elapsed = thread_cpu_s() - t0;
    }
    per_evaluation_s = std::min(per_evaluation_s, elapsed / static_cast<double>(evaluations));
  }
  const double per_tick = static_cast<double>(p.ga.population) * (static_cast<double>(p.ga.generations) + 1.0);
  const double step_s = per_tick * per_evaluation_s;
  const double budget_s = 0.5 * mission.sample_period_s;
  if (step_s <= budget_s) return;
  char why[400];
  std::snprintf(why, sizeof why,
                "population %d x (generations %d + 1) = %.3g cost evaluations per tick, at %.3g us per evaluation "
                "measured here, take about %.3g s per tick: more than half the sample period (%.3g s), so no tick "
                "could be answered in time; lower population or generations",
                p.ga.population, p.ga.generations, per_tick, 1e6 * per_evaluation_s, step_s, budget_s);
  throw ConfigError(mission.file, "mpc.ga", why);
}

}  // namespace auv::mpc
