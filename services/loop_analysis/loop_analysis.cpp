#include "loop_analysis.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "auv/common/json.hpp"
#include "auv/common/lateral_model.hpp"
#include "mpc_controller.hpp"
#include "yaw_model.hpp"

namespace auv::analysis {

FeedbackGains unconstrained_gains(const MpcParams& mpc, double period_s) {
  MpcParams p = mpc;
  p.solver = SolverKind::kQp;  // the exact optimum: the law itself, not a GA's sample of it
  p.offset_free.enabled = false;
  // Probes small enough that no limit is reached: the optimum is then linear in the inputs.
  constexpr double kProbe = 1e-4;
  auto first_move = [&](double psi, double r, double u_prev) {
    mpc::MpcController c(p, period_s);  // fresh: no history
    mpc::MpcInput in;
    in.psi = psi;
    in.r = r;
    in.u_prev = u_prev;
    return c.step(in).delta / kProbe;
  };
  FeedbackGains g;
  g.k_psi = first_move(kProbe, 0, 0);
  g.k_r = first_move(0, kProbe, 0);
  g.k_u = first_move(0, 0, kProbe);
  return g;
}

Pole make_pole(std::complex<double> z, double period_s) {
  Pole p;
  p.z = z;
  p.magnitude = std::abs(z);
  if (p.magnitude < 1e-12) return p;  // a deadbeat pole: no dynamics
  const std::complex<double> s = std::log(z) / period_s;
  p.damping = -s.real() / std::abs(s);
  p.period_s = std::abs(s.imag()) > 1e-12 ? 2 * M_PI / std::abs(s.imag()) : 0.0;
  return p;
}

namespace {

// The poles of the loop x' = Ad x + Bd u, u = K x + k_u u_prev, on z = [x; u_prev].
template <int N>
std::vector<Pole> closed_loop_poles(const Eigen::Matrix<double, N, N>& Ad, const Eigen::Matrix<double, N, 1>& Bd,
                                    const Eigen::Matrix<double, 1, N>& K, double k_u, double period_s) {
  Eigen::Matrix<double, N + 1, N + 1> cl;
  cl.template topLeftCorner<N, N>() = Ad + Bd * K;
  cl.template topRightCorner<N, 1>() = Bd * k_u;
  cl.template bottomLeftCorner<1, N>() = K;
  cl(N, N) = k_u;
  const Eigen::EigenSolver<Eigen::Matrix<double, N + 1, N + 1>> es(cl, false);
  std::vector<Pole> poles;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) poles.push_back(make_pole(es.eigenvalues()(i), period_s));
  std::sort(poles.begin(), poles.end(), [](const Pole& a, const Pole& b) { return a.magnitude > b.magnitude; });
  return poles;
}

}  // namespace

LoopAnalysis analyse_loop(const MissionConfig& mission) {
  const double T = mission.sample_period_s;
  LoopAnalysis a;
  a.gains = unconstrained_gains(mission.mpc, T);

  // The vehicle: Eq. 17 at its speed, the rudder held over the period (exact ZOH). At straight
  // flight the nonlinear plant's linearisation is this model (cross-flow drag is quadratic in v, r;
  // surge decouples at first order), so one analysis serves both plants.
  const plant::LateralModel lm = plant::build_lateral_model(mission.vehicle, mission.vehicle.speed_mps);
  Eigen::Matrix<double, 6, 6> aug = Eigen::Matrix<double, 6, 6>::Zero();
  aug.topLeftCorner<5, 5>() = lm.A * T;
  aug.topRightCorner<5, 1>() = lm.B * T;
  const Eigen::Matrix<double, 6, 6> e = aug.exp();
  const Eigen::Matrix<double, 5, 5> Ad = e.topLeftCorner<5, 5>();
  const Eigen::Matrix<double, 5, 1> Bd = e.topRightCorner<5, 1>();
  Eigen::Matrix<double, 1, 5> K = Eigen::Matrix<double, 1, 5>::Zero();
  K(plant::kPsi) = a.gains.k_psi;
  K(plant::kR) = a.gains.k_r;
  a.poles = closed_loop_poles<5>(Ad, Bd, K, a.gains.k_u, T);
  a.dominant = a.poles.front();
  a.stable = a.dominant.magnitude < 1.0;
  a.least_damped = a.dominant;
  bool oscillating = false;
  for (const Pole& p : a.poles)
    if (p.period_s > 0 && (!oscillating || p.damping < a.least_damped.damping)) a.least_damped = p, oscillating = true;

  // The MPC's own prediction model, [psi r], closed the same way.
  const mpc::DiscreteYawModel m = mpc::discretise_zoh(mission.mpc.model, T);
  const Eigen::Matrix<double, 1, 2> Km(a.gains.k_psi, a.gains.k_r);
  a.model_dominant = closed_loop_poles<2>(m.Ad, m.Bd, Km, a.gains.k_u, T).front();
  return a;
}

namespace {
// %.10g, as the text output: the double nearest that text; null when not finite.
Json figure(double v) {
  if (!std::isfinite(v)) return Json(nullptr);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return Json(std::strtod(buf, nullptr));
}
Json pole_json(const Pole& p) {
  return {{"re", figure(p.z.real())},
          {"im", figure(p.z.imag())},
          {"magnitude", figure(p.magnitude)},
          {"damping", figure(p.damping)},
          {"period_s", figure(p.period_s)}};
}
}  // namespace

std::string to_json(const MissionConfig& mission, const LoopAnalysis& a) {
  Json j;
  j["mission"] = mission.name;
  j["speed_mps"] = figure(mission.vehicle.speed_mps);
  j["k_psi"] = figure(a.gains.k_psi);
  j["k_r"] = figure(a.gains.k_r);
  j["k_u"] = figure(a.gains.k_u);
  j["stable"] = a.stable;
  j["dominant"] = pole_json(a.dominant);
  j["least_damped"] = pole_json(a.least_damped);
  j["model_dominant"] = pole_json(a.model_dominant);
  return dump_json(j);
}

}  // namespace auv::analysis
