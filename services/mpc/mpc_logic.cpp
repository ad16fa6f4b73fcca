#include "mpc_logic.hpp"

#include <chrono>
#include <cmath>
#include <limits>

namespace auv::mpc {

MpcLogic::MpcLogic(const MissionConfig& mission)
    : mission_(mission), core_(mission.mpc, mission.sample_period_s) {}

bool MpcLogic::valid(const msg::VehicleState& s) {
  const bool ok = s.vehicle_id() == mission_.vehicle_id && std::isfinite(s.psi()) &&
                  std::isfinite(s.r()) && std::isfinite(s.rudder()) && std::abs(s.r()) < 10.0 &&
                  (s.status() & msg::STATUS_IMPLAUSIBLE) == 0;  // auv_bridge: cannot be the vehicle's state
  if (!ok) ++rejected_;
  return ok;
}

bool MpcLogic::valid(const msg::HeadingReference& r) {
  const bool ok = r.vehicle_id() == mission_.vehicle_id && std::isfinite(r.psi_ref());
  if (!ok) ++rejected_;
  return ok;
}

msg::RudderCommand MpcLogic::step(const msg::VehicleState& s, const msg::HeadingReference& ref) {
  MpcInput in;
  in.seq = s.seq();
  in.x = s.x();
  in.y = s.y();
  in.psi = s.psi();
  in.r = s.r();
  in.psi_ref = ref.psi_ref();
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
