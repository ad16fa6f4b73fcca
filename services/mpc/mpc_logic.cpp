#include "mpc_logic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace auv::mpc {

MpcLogic::MpcLogic(const MissionConfig& mission) : mission_(mission), core_(mission.mpc, mission.sample_period_s) {}

std::string MpcLogic::why_rejected(const msg::VehicleState& s) {
  std::string why;
  if (s.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(s.vehicle_id()) + ", not this one";
  else if (s.status() & msg::STATUS_IMPLAUSIBLE)
    why = "flagged implausible by the vehicle side (not the vehicle's state)";
  else if (!std::isfinite(s.psi()) || !std::isfinite(s.r()) || !std::isfinite(s.rudder()))
    why = "psi, r or rudder is NaN or inf";
  else if (std::abs(s.r()) >= 10.0) why = "|r| >= 10 rad/s, beyond any vehicle";
  if (!why.empty()) ++rejected_;
  return why;
}

std::string MpcLogic::why_rejected(const msg::HeadingReference& r) {
  std::string why;
  if (r.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(r.vehicle_id()) + ", not this one";
  else if (!std::isfinite(r.psi_ref())) why = "psi_ref is NaN or inf";
  else if (std::any_of(r.psi_ref_preview().begin(), r.psi_ref_preview().end(),
                       [](double v) { return !std::isfinite(v); }))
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

MpcAnswering::MpcAnswering(const MissionConfig& mission, double deadline_s, double now_s)
    : mission_(mission),
      logic_(mission),
      deadline_s_(deadline_s),
      last_progress_s_(now_s),
      last_state_s_(now_s),
      last_missing_failsafe_s_(now_s) {}

void MpcAnswering::take_state(const msg::VehicleState& s, double now_s, Notes& notes) {
  if (const std::string why = logic_.why_rejected(s); !why.empty()) {
    notes.push_back(rejected_note(s.seq(), "rejected_state", "a state sample", why));
    return;
  }
  last_state_s_ = now_s;
  if (went_back_.check(s.seq(), answered_ ? std::optional<std::uint64_t>(answered_->seq()) : std::nullopt, notes))
    return;
  if (!state_ && s.seq() > 0 && (mission_.mpc.ga.warm_start || mission_.mpc.offset_free.enabled))
    notes.push_back(warning_note(s.seq(), "joined_mid_flight",
                                 "joined the flight at tick " + std::to_string(s.seq()) +
                                     ": the warm start and the offset-free estimate start afresh"));
  if (!state_ || s.seq() != state_->seq()) last_progress_s_ = now_s;
  state_ = s;
  fresh_state_ = true;
  vehicle_missing_ = false;
}

void MpcAnswering::take_ref(const msg::HeadingReference& r, Notes& notes) {
  if (const std::string why = logic_.why_rejected(r); !why.empty()) {
    notes.push_back(rejected_note(r.seq(), "rejected_ref", "a heading reference", why));
    return;
  }
  ref_ = r;
}

MpcStep MpcAnswering::answer(double now_s) {
  MpcStep out;
  const bool fresh = fresh_state_;
  fresh_state_ = false;
  if (!state_) return out;
  out.seq = state_->seq();
  // No state at all for a deadline mid-mission: the vehicle side is gone. Said, and neutral for the
  // tick that should have come, once per deadline.
  if (state_->seq() + 1 < mission_.ticks && now_s - last_state_s_ > deadline_s_ &&
      now_s - last_missing_failsafe_s_ > deadline_s_) {
    if (!vehicle_missing_) {
      ++vehicle_missing_events_;
      out.notes.push_back(
          warning_note(state_->seq(), "vehicle_missing",
                       "no auv/state for " + std::to_string(static_cast<int>(1000 * deadline_s_)) + " ms after tick " +
                           std::to_string(state_->seq()) +
                           ": the vehicle side (auv_plant or auv_bridge) is missing; neutral rudder (failsafe)"));
    }
    vehicle_missing_ = true;
    out.command = logic_.failsafe(state_->seq() + 1);
    ++failsafes_;
    last_missing_failsafe_s_ = now_s;
    out.due = CountersDue::kNow;  // the mission may be ending: the counters now
    return out;
  }
  if (answered_ && answered_->seq() == state_->seq() && !answered_->failsafe()) {
    if (fresh) out.command = *answered_;  // the vehicle side asks again: the same answer
    return out;
  }
  if (ref_ && ref_->seq() == state_->seq()) {
    answered_ = logic_.step(*state_, *ref_);
    out.command = *answered_;
    last_progress_s_ = now_s;
    if (ref_->mission_complete()) out.due = CountersDue::kFinal;
    return out;
  }
  // The inputs of the tick in hand are missing: after one deadline, the neutral failsafe command.
  if (now_s - last_progress_s_ > deadline_s_) {
    answered_ = logic_.failsafe(state_->seq());
    out.command = *answered_;
    ++failsafes_;
    last_progress_s_ = now_s;
    out.notes.push_back(warning_note(state_->seq(), "failsafe",
                                     "no heading reference for tick " + std::to_string(state_->seq()) +
                                         " within the deadline: neutral rudder (failsafe)"));
  }
  return out;
}

double MpcAnswering::next_event_s() const {
  double at = std::numeric_limits<double>::infinity();
  if (!state_) return at;
  // answer()'s two deadlines, just past them (it acts when strictly more than a deadline passed).
  constexpr double kPast = 1e-3;
  if (state_->seq() + 1 < mission_.ticks) at = std::max(last_state_s_, last_missing_failsafe_s_) + deadline_s_ + kPast;
  const bool answered = answered_ && answered_->seq() == state_->seq() && !answered_->failsafe();
  if (!answered) at = std::min(at, last_progress_s_ + deadline_s_ + kPast);
  return at;
}

Counters MpcAnswering::counters() const {
  return {{"ticks_answered", answered_ && !answered_->failsafe() ? answered_->seq() + 1 : 0},
          {"failsafe_commands", failsafes_},
          {"vehicle_missing_events", vehicle_missing_events_},
          {"rejected_samples", logic_.rejected()},
          {"states_gone_back", went_back_.count()}};
}

std::string MpcAnswering::summary() const {
  return "stopped after tick " + (answered_ ? std::to_string(answered_->seq()) : std::string("none")) + ", " +
         std::to_string(failsafes_) + " failsafe commands, " + std::to_string(logic_.rejected()) + " rejected samples";
}

}  // namespace auv::mpc
