// auv_loop_analysis: the linear analysis of a mission's heading loop. The unconstrained MPC is a
// linear feedback; closed around the vehicle's linearisation its poles say whether, and how much,
// the loop rings before any limit is reached (services/loop_analysis/loop_analysis.hpp). No DDS.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"
#include "loop_analysis.hpp"
#include "loop_analysis_info.hpp"

namespace {

std::string complex_text(std::complex<double> z) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.4f%+.4fi", z.real(), z.imag());
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::loop_analysis_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::MissionConfig mission = auv::load_mission_or_exit(cli, info.name);
  try {
    const auto a = auv::analysis::analyse_loop(mission);
    if (cli.flag("json")) {
      std::printf("%s\n", auv::analysis::to_json(mission, a).c_str());
      return auv::kExitOk;
    }
    std::printf("%s: heading loop at %.3g m/s, T = %g s, Hp %d, Hc %d, q %g, r %g\n", mission.name.c_str(),
                mission.vehicle.speed_mps, mission.sample_period_s, mission.mpc.prediction_horizon,
                mission.mpc.control_horizon, mission.mpc.q, mission.mpc.r);
    std::printf("unconstrained MPC: u = %.4f (psi - psi_ref) %+.4f r %+.4f u_prev\n\n", a.gains.k_psi, a.gains.k_r,
                a.gains.k_u);
    std::printf("| pole z | abs(z) | damping | period [s] |\n|---|---|---|---|\n");
    for (const auto& p : a.poles)
      std::printf("| %s | %.4f | %.3f | %s |\n", complex_text(p.z).c_str(), p.magnitude, p.damping,
                  p.period_s > 0 ? std::to_string(p.period_s).substr(0, 6).c_str() : "-");
    std::printf("\ndominant pole: |z| = %.4f, damping %.3f (%s on the vehicle)\n", a.dominant.magnitude,
                a.dominant.damping, a.stable ? "stable" : "UNSTABLE");
    std::printf("least damped oscillation: damping %.3f, period %.1f s, |z| = %.4f\n", a.least_damped.damping,
                a.least_damped.period_s, a.least_damped.magnitude);
    std::printf("on the MPC's own yaw model: dominant |z| = %.4f, damping %.3f\n", a.model_dominant.magnitude,
                a.model_dominant.damping);
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << info.name << ": " << e.what() << "\n";
    return auv::kExitFailure;
  }
}
