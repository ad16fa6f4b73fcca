// auv_identify's --help, --example and --interface text.
#include "identify_info.hpp"

#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"

auv::ProgramInfo auv::identify_info() {
  auv::ProgramInfo p;
  p.name = "auv_identify";
  p.summary = "fit the 2-state yaw model of paper Eq. 19 to data from the plant";
  p.usage =
      "auv_identify MISSION --out FILE [--samples N] [--amplitude-deg A] [--hold-samples H] "
      "[--seed S] [--structure full|yaw-rate]";
  p.description =
      "MISSION is a name in config/missions/ (cable_tracking) or a path to a mission file. The plant\n"
      "of the mission (its vehicle, initial state, current, sensor noise, rudder limits, RK4 inner\n"
      "steps) is driven open loop by a seeded PRBS of +-A deg held for at least H samples; heading and\n"
      "yaw rate are sampled at the mission's sample period T, and [psi r]' = [a b; c d][psi r] + [e f]'u\n"
      "is fitted by least squares on the discrete model x[k+1] = Ad x[k] + Bd u[k], then converted\n"
      "exactly to continuous time (matrix logarithm of the ZOH matrix). Structure yaw-rate (default)\n"
      "fixes a = c = 0, b = 1 (psi' = r, the kinematics) and fits d, f, e; full fits all six, and its a\n"
      "and c, which the vehicle does not have, soak up heading drift and, on closed-loop data, the\n"
      "controller's heading feedback.\n"
      "Writes FILE in the format of config/models/nps_auv_u1_5.yaml (set mpc.model of a mission to it)\n"
      "and prints a report: a..f, the fit residual, the regressor's condition number, a comparison with\n"
      "the Nomoto-derived model (step response, steady turn rate per degree of rudder) and the\n"
      "prediction errors of both on a second, fresh PRBS record (seed S+1).";
  p.interface =
      "auv_identify uses no DDS topics.\n"
      "reads:  MISSION file, and the vehicle and yaw-model files it names\n"
      "writes: FILE (the identified yaw model, YAML); the report goes to standard output\n";
  p.example = std::string(
                  "# auv_identify reads the mission file for mission.sample_period_s, vehicle (the\n"
                  "# plant's coefficients, speed and rudder limits) and plant (initial state,\n"
                  "# inner_steps, current, noise) and mpc.prediction_horizon (the horizon of the\n"
                  "# validation report); the rest is checked but not used (the experiment is open\n"
                  "# loop).\n") +
              auv::example_mission_yaml();
  p.options = {
      {"out", "FILE", "the model file to write (required), e.g. config/models/my_model.yaml"},
      {"samples", "N", "record length in samples (default 2000 = 1000 s at 2 Hz)"},
      {"amplitude-deg", "A",
       "PRBS amplitude, +-A deg of steering command (default 2; raise it when the "
       "mission's sensor noise is on: yaw-rate noise biases the fit by about "
       "var(noise)/var(r))"},
      {"hold-samples", "H", "minimum hold of each PRBS level, in samples (default 4)"},
      {"seed", "S", "PRBS seed (default 1); the validation record uses S+1"},
      {"structure", "NAME", "yaw-rate (default: a = c = 0, b = 1) or full (all of a..f)"},
      {"speed", "U",
       "fly the vehicle at U m/s instead of its speed_mps (a model for another speed: "
       "the MPC's speed schedule, mpc.model_schedule)"},
  };
  p.exit_codes = {{auv::kExitOk, "done"},
                  {auv::kExitFailure, "failure (the data could not be fitted, FILE not written)"},
                  {auv::kExitUsage, ""}};
  return p;
}
