#include "guidance_logic.hpp"

#include <cmath>

namespace auv::guidance {

GuidanceLogic::GuidanceLogic(const MissionConfig& mission)
    : mission_(mission), core_(mission.guidance, mission.ticks, mission.sample_period_s) {}

bool GuidanceLogic::valid(const msg::VehicleState& s) {
  const bool ok = s.vehicle_id() == mission_.vehicle_id && std::isfinite(s.x()) &&
                  std::isfinite(s.y()) && std::isfinite(s.psi()) &&
                  (s.status() & msg::STATUS_IMPLAUSIBLE) == 0;  // auv_bridge: cannot be the vehicle's state
  if (!ok) ++rejected_;
  return ok;
}

bool GuidanceLogic::valid(const msg::TargetContact& c) {
  const bool ok = c.vehicle_id() == mission_.vehicle_id && std::isfinite(c.x()) && std::isfinite(c.y());
  if (!ok) ++rejected_;
  return ok;
}

msg::HeadingReference GuidanceLogic::step(const msg::VehicleState& s, const msg::TargetContact* c) {
  GuidanceInput in;
  in.seq = s.seq();
  in.x = s.x();
  in.y = s.y();
  in.psi = s.psi();
  if (c) {
    in.target_valid = c->valid();
    in.target_x = c->x();
    in.target_y = c->y();
  }
  const GuidanceOutput out = core_.step(in);
  msg::HeadingReference ref;
  ref.vehicle_id(mission_.vehicle_id);
  ref.seq(s.seq());
  ref.stamp(s.stamp());
  ref.psi_ref(out.psi_ref);
  ref.mode(static_cast<std::uint32_t>(out.mode));
  ref.los_angle(out.los_angle);
  ref.waypoint_index(out.waypoint_index);
  ref.waypoints_reached(static_cast<std::uint32_t>(out.waypoints_reached));
  ref.cross_track_error(out.cross_track);
  ref.mission_complete(out.mission_complete);
  return ref;
}

}  // namespace auv::guidance
