#include "plant_logic.hpp"

#include <cmath>
#include <cstdio>

#include "auv/common/angles.hpp"

namespace auv::plant {

PlantLogic::PlantLogic(const MissionConfig& mission, double rudder_deadline_s)
    : mission_(mission),
      sim_(mission.vehicle, mission.plant),
      target_(mission.plant.target),
      noise_(mission.plant.noise),
      failsafe_(rudder_deadline_s, mission.sample_period_s) {
  if (mission.plant.target.enabled && mission.plant.target.kind == TargetKind::kCable)
    cable_sonar_.emplace(mission.plant.target);
  measured_ = noise_.measure(sim_.truth());
}

msg::VehicleState PlantLogic::state() const {
  const VehicleTruth& t = sim_.truth();
  msg::VehicleState s;
  s.vehicle_id(mission_.vehicle_id);
  s.seq(seq_);
  s.stamp(static_cast<double>(seq_) * mission_.sample_period_s);
  s.x(measured_.x);
  s.y(measured_.y);
  s.psi(measured_.psi);
  s.u(t.u);
  s.v(t.lateral(kV));
  s.r(measured_.r);
  s.p(t.lateral(kP));
  s.phi(t.lateral(kPhi));
  s.rudder(t.rudder);
  s.status(status_);
  s.applied_seq(applied_.none ? msg::APPLIED_NONE : applied_.seq);
  s.applied_writer(applied_.none ? 0 : applied_.writer);
  return s;
}

msg::TargetContact PlantLogic::contact() {
  const VehicleTruth& truth = sim_.truth();
  const Contact c = cable_sonar_ ? cable_sonar_->ping(seq_, truth.x, truth.y, measured_.x, measured_.y)
                                 : target_.contact(truth.t, measured_.x, measured_.y);
  msg::TargetContact m;
  m.vehicle_id(mission_.vehicle_id);
  m.seq(seq_);
  m.stamp(static_cast<double>(seq_) * mission_.sample_period_s);
  m.x(c.x);
  m.y(c.y);
  m.valid(c.valid);
  m.range(c.range);
  m.bearing(c.bearing);
  return m;
}

const char* describe(CommandVerdict v) {
  switch (v) {
    case CommandVerdict::kAccepted:
      return "a command for this tick";
    case CommandVerdict::kOtherVehicle:
      return "a command for another vehicle";
    case CommandVerdict::kPastTick:
      return "a command for a past tick (stale)";
    case CommandVerdict::kFutureTick:
      return "a command for a tick not yet started";
    case CommandVerdict::kInvalidValue:
      return "a command whose rudder is NaN, inf or beyond 90 deg";
    case CommandVerdict::kSecondWriter:
      return "a command from a second writer of auv/rudder (another MPC for this vehicle)";
    default:
      return "a failsafe command (the MPC's watchdog): the tick waits for the real answer";
  }
}

CommandVerdict PlantLogic::verdict(const msg::RudderCommand& cmd, std::uint64_t writer) {
  if (cmd.vehicle_id() != mission_.vehicle_id) return CommandVerdict::kOtherVehicle;
  if (cmd.seq() < seq_) return CommandVerdict::kPastTick;
  if (cmd.seq() > seq_) return CommandVerdict::kFutureTick;
  if (!std::isfinite(cmd.delta()) || std::abs(cmd.delta()) > deg2rad(90.0)) {
    ++rejected_;
    return CommandVerdict::kInvalidValue;
  }
  // Its real answer may still come in time (realtime: a restarted MPC whose first state came late);
  // when none has by the deadline the tick flies as missing (held once, then neutral).
  // It never makes its writer the one commanding the vehicle; another writer's is a second writer's.
  if (cmd.failsafe())
    return source_.locked() && *source_.locked() != writer ? CommandVerdict::kSecondWriter
                                                           : CommandVerdict::kFailsafeCommand;
  if (!source_.admits(writer)) return CommandVerdict::kSecondWriter;
  return CommandVerdict::kAccepted;
}

Note second_writer_note(std::uint64_t at, const msg::RudderCommand& cmd, std::uint32_t vehicle_id,
                        const std::string& writer, const std::string& commanding) {
  return warning_note(at, "second_writer",
                      "did not apply a command for tick " + std::to_string(cmd.seq()) +
                          " from a second writer of auv/rudder (" + writer + "): vehicle " +
                          std::to_string(vehicle_id) + " is commanded by " + commanding);
}

Note commanding_writer_gone_note(std::uint64_t at, std::uint32_t vehicle_id) {
  return warning_note(at, "commanding_writer_gone",
                      "the writer of auv/rudder commanding vehicle " + std::to_string(vehicle_id) +
                          " is gone; the next to answer takes over");
}

TakenCommand PlantLogic::take(const msg::RudderCommand& cmd, std::uint64_t writer, const WriterNames& names) {
  TakenCommand t;
  t.verdict = verdict(cmd, writer);
  const std::string tick = std::to_string(cmd.seq()), at = std::to_string(seq_);
  switch (t.verdict) {
    case CommandVerdict::kAccepted:
      break;
    case CommandVerdict::kSecondWriter:
      ++second_writer_;
      t.note = second_writer_note(seq_, cmd, mission_.vehicle_id, names(writer), names(*source_.locked()));
      break;
    case CommandVerdict::kPastTick:
      ++stale_;  // a repeat of the tick just answered is normal; older ones (a flood) are worth a line
      if (cmd.seq() + 1 < seq_)
        t.note =
            warning_note(seq_, "stale_command", "dropped a command for past tick " + tick + " (stale) at tick " + at);
      break;
    case CommandVerdict::kFutureTick:
      ++future_;
      t.note = warning_note(seq_, "future_command",
                            "dropped a command for tick " + tick + ", not yet started (at tick " + at + ")");
      break;
    case CommandVerdict::kOtherVehicle:
      ++foreign_;
      t.note =
          warning_note(seq_, "foreign_command", "dropped a command for vehicle " + std::to_string(cmd.vehicle_id()));
      break;
    case CommandVerdict::kInvalidValue:
      t.note =
          warning_note(seq_, "invalid_command", "rejected " + std::string(describe(t.verdict)) + " for tick " + tick);
      break;
    case CommandVerdict::kFailsafeCommand:
      ++mpc_failsafe_;
      t.note = warning_note(seq_, "failsafe_command",
                            "tick " + tick +
                                ": the MPC sent its failsafe command (its inputs were late); waiting for its "
                                "real answer" +
                                (mission_.clock == ClockMode::kRealtime ? " until the tick's deadline" : ""));
      break;
  }
  t.intruder = t.verdict != CommandVerdict::kAccepted && t.verdict != CommandVerdict::kFailsafeCommand &&
               t.verdict != CommandVerdict::kInvalidValue &&  // the MPC's own bad value: its fault, not a flood
               !(t.verdict == CommandVerdict::kPastTick && cmd.seq() + 1 >= seq_);
  return t;
}

std::optional<Note> PlantLogic::check_commanding_writer(bool live) {
  if (!source_.locked() || live) return std::nullopt;
  source_.release();
  ++writer_changes_;
  return commanding_writer_gone_note(seq_, mission_.vehicle_id);
}

Counters PlantLogic::counters(std::uint64_t missed) const {
  return {{"ticks_flown", seq_},
          {"failsafe_ticks", failsafe_ticks()},
          {"missed_commands", missed},
          {"rejected_invalid_commands", rejected_},
          {"stale_commands", stale_},
          {"future_commands", future_},
          {"foreign_commands", foreign_},
          {"mpc_failsafe_commands", mpc_failsafe_},
          {"second_writer_commands", second_writer_},
          {"commanding_writer_changes", writer_changes_}};
}

namespace {
std::string state_fault(const VehicleTruth& t, double speed_mps) {
  const double v = t.lateral(kV), r = t.lateral(kR), psi = t.lateral(kPsi), p = t.lateral(kP), phi = t.lateral(kPhi);
  char text[320];
  if (!(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.u) && std::isfinite(v) && std::isfinite(r) &&
        std::isfinite(psi) && std::isfinite(p) && std::isfinite(phi) && std::isfinite(t.rudder))) {
    std::snprintf(
        text, sizeof text,
        "the simulated state is not finite at t = %.1f s (x %g, y %g, u %g, v %g, r %g, psi %g, p %g, phi %g): "
        "the integration diverged (inner_steps too few for the sample period?)",
        t.t, t.x, t.y, t.u, v, r, psi, p, phi);
    return text;
  }
  // Far beyond anything the vehicle can do: sway faster than five times its speed, yaw or roll rate
  // above 10 rad/s, rolled past 90 deg; surge (dynamic in the nonlinear plant, whose propeller turns
  // at the speed's equilibrium) stopped, reversed or above five times the speed. The integration
  // diverged before it reached infinity.
  const double max_speed = 5.0 * speed_mps + 1.0;
  if (std::abs(v) > max_speed || std::abs(r) > 10.0 || std::abs(p) > 10.0 || std::abs(phi) > deg2rad(90.0) ||
      t.u <= 0.0 || t.u > max_speed) {
    std::snprintf(
        text, sizeof text,
        "the simulated state is impossible at t = %.1f s (u %.3g m/s, v %.3g m/s, r %.3g rad/s, p %.3g rad/s, "
        "phi %.3g deg): the integration diverged (inner_steps too few for the sample period?)",
        t.t, t.u, v, r, p, rad2deg(phi));
    return text;
  }
  return "";
}
}  // namespace

std::string PlantLogic::advance(const msg::RudderCommand* cmd, std::uint64_t writer) {
  const bool received = cmd != nullptr && !cmd->failsafe();
  const RudderFailsafe::Decision d = failsafe_.decide(received, received ? cmd->delta() : 0.0);
  applied_ = failsafe_.applied(received, received ? cmd->seq() : 0, writer, d);
  const StepReport rep = sim_.step(d.command, mission_.sample_period_s);
  status_ = 0;
  if (d.failsafe) status_ |= msg::STATUS_FAILSAFE_RUDDER;
  if (rep.saturated) status_ |= msg::STATUS_RUDDER_SATURATED;
  if (rep.rate_limited) status_ |= msg::STATUS_RUDDER_RATE_LIMITED;
  ++seq_;
  measured_ = noise_.measure(sim_.truth());
  return state_fault(sim_.truth(), mission_.vehicle.speed_mps);
}

}  // namespace auv::plant
