// auv_loop_analysis's --help, --example and --interface text.
#include "loop_analysis_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"

auv::ProgramInfo auv::loop_analysis_info() {
  auv::ProgramInfo p;
  p.name = "auv_loop_analysis";
  p.summary = "poles and damping of a mission's heading loop: the unconstrained MPC on the vehicle's linearisation";
  p.usage = "auv_loop_analysis MISSION [--json]";
  p.description =
      "MISSION is a name in config/missions/ (cable_tracking) or a path to a mission file.\n"
      "Without its rudder limits the MPC of the mission (horizons, weights, yaw model: mpc.*) is a\n"
      "linear feedback u = k_psi (psi - psi_ref) + k_r r + k_u u_prev, found from the exact QP. It is\n"
      "closed around the vehicle (paper Eq. 17 at vehicle.speed_mps, the rudder held over each\n"
      "sample period T: the linearisation of both plants at straight flight) and around the MPC's own\n"
      "yaw model. Printed: the gains, every closed-loop pole z with |z|, damping zeta (from s = ln z / T)\n"
      "and period, the dominant pole (largest |z|), the least damped oscillating one, and the loop on\n"
      "the model. The actuator's slew limit and the rudder limit are not in it: a lightly damped loop\n"
      "here is one the limits turn into a limit cycle.\n"
      "--json prints one JSON object instead (scripts/robustness.sh reads it).";
  p.interface =
      "auv_loop_analysis uses no DDS topics.\n"
      "reads:  MISSION file, and the vehicle and yaw-model files it names\n"
      "writes: the analysis, on standard output\n";
  p.example = std::string(
                  "# auv_loop_analysis reads vehicle (coefficients, speed), mission.sample_period_s\n"
                  "# and mpc:\n") +
              auv::example_mission_yaml();
  p.options = {{"json", "", "one JSON object on standard output"}};
  p.exit_codes = {{auv::kExitOk, "printed (a loop unstable on the vehicle is printed, not an error)"},
                  {auv::kExitFailure, ""},
                  {auv::kExitUsage, ""}};
  return p;
}
