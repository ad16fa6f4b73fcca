// Declarations of the mission file's section guidance: the guidance law and its keys (read by
// load_mission into GuidanceParams). Which keys apply depends on the law and on the target's kind.
#include "auv/common/params.hpp"

namespace auv::params {
namespace {
constexpr double kBig = 1e9;
const std::vector<std::string> kPursuitLaws = {"pure_pursuit", "png"};
const std::vector<std::string> kWaypoints = {"waypoints"};
}  // namespace

std::vector<ParamDecl> guidance_section_params() {
  return {
      map("guidance")
          .titled("guidance: the guidance law")
          .means("the heading reference: pursuit of the sonar echo, or waypoints"),
      choice("guidance.law", {"pure_pursuit", "png", "waypoints"})
          .eg("pure_pursuit")
          .means("pure_pursuit: psi_ref = k lambda (paper Eq. 3); png: psi_ref rate = N lambda rate; "
                 "waypoints: follow the list below"),
      number("guidance.navigation_constant")
          .range(0.01, 100)
          .when("guidance.law", kPursuitLaws)
          .eg("1.0")
          .means("k of paper Eq. 3 (pure_pursuit: 1 is pure pursuit), N (png)"),
      number("guidance.bias_m")
          .range(-kBig, kBig)
          .in("m")
          .when("guidance.law", kPursuitLaws)
          .eg("10.0")
          .means("added to h (Eq. 4): the vehicle settles this far to starboard of the cable"),
      integer("guidance.bias_after_samples")
          .irange(0, 100000000)
          .when("guidance.law", kPursuitLaws)
          .eg("40")
          .means("the bias applies from this sample on (before the last tick, unless bias_m is 0)"),
      number("guidance.cable_direction_baseline_m")
          .range(1, 1000)
          .optional("15.0")
          .in("m")
          .when("guidance.law", kPursuitLaws)
          .when("plant.target.kind", {"cable"})
          .means("the cable's direction: from an echo at least this far back to the newest"),
      number("guidance.cable_direction_filter_gain")
          .range(0.001, 1)
          .optional("0.1")
          .when("guidance.law", kPursuitLaws)
          .when("plant.target.kind", {"cable"})
          .means("first-order filter of that direction, per valid echo"),
      choice("guidance.steering", {"pursuit", "los", "ilos"})
          .optional("pursuit")
          .eg("ilos")
          .means("waypoints: pursuit (the paper) | los | ilos (Fossen's line of sight, integral); a cable "
                 "(plant.target.kind: cable): pursuit of the biased echo | ilos along the offset line (not with png)"),
      number("guidance.ilos_kappa")
          .range(0, 100)
          .when("guidance.steering", {"ilos"})
          .eg("1.0")
          .means("ILOS integral gain"),
      number("guidance.echo_lost_warn_s")
          .range(0.01, 1e6)
          .at_least("mission.sample_period_s")
          .optional("5.0")
          .in("s")
          .when("guidance.law", kPursuitLaws)
          .means("no valid echo for longer: a warning (event echo_lost); at least one sample period"),
      number("guidance.echo_lost_abort_s")
          .range(0.01, 1e6)
          .at_least("mission.sample_period_s")
          .optional("30.0")
          .in("s")
          .when("guidance.law", kPursuitLaws)
          .means("no valid echo for longer: the mission is aborted; longer than echo_lost_warn_s"),
      number("guidance.acceptance_radius_vehicle_lengths")
          .range(0.1, 100)
          .when("guidance.law", kWaypoints)
          .eg("2.0")
          .means("the circle of acceptance of a waypoint, in vehicle lengths"),
      number("guidance.lookahead_m")
          .range(0.1, 10000)
          .in("m")
          .when("guidance.law", kWaypoints)
          .when("guidance.steering", {"los", "ilos"})
          .eg("20.0")
          .means("LOS / ILOS lookahead distance Delta along the leg"),
      map("guidance.current")
          .optional_none("no current estimate (the paper)")
          .when("guidance.law", kWaypoints)
          .means(
              "the current as guidance estimates it, from the track over the ground and the speed through the water"),
      number("guidance.current.filter_s")
          .range(0.01, 3600)
          .at_least("mission.sample_period_s")
          .in("s")
          .eg("30.0")
          .means("the estimate's time constant; at least one sample period"),
      boolean("guidance.current.compensate").eg("true").means("fly the heading that makes good the steering's course"),
      number("guidance.current.min_speed_made_good_mps")
          .range(0, 10)
          .in("m/s")
          .eg("0.1")
          .means("a leg made good slower than this is unreachable"),
      number("guidance.current.unreachable_abort_s")
          .range(0.01, 1e6)
          .at_least("mission.sample_period_s")
          .in("s")
          .eg("60.0")
          .means("unreachable for longer: the mission is aborted"),
      list("guidance.waypoints")
          .when("guidance.law", kWaypoints)
          .at_least_items(1, "needs at least 1 waypoint")
          .eg_items({"{x_m: 0.0, y_m: 0.0}", "{x_m: 50.0, y_m: 200.0}", "{x_m: 100.0, y_m: 600.0}"})
          .means("the waypoints, in order"),
      number("guidance.waypoints[].x_m").range(-kBig, kBig).in("m").means("a waypoint, x"),
      number("guidance.waypoints[].y_m").range(-kBig, kBig).in("m").means("a waypoint, y"),
  };
}

}  // namespace auv::params
