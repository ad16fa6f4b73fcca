#include "mpc_problem.hpp"

#include <algorithm>

#include "auv/common/angles.hpp"

namespace auv::mpc {

MpcProblem make_problem(const DiscreteYawModel& model, int hp, int hc, double q, double r, double u_max, double psi,
                        double yaw_rate, double psi_ref, double u_prev) {
  MpcProblem p;
  p.model = model;
  p.hp = hp;
  p.hc = hc;
  p.q = q;
  p.r = r;
  p.u_max = u_max;
  p.psi_ref = psi_ref;
  p.psi0 = psi_ref + wrap_pi(psi - psi_ref);
  p.r0 = yaw_rate;
  p.u_prev = u_prev;
  return p;
}

void repair_slew(const MpcProblem& p, double* u) {
  if (p.du_max <= 0) return;
  double prev = p.u_prev;
  for (int j = 0; j < p.hc; ++j) {
    u[j] = std::clamp(u[j], std::max(-p.u_max, prev - p.du_max), std::min(p.u_max, prev + p.du_max));
    prev = u[j];
  }
}

double cost(const MpcProblem& p, const double* u) {
  const auto& A = p.model.Ad;
  const auto& B = p.model.Bd;
  double psi = p.psi0, rate = p.r0, j = 0, prev = p.u_prev;
  for (int i = 0; i < p.hp; ++i) {
    const double ui = u[i < p.hc ? i : p.hc - 1];
    if (i < p.hc) {
      const double du = ui - prev;
      j += p.r * du * du;
      prev = ui;
    }
    const double psi_next = A(0, 0) * psi + A(0, 1) * rate + B(0) * ui;
    rate = A(1, 0) * psi + A(1, 1) * rate + B(1) * ui;
    psi = psi_next;
    const double e =
        p.ref_preview.empty() ? psi - p.psi_ref : psi - p.psi_ref - p.ref_preview[static_cast<std::size_t>(i)];
    j += p.q * e * e;
  }
  return j;
}

}  // namespace auv::mpc
