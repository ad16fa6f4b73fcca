// Declarations of the mission file's sections mission and vehicle (read by load_mission).
#include "auv/common/params.hpp"

namespace auv::params {

std::vector<ParamDecl> mission_section_params() {
  return {
      map("mission").titled("mission: the run").means("the run: its name, sample period, length and clock"),
      text("mission.name").eg("cable_tracking").means("the mission's name (results and metrics.json carry it)"),
      number("mission.sample_period_s")
          .range(0.01, 10)
          .in("s")
          .eg("0.5")
          .means("T, the sample period: tick k is at k T (2 Hz at 0.5)"),
      integer("mission.ticks")
          .irange(1, 100000000)
          .eg("1000")
          .means("the sample count: the mission ends at the latest on tick ticks - 1"),
      choice("mission.clock", {"lockstep", "realtime"})
          .eg("lockstep")
          .means("lockstep: as fast as the machine allows, deterministic; realtime: the plant ticks on the wall clock"),
      integer("mission.vehicle_id")
          .irange(0, 0xffffffffLL)
          .eg("1")
          .means("the vehicle's key and DDS partition (vehicle_N); --vehicle N overrides it"),
      number("mission.stall_timeout_s")
          .range(1, 3600)
          .optional("10.0")
          .in("s")
          .means("no command closing a tick (no new state, for the recorder) for this long ends the mission "
                 "(aborted); longer than two sample periods"),
      path("vehicle")
          .titled("vehicle: the vehicle file")
          .eg("../vehicles/nps_auv.yaml")
          .means("the vehicle's hydrodynamic data (config/vehicles/), relative to this file"),
  };
}

}  // namespace auv::params
