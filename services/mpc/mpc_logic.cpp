#include "mpc_logic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace auv::mpc {

MpcLogic::MpcLogic(const MissionConfig& mission)
    : mission_(mission), core_(mission.mpc, mission.sample_period_s) {}

std::string MpcLogic::why_rejected(const msg::VehicleState& s) {
  std::string why;
  if (s.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(s.vehicle_id()) + ", not this one";
  else if (s.status() & msg::STATUS_IMPLAUSIBLE) why = "flagged implausible by the vehicle side (not the vehicle's state)";
  else if (!std::isfinite(s.psi()) || !std::isfinite(s.r()) || !std::isfinite(s.rudder())) why = "psi, r or rudder is NaN or inf";
  else if (std::abs(s.r()) >= 10.0) why = "|r| >= 10 rad/s, beyond any vehicle";
  if (!why.empty()) ++rejected_;
  return why;
}

std::string MpcLogic::why_rejected(const msg::HeadingReference& r) {
  std::string why;
  if (r.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(r.vehicle_id()) + ", not this one";
  else if (!std::isfinite(r.psi_ref())) why = "psi_ref is NaN or inf";
  else if (std::any_of(r.psi_ref_preview().begin(), r.psi_ref_preview().end(), [](double v) { return !std::isfinite(v); }))
    why = "psi_ref_preview holds NaN or inf";
  if (!why.empty()) ++rejected_;
  return why;
}

msg::RudderCommand MpcLogic::step(const msg::VehicleState& s, const msg::HeadingReference& ref) {
  MpcInput in;
  in.seq = s.seq();
  in.x = s.x();
  in.y = s.y();
  in.psi = s.psi();
  in.r = s.r();
  in.u = s.u();
  in.psi_ref = ref.psi_ref();
  in.psi_ref_preview = ref.psi_ref_preview();
  in.u_prev = s.rudder();
  const auto t0 = std::chrono::steady_clock::now();
  const MpcOutput out = core_.step(in);
  const auto t1 = std::chrono::steady_clock::now();
  msg::RudderCommand cmd;
  cmd.vehicle_id(mission_.vehicle_id);
  cmd.seq(s.seq());
  cmd.stamp(s.stamp());
  cmd.delta(out.delta);
  cmd.solver(mission_.mpc.solver == SolverKind::kQp ? msg::SOLVER_QP : msg::SOLVER_GA);
  cmd.cost(out.cost);
  cmd.optimal_cost(out.optimal_cost);
  cmd.solve_time_us(std::chrono::duration<double, std::micro>(t1 - t0).count());
  cmd.failsafe(false);
  return cmd;
}

msg::RudderCommand MpcLogic::failsafe(std::uint64_t seq) const {
  msg::RudderCommand cmd;
  cmd.vehicle_id(mission_.vehicle_id);
  cmd.seq(seq);
  cmd.stamp(static_cast<double>(seq) * mission_.sample_period_s);
  cmd.delta(0.0);
  cmd.solver(mission_.mpc.solver == SolverKind::kQp ? msg::SOLVER_QP : msg::SOLVER_GA);
  cmd.cost(std::numeric_limits<double>::quiet_NaN());
  cmd.optimal_cost(std::numeric_limits<double>::quiet_NaN());
  cmd.solve_time_us(0.0);
  cmd.failsafe(true);
  return cmd;
}

}  // namespace auv::mpc
