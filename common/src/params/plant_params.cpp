// Declarations of the mission file's section plant: the simulated vehicle, sea, sonar target and
// navigation noise (read by load_mission into PlantParams).
#include "auv/common/params.hpp"

namespace auv::params {
namespace {
constexpr double kBig = 1e9;  // "any coordinate": a bound that only rejects nonsense
const std::vector<std::string> kFleeing = {"fleeing_point"};
const std::vector<std::string> kCable = {"cable"};
}  // namespace

std::vector<ParamDecl> plant_section_params() {
  return {
      map("plant")
          .titled("plant: the simulated vehicle and its world")
          .means("the vehicle's dynamics, start, sea current, sonar target and navigation noise"),
      choice("plant.model", {"linear", "nonlinear"})
          .eg("nonlinear")
          .means("linear: paper Eq. 17 at constant speed (the *_paper missions); nonlinear: the NPS AUV with surge "
                 "dynamics and cross-flow drag (needs the vehicle's nonlinear section)"),
      map("plant.initial").means("where the vehicle starts (--start X,Y,PSI_DEG overrides it)"),
      number("plant.initial.x_m").range(-kBig, kBig).in("m").eg("0.0").means("start position, x"),
      number("plant.initial.y_m").range(-kBig, kBig).in("m").eg("200.0").means("start position, y"),
      number("plant.initial.psi_deg")
          .range(-360, 360)
          .in("deg")
          .eg("0.0")
          .means("start heading (0: along +x), wrapped to (-180, 180]"),
      integer("plant.inner_steps").irange(1, 10000).eg("10").means("RK4 steps per sample period"),
      map("plant.current").means("the sea current: constant, irrotational, in the earth frame"),
      number("plant.current.speed_mps").range(0, 5).in("m/s").eg("0.0").means("speed of the water"),
      number("plant.current.direction_deg")
          .range(-360, 360)
          .in("deg")
          .eg("90.0")
          .means("direction the water flows towards (90: towards +y)"),
      map("plant.target").means("the sonar target: the latest echo of the cable"),
      boolean("plant.target.enabled").eg("true").means("a target exists (the pursuit laws need one)"),
      choice("plant.target.kind", {"fleeing_point", "cable"})
          .when("plant.target.enabled", {"true"})
          .eg("cable")
          .means("fleeing_point: paper Eq. 21, a point moving at constant velocity; cable: a polyline on the seabed"),
      number("plant.target.x0_m")
          .range(-kBig, kBig)
          .in("m")
          .when("plant.target.kind", kFleeing)
          .eg("0.0")
          .means("the point's start, x"),
      number("plant.target.y0_m")
          .range(-kBig, kBig)
          .in("m")
          .when("plant.target.kind", kFleeing)
          .eg("10.0")
          .means("the point's start, y"),
      number("plant.target.speed_mps")
          .range(0, 20)
          .in("m/s")
          .when("plant.target.kind", kFleeing)
          .eg("1.5")
          .means("the point's speed"),
      number("plant.target.heading_deg")
          .range(-360, 360)
          .in("deg")
          .when("plant.target.kind", kFleeing)
          .eg("0.0")
          .means("the point's course (0: along +x)"),
      list("plant.target.cable")
          .when("plant.target.kind", kCable)
          .at_least_items(2, "needs at least 2 points ({x_m, y_m})")
          .eg_items({"{x_m: -200.0, y_m: 10.0}", "{x_m: 20000.0, y_m: 10.0}"})
          .means("the polyline on the seabed, at least 2 points, no zero-length segment"),
      number("plant.target.cable[].x_m").range(-kBig, kBig).in("m").means("a point of the cable, x"),
      number("plant.target.cable[].y_m").range(-kBig, kBig).in("m").means("a point of the cable, y"),
      number("plant.target.sonar_range_m")
          .range(1, kBig)
          .in("m")
          .when("plant.target.enabled", {"true"})
          .eg("300.0")
          .means("no echo farther than this from the vehicle"),
      number("plant.target.lookahead_m")
          .range(0.1, 10000)
          .in("m")
          .when("plant.target.kind", kCable)
          .eg("20.0")
          .means("the echo: this far along the cable ahead of its point closest to the vehicle; shorter than "
                 "sonar_range_m and the cable"),
      number("plant.target.echo_noise_m")
          .range(0, 100)
          .in("m")
          .when("plant.target.kind", kCable)
          .eg("0.2")
          .means("standard deviation of the echo position, on x and on y"),
      number("plant.target.miss_probability")
          .range(0, 1)
          .below(1, "at 1 the sonar never returns an echo")
          .when("plant.target.kind", kCable)
          .eg("0.1")
          .means("how often a ping returns no echo (the contact is then invalid)"),
      integer("plant.target.seed")
          .irange(0, INT64_MAX)
          .when("plant.target.kind", kCable)
          .eg("11")
          .means("the sonar's own random streams (noise and missed pings)"),
      map("plant.noise")
          .means("navigation as a vehicle has it, on what the plant publishes (not on the truth it flies)"),
      boolean("plant.noise.enabled").eg("true").means("add the measurement noise below"),
      integer("plant.noise.seed").irange(0, INT64_MAX).eg("7").means("the noise's random streams"),
      number("plant.noise.position_m")
          .range(0, 100)
          .in("m")
          .eg("0.5")
          .means("standard deviation of the position error"),
      number("plant.noise.position_correlation_s")
          .range(0, 1e6)
          .optional("0")
          .in("s")
          .eg("300.0")
          .means("0: a white position error; above: a Gauss-Markov drift with this correlation time (an aided INS)"),
      number("plant.noise.heading_deg")
          .range(0, 90)
          .in("deg")
          .eg("0.2")
          .means("standard deviation of the heading error, white"),
      number("plant.noise.yaw_rate_deg_per_s")
          .range(0, 90)
          .in("deg/s")
          .eg("0.05")
          .means("standard deviation of the yaw rate error, white"),
  };
}

}  // namespace auv::params
