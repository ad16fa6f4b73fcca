#include "guidance_logic.hpp"

#include <cmath>

namespace auv::guidance {

GuidanceLogic::GuidanceLogic(const MissionConfig& mission)
    : mission_(mission), core_(mission.guidance, mission.ticks, mission.sample_period_s) {}

std::string GuidanceLogic::why_rejected(const msg::VehicleState& s) {
  std::string why;
  if (s.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(s.vehicle_id()) + ", not this one";
  else if (s.status() & msg::STATUS_IMPLAUSIBLE) why = "flagged implausible by the vehicle side (not the vehicle's state)";
  else if (!std::isfinite(s.x()) || !std::isfinite(s.y()) || !std::isfinite(s.psi())) why = "x, y or psi is NaN or inf";
  if (!why.empty()) ++rejected_;
  return why;
}

std::string GuidanceLogic::why_rejected(const msg::TargetContact& c) {
  std::string why;
  if (c.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(c.vehicle_id()) + ", not this one";
  else if (!std::isfinite(c.x()) || !std::isfinite(c.y())) why = "x or y is NaN or inf";
  if (!why.empty()) ++rejected_;
  return why;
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
