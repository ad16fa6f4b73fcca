// Declarations of the mission file's section goal: when a mission counts as a success
// (metrics.json outcome goal_reached), read by load_mission into GoalParams.
#include "auv/common/params.hpp"

namespace auv::params {

std::vector<ParamDecl> goal_section_params() {
  return {
      map("goal")
          .titled("goal: when the mission is a success")
          .optional_none("every key below at its default")
          .means("waypoints: every one accepted; cable: the offset held; both: a calm vehicle over the last hold_s"),
      number("goal.offset_tolerance_m")
          .range(0.001, 1e6)
          .or_when_map_absent("1.0")
          .in("m")
          .when("guidance.law", {"pure_pursuit", "png"})
          .eg("1.0")
          .means("cable: |offset error| within this over the last hold_s"),
      number("goal.hold_s")
          .range(0, 1e9)
          .optional("50.0")
          .in("s")
          .means(
              "the window at the mission's end the goal is judged over (at most the mission: ticks x sample_period_s)"),
      map("goal.calm")
          .optional_none("the defaults below")
          .means("a calm vehicle over the last hold_s: swings, max - min"),
      number("goal.calm.rudder_swing_max_deg")
          .range(0.01, 180)
          .optional("10.0")
          .in("deg")
          .means("how far the rudder command may swing"),
      number("goal.calm.heading_swing_max_deg")
          .range(0.01, 360)
          .optional("6.0")
          .in("deg")
          .means("how far psi - psi_ref may swing (a steady crab angle is no swing)"),
      map("goal.limit_cycle")
          .optional_none("the defaults below")
          .means("a sustained oscillation: anywhere an event, within the last hold_s no goal"),
      number("goal.limit_cycle.rudder_swing_deg")
          .range(0.1, 180)
          .optional("10.0")
          .in("deg")
          .means("each half cycle of the rudder swings at least this, peak to peak"),
      number("goal.limit_cycle.heading_swing_deg")
          .range(0.1, 360)
          .optional("4.0")
          .in("deg")
          .means("the same for the heading error"),
      integer("goal.limit_cycle.periods").irange(1, 100).optional("3").means("for at least this many periods"),
      number("goal.limit_cycle.max_period_s")
          .range(0.02, 1e6)
          .at_least("mission.sample_period_s", 2)
          .optional("60.0")
          .in("s")
          .means("of at most this period (slower swings are manoeuvres); at least two sample periods"),
  };
}

}  // namespace auv::params
