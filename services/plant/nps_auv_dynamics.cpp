// The equations are those of cybergalactic/MSS CRAFT/AUV/models/npsauv.m @736a3d1 (see the header for
// what is kept and why); the code is this project's own.
#include "nps_auv_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace auv::plant {
namespace {

// Strips of the cross-flow drag integral over the body, -L/2..L/2.
constexpr int kCrossFlowStrips = 10;

// eta = advance n / u is evaluated at a surge of at least this much: the plant is never that slow
// (state_fault ends a flight whose surge is not positive), but the derivative must stay finite.
constexpr double kMinSurgeForEta = 1e-6;

}  // namespace

NpsAuvModel build_nps_auv_model(const VehicleParams& veh) {
  if (!veh.nonlinear)
    throw std::invalid_argument("vehicle " + veh.name +
                                " has no nonlinear coefficients (vehicle file section nonlinear)");
  const auto& c = veh.prime;
  const auto& n = *veh.nonlinear;
  const double L = veh.length_m;
  const double half_rho = 0.5 * veh.rho_kgpm3;
  const double r2 = half_rho * L * L, r3 = r2 * L, r4 = r3 * L, r5 = r4 * L;

  NpsAuvModel m;
  m.L = L;
  m.mass = veh.weight_n / veh.g_mps2;
  m.mass_zg = m.mass * veh.zg_m;
  m.weight_zg = veh.weight_n * veh.zg_m;  // B = W, buoyancy at the origin
  m.ixy = n.ixy_kgm2;
  m.iyz = n.iyz_kgm2;

  // MRB + MA on [u v p r] (Fossen 2021 ch. 3, as npsauv.m builds them). Added mass scales as in the
  // linear model: Xudot', Yvdot' x r3; Yrdot', Ypdot', Nvdot', Kvdot' x r4; Nrdot', Npdot', Krdot', Kpdot' x r5.
  const double ixz = veh.ixz_kgm2;
  m.M << m.mass - n.xudot * r3, 0, 0, 0, 0, m.mass - c.yvdot * r3, -m.mass_zg - c.ypdot * r4, -c.yrdot * r4, 0,
      -m.mass_zg - c.kvdot * r4, veh.ix_kgm2 - c.kpdot * r5, -ixz - c.krdot * r5, 0, -c.nvdot * r4, -ixz - c.npdot * r5,
      veh.iz_kgm2 - c.nrdot * r5;
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(m.M);
  if (!lu.isInvertible()) throw std::invalid_argument("the mass matrix of " + veh.name + " is singular");
  m.M_inv = lu.inverse();

  // Surge X_h of npsauv.m with w = q = 0 and xG = yG = 0: the rigid body's m v r and -m zG p r join
  // Xvr' and Xpr'.
  m.Xvv = r2 * n.xvv;
  m.Xvr = m.mass + r3 * n.xvr;
  m.Xvp = r3 * n.xvp;
  m.Xrr = r4 * n.xrr;
  m.Xpr = r4 * n.xpr - m.mass_zg;
  m.Xpp = r4 * n.xpp;
  m.Xrdr = r3 * n.xrdr;
  m.Xvdr = r2 * n.xvdr;
  m.Xdrdr = r2 * n.xdrdr;
  m.propulsion = r2 * n.cd0;

  m.Yuv = c.yv * r2;
  m.Yur = c.yr * r3;
  m.Yup = c.yp * r3;
  m.Yuud = c.ydr * r2;
  m.Kuv = c.kv * r3;
  m.Kur = c.kr * r4;
  m.Kup = c.kp * r4;
  m.Kuud = c.kdr * r3;
  m.Kpn = n.kpn * r4;
  m.Nuv = c.nv * r3;
  m.Nur = c.nr * r4;
  m.Nup = c.np * r4;
  m.Nuud = c.ndr * r3;

  m.cross_flow = half_rho * n.cdy * n.hx_m;
  m.advance_m_per_rad = n.advance_m_per_rad;
  m.thrust_ct = n.thrust_ct;
  // Straight flight at the vehicle's speed is the equilibrium: eta = 1 there, Xprop = 0.
  m.shaft_speed_radps = veh.speed_mps / n.advance_m_per_rad;
  return m;
}

double propeller_epsilon(const NpsAuvModel& m, double eta) {
  // npsauv.m: epsilon = -1 + sign(n)/sign(u) (sqrt(Ct + 1) - 1) / (sqrt(Ct1 + 1) - 1) with
  // Ct = 0.008 L^2 |eta| eta / 2 and Ct1 its value at eta = 1. n > 0 and u > 0 here: the sign factor is 1.
  const double k = m.thrust_ct * m.L * m.L / 2;
  return -1 + (std::sqrt(k * std::abs(eta) * eta + 1) - 1) / (std::sqrt(k + 1) - 1);
}

Eigen::Vector4d nps_auv_forces(const NpsAuvModel& m, const NpsState& s, double delta) {
  const double u = s(nps::kU), v = s(nps::kV), p = s(nps::kP), r = s(nps::kR), phi = s(nps::kPhi);
  const double an = m.advance_m_per_rad * m.shaft_speed_radps;
  const double eta = an / std::max(u, kMinSurgeForEta);

  // Propulsion Xprop' = Cd0' (|eta| eta - 1) times r2 u^2: for u > 0 that is r2 Cd0' (an |an| - u^2),
  // written so to stay finite as u -> 0. The propeller sees the water, so eta uses u through the
  // water (npsauv.m takes eta from the absolute u and the force from u_r).
  const double x_prop = m.propulsion * (an * std::abs(an) - u * std::abs(u));
  const double X = m.Xvv * v * v + m.Xvr * v * r + m.Xvp * v * p + m.Xrr * r * r + m.Xpr * p * r + m.Xpp * p * p +
                   m.Xrdr * u * r * delta + m.Xvdr * u * v * delta + m.Xdrdr * u * u * delta * delta + x_prop;

  // Cross-flow drag by strip theory: each strip at x along the body sees the sway v + x r and is
  // dragged by (rho/2) Cdy Hx (v + x r) |v + x r| per metre. Midpoint rule on 10 strips of L/10:
  // it covers exactly the length L (npsauv.m sums 11 points -L/2..L/2, each times L/10, i.e. 1.1 L:
  // 10 % more drag in pure sway).
  double y_cf = 0, n_cf = 0;
  const double dx = m.L / kCrossFlowStrips;
  for (int i = 0; i < kCrossFlowStrips; ++i) {
    const double x = -m.L / 2 + (i + 0.5) * dx;
    const double sway = v + x * r;
    const double load = m.cross_flow * sway * std::abs(sway) * dx;
    y_cf -= load;
    n_cf -= load * x;
  }

  // -m u r: the rigid body's Coriolis in sway; m zG u r in roll; the Ixy, Iyz products of inertia
  // give -Ixy p r - Iyz r^2 in roll and Ixy p^2 + Iyz p r in yaw (q = 0).
  const double Y = m.Yuv * u * v + m.Yur * u * r + m.Yup * u * p - m.mass * u * r + m.Yuud * u * u * delta + y_cf;
  const double K = m.Kuv * u * v + m.Kur * u * r + m.Kup * u * p + m.mass_zg * u * r - m.ixy * p * r - m.iyz * r * r +
                   m.Kuud * u * u * delta + m.Kpn * u * p * propeller_epsilon(m, eta) - m.weight_zg * std::sin(phi);
  const double N =
      m.Nuv * u * v + m.Nur * u * r + m.Nup * u * p + m.ixy * p * p + m.iyz * p * r + m.Nuud * u * u * delta + n_cf;
  return {X, Y, K, N};
}

NpsState nps_auv_derivative(const NpsAuvModel& m, const NpsState& s, double delta, double current_x_mps,
                            double current_y_mps) {
  const Eigen::Vector4d accel = m.M_inv * nps_auv_forces(m, s, delta);
  const double u = s(nps::kU), v = s(nps::kV), phi = s(nps::kPhi), psi = s(nps::kPsi);
  NpsState d;
  d(nps::kU) = accel(0);
  d(nps::kV) = accel(1);
  d(nps::kP) = accel(2);
  d(nps::kR) = accel(3);
  // Euler-angle kinematics with theta = 0; the current adds to the velocity over ground.
  d(nps::kX) = u * std::cos(psi) - v * std::sin(psi) * std::cos(phi) + current_x_mps;
  d(nps::kY) = u * std::sin(psi) + v * std::cos(psi) * std::cos(phi) + current_y_mps;
  d(nps::kPhi) = s(nps::kP);
  d(nps::kPsi) = s(nps::kR) * std::cos(phi);
  return d;
}

}  // namespace auv::plant
