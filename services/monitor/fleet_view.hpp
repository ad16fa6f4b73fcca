// auv_monitor's core: what the page shows of every vehicle, aggregated from the samples as they
// arrive (receive times come in as arguments: no clock, no DDS here), and the JSON snapshot the
// page is sent. Unit-tested on plain message structs.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auv_msgs/auv_msgs.h"

namespace auv::monitor {

struct MonitorParams {
  double silence_s = 2.0;               // a vehicle whose last state is older than this is shown silent
  std::size_t max_track_points = 2000;  // per vehicle; beyond, the track is thinned (every other point)
  std::size_t history_ticks = 240;      // heading and rudder charts: the last ticks
  double rate_window_s = 5.0;           // tick rate: states received over the last seconds
  double default_rudder_limit_rad = 25.0 * 3.14159265358979323846 / 180.0;
};

// What a mission file adds for its vehicle: the waypoints and the rudder limit.
struct MissionOverlay {
  std::vector<std::pair<double, double>> waypoints;  // (x north, y east) [m]
  double acceptance_radius_m = 0;
  double rudder_limit_rad = 0;  // 0: the default
  std::string mission;
};

// A list of points that stays under a size: when full, every other point is dropped and only every
// stride-th new point is kept from then on, so the whole flight stays drawn.
class ThinnedTrack {
 public:
  explicit ThinnedTrack(std::size_t max_points) : max_(max_points < 2 ? 2 : max_points) {}
  void add(double x, double y);
  void clear();
  const std::vector<std::pair<double, double>>& points() const { return points_; }
  std::size_t stride() const { return stride_; }

 private:
  std::size_t max_;
  std::size_t stride_ = 1;
  std::size_t skipped_ = 0;
  std::vector<std::pair<double, double>> points_;
};

struct VehicleView {
  explicit VehicleView(const MonitorParams& p) : track(p.max_track_points), cable(p.max_track_points) {}
  std::uint32_t id = 0;
  std::optional<msg::VehicleState> state;
  std::optional<msg::HeadingReference> ref;
  std::optional<msg::RudderCommand> rudder;
  std::optional<msg::TargetContact> target;
  double last_state_s = 0;                                // receive time of the latest state
  ThinnedTrack track;                                     // the vehicle's positions
  ThinnedTrack cable;                                     // the valid sonar echoes of the cable (the target)
  std::deque<std::pair<std::uint64_t, double>> arrivals;  // (seq, receive time) of recent states
  struct Tick {
    std::uint64_t seq;
    double psi, psi_ref, rudder, delta;  // [rad]; NaN where not known
  };
  std::deque<Tick> history;
  std::deque<double> cost_ratios;        // GA cost / exact optimum, the last 100
  std::deque<msg::MissionEvent> events;  // the last few
  std::uint64_t restarts = 0;            // states that went back in ticks (a new flight): the track restarts
  std::optional<MissionOverlay> overlay;
};

class FleetView {
 public:
  explicit FleetView(MonitorParams params = {}) : params_(params) {}
  void set_overlay(std::uint32_t vehicle, MissionOverlay overlay);
  void on_state(const msg::VehicleState& m, double now_s);
  void on_target(const msg::TargetContact& m, double now_s);
  void on_ref(const msg::HeadingReference& m, double now_s);
  void on_rudder(const msg::RudderCommand& m, double now_s);
  void on_event(const msg::MissionEvent& m, double now_s);

  // Changes with every sample taken.
  std::uint64_t version() const { return version_; }
  const VehicleView* vehicle(std::uint32_t id) const;
  // Ticks per second of the vehicle's states over the rate window (0 with fewer than two).
  double tick_rate_hz(const VehicleView& v) const;
  bool silent(const VehicleView& v, double now_s) const {
    return !v.state || now_s - v.last_state_s > params_.silence_s;
  }
  // {"now_s":..,"silence_s":..,"vehicles":[{...}, ...]}: everything the page draws.
  std::string snapshot_json(double now_s) const;

 private:
  VehicleView& at(std::uint32_t id);
  MonitorParams params_;
  std::map<std::uint32_t, VehicleView> vehicles_;
  std::uint64_t version_ = 0;
};

// Names of the VehicleState.status bits set in status.
std::vector<std::string> status_flags(std::uint32_t status);
const char* mode_name(std::uint32_t mode);
// GA cost over the exact optimum; nullopt when the optimum is unknown (NaN) or not positive.
std::optional<double> cost_ratio(const msg::RudderCommand& m);

}  // namespace auv::monitor
