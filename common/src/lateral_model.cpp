#include "auv/common/lateral_model.hpp"

#include <cmath>
#include <stdexcept>

namespace auv::plant {

LateralModel build_lateral_model(const VehicleParams& veh, double U) {
  const auto& c = veh.prime;
  const double L = veh.length_m;
  const double half_rho = 0.5 * veh.rho_kgpm3;
  const double r2 = half_rho * L * L, r3 = r2 * L, r4 = r3 * L, r5 = r4 * L;
  const double m = veh.weight_n / veh.g_mps2;
  const double mzg = m * veh.zg_m;
  const double mgbg = veh.weight_n * veh.zg_m;  // roll restoring moment per rad (B = W)

  // Added mass: Yvdot x r3; Yrdot, Ypdot, Nvdot, Kvdot x r4; Nrdot, Npdot, Krdot, Kpdot x r5.
  const double Yvd = c.yvdot * r3, Yrd = c.yrdot * r4, Ypd = c.ypdot * r4;
  const double Nvd = c.nvdot * r4, Nrd = c.nrdot * r5, Npd = c.npdot * r5;
  const double Kvd = c.kvdot * r4, Krd = c.krdot * r5, Kpd = c.kpdot * r5;
  // Damping (times U): Yv x r2; Yr, Yp, Nv, Kv x r3; Nr, Np, Kr, Kp x r4.
  const double Yuv = c.yv * r2, Yur = c.yr * r3, Yup = c.yp * r3;
  const double Nuv = c.nv * r3, Nur = c.nr * r4, Nup = c.np * r4;
  const double Kuv = c.kv * r3, Kur = c.kr * r4, Kup = c.kp * r4;
  // Steering (times U^2): Ydr x r2, Ndr and Kdr x r3.
  const double Yuud = c.ydr * r2, Nuud = c.ndr * r3, Kuud = c.kdr * r3;
  const double Ixz = veh.ixz_kgm2;

  LateralModel lm;
  lm.E << m - Yvd, -Yrd, 0, -(Ypd + mzg), 0, -Nvd, veh.iz_kgm2 - Nrd, 0, -Ixz - Npd, 0, 0, 0, 1, 0, 0, -(Kvd + mzg),
      -Ixz - Krd, 0, veh.ix_kgm2 - Kpd, 0, 0, 0, 0, 0, 1;
  lm.F << Yuv * U, (Yur - m) * U, 0, Yup * U, 0, Nuv * U, Nur * U, 0, Nup * U, 0, 0, 1, 0, 0, 0, Kuv * U,
      (Kur + mzg) * U, 0, Kup * U, -mgbg, 0, 0, 0, 1, 0;
  // The paper steers with the upper and lower bow canards, both driven by one command. The published
  // derivatives are those of the whole steering set: each of the N surfaces gives 1/N of them.
  const int n = veh.steering_surfaces;
  Vector5 whole;
  whole << Yuud * U * U, Nuud * U * U, 0, Kuud * U * U, 0;
  lm.G_surfaces = (whole / n).replicate(1, n);
  lm.surfaces_per_command = Eigen::VectorXd::Ones(n);
  lm.G = lm.G_surfaces * lm.surfaces_per_command;
  const Eigen::FullPivLU<Matrix5> lu(lm.E);
  if (!lu.isInvertible()) throw std::invalid_argument("the mass matrix E of " + veh.name + " is singular");
  lm.A = lu.solve(lm.F);
  lm.B = lu.solve(lm.G);
  return lm;
}

NomotoModel nomoto_from_sway_yaw(const VehicleParams& veh, double U) {
  const LateralModel lm = build_lateral_model(veh, U);
  // Sway-yaw pair: rows/columns v, r of E, F and G; roll and heading dropped.
  Eigen::Matrix2d M, N;
  M << lm.E(kV, kV), lm.E(kV, kR), lm.E(kR, kV), lm.E(kR, kR);
  N << lm.F(kV, kV), lm.F(kV, kR), lm.F(kR, kV), lm.F(kR, kR);
  const Eigen::Vector2d b(lm.G(kV), lm.G(kR));
  const Eigen::Matrix2d A = M.inverse() * N;
  const Eigen::Vector2d B = M.inverse() * b;
  // r(s)/u(s) = (B_r s + (A_rv B_v - A_vv B_r)) / (s^2 - tr(A) s + det(A))
  const double tr = A.trace(), det = A.determinant();
  const double num1 = B(1), num0 = A(1, 0) * B(0) - A(0, 0) * B(1);
  const double disc = tr * tr - 4 * det;
  if (disc < 0 || det <= 0)
    throw std::invalid_argument("the sway-yaw model of " + veh.name + " has no two real stable poles");
  const double p1 = 0.5 * (tr + std::sqrt(disc)), p2 = 0.5 * (tr - std::sqrt(disc));  // both < 0
  NomotoModel n;
  n.K = num0 / det;
  n.T1 = -1.0 / p1;
  n.T2 = -1.0 / p2;
  n.T3 = num1 / num0;  // zero at s = -num0/num1: time constant num1/num0
  n.T = n.T1 + n.T2 - n.T3;
  return n;
}

}  // namespace auv::plant
