#include "monitor_logic.hpp"

namespace auv::monitor {

MissionOverlay mission_overlay(const MissionConfig& mission) {
  MissionOverlay o;
  for (const auto& w : mission.guidance.waypoints) o.waypoints.emplace_back(w.x_m, w.y_m);
  o.acceptance_radius_m = mission.guidance.acceptance_radius_m;
  o.rudder_limit_rad = mission.mpc.rudder_limit_rad;
  o.mission = mission.name;
  return o;
}

}  // namespace auv::monitor
