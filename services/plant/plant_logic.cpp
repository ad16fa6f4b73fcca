#include "plant_logic.hpp"

#include <cmath>

#include "auv/common/angles.hpp"

namespace auv::plant {

PlantLogic::PlantLogic(const MissionConfig& mission, double rudder_deadline_s)
    : mission_(mission),
      sim_(mission.vehicle, mission.plant),
      target_(mission.plant.target),
      noise_(mission.plant.noise),
      failsafe_(rudder_deadline_s, mission.sample_period_s) {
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
  return s;
}

msg::TargetContact PlantLogic::contact() {
  const Contact c = target_.contact(sim_.truth().t, measured_.x, measured_.y);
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

bool PlantLogic::accept(const msg::RudderCommand& cmd) {
  if (cmd.vehicle_id() != mission_.vehicle_id || cmd.seq() != seq_) return false;  // not ours / stale
  if (!std::isfinite(cmd.delta()) || std::abs(cmd.delta()) > deg2rad(90.0)) {
    ++rejected_;
    return false;
  }
  return !(cmd.failsafe() && mission_.clock == ClockMode::kLockstep);
}

void PlantLogic::advance(const msg::RudderCommand* cmd) {
  const bool received = cmd != nullptr && !cmd->failsafe();
  const RudderFailsafe::Decision d = failsafe_.decide(received, received ? cmd->delta() : 0.0);
  const StepReport rep = sim_.step(d.command, mission_.sample_period_s);
  status_ = 0;
  if (d.failsafe) status_ |= msg::STATUS_FAILSAFE_RUDDER;
  if (rep.saturated) status_ |= msg::STATUS_RUDDER_SATURATED;
  if (rep.rate_limited) status_ |= msg::STATUS_RUDDER_RATE_LIMITED;
  ++seq_;
  measured_ = noise_.measure(sim_.truth());
}

}  // namespace auv::plant
