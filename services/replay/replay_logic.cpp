#include "replay_logic.hpp"

#include <utility>

namespace auv::replay {

ReplayLogic::ReplayLogic(const MissionConfig& mission, RecordedFlight flight)
    : mission_(mission), flight_(std::move(flight)) {}

msg::VehicleState ReplayLogic::state() const { return recorded().state; }
msg::TargetContact ReplayLogic::contact() const { return recorded().contact; }

namespace {
template <typename Msg>
Taken place(const Msg& m, std::uint32_t vehicle_id, std::uint64_t tick) {
  if (m.vehicle_id() != vehicle_id) return Taken::kOtherVehicle;
  if (m.seq() < tick) return Taken::kPastTick;
  if (m.seq() > tick) return Taken::kFutureTick;
  return Taken::kAnswer;
}
}  // namespace

Taken ReplayLogic::take(const msg::HeadingReference& ref) {
  const Taken t = tick_ < recorded_ticks() ? place(ref, mission_.vehicle_id, tick_) : Taken::kPastTick;
  if (t == Taken::kAnswer) ref_ = ref;
  return t;
}

Taken ReplayLogic::take(const msg::RudderCommand& cmd) {
  Taken t = tick_ < recorded_ticks() ? place(cmd, mission_.vehicle_id, tick_) : Taken::kPastTick;
  if (t == Taken::kAnswer && cmd.failsafe()) t = Taken::kFailsafe;
  if (t == Taken::kAnswer) rudder_ = cmd;
  return t;
}

recorder::TickRecord ReplayLogic::close_tick() {
  const recorder::TickRecord& rec = recorded();
  recorder::TickRecord live;
  live.state = rec.state;
  live.contact = rec.contact;
  // What the recorder saw of the vehicle side is what was replayed: its contact bit and the
  // discontinuities of its states.
  live.missing = rec.missing & recorder::kMissingContact;
  live.discontinuity = rec.discontinuity;
  if (ref_) live.ref = *ref_;
  else {
    live.ref = recorder::missing_ref(rec.state);
    live.missing |= recorder::kMissingRef;
  }
  if (rudder_) live.rudder = *rudder_;
  else {
    live.rudder = recorder::missing_rudder(rec.state);
    live.missing |= recorder::kMissingRudder;
  }
  comparison_.add(rec, live);
  ++tick_;
  restart_tick();
  return live;
}

}  // namespace auv::replay
