// auv_monitor's rules besides the view (fleet_view.hpp), pure: when the page is sent a new snapshot,
// and what a mission file adds to its vehicle's picture.
#pragma once

#include <cstdint>

#include "auv/common/mission_config.hpp"
#include "fleet_view.hpp"

namespace auv::monitor {

// A new snapshot when the view changed and --update-ms (update_s) has passed since the last one,
// and every second anyway, so a vehicle that went silent shows so without a sample. Monotonic seconds.
class PublishCadence {
 public:
  PublishCadence(double update_s, std::uint64_t version, double now_s)
      : update_s_(update_s), version_(version), last_s_(now_s) {}
  bool due(std::uint64_t version, double now_s) const {
    const double since = now_s - last_s_;
    return (version != version_ && since >= update_s_) || since >= 1.0;
  }
  void published(std::uint64_t version, double now_s) {
    version_ = version;
    last_s_ = now_s;
  }

 private:
  double update_s_;
  std::uint64_t version_;
  double last_s_;
};

// --mission FILE: its waypoints, acceptance radius, rudder limit and name, drawn for its vehicle.
MissionOverlay mission_overlay(const MissionConfig& mission);

}  // namespace auv::monitor
