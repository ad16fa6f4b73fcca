#include "qp_solver.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace auv::mpc {

QuadraticForm quadratic_form(const MpcProblem& p) {
  const int hc = p.hc, hp = p.hp;
  // Heading predictions are affine in U: psi = psi_free + Phi U (u held at U[hc-1] after hc).
  Eigen::VectorXd psi_free(hp);
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(hp, hc);
  {
    Eigen::Vector2d x(p.psi0, p.r0);
    for (int i = 0; i < hp; ++i) {
      x = p.model.Ad * x;
      psi_free(i) = x(0);
    }
  }
  for (int j = 0; j < hc; ++j) {
    Eigen::Vector2d x = Eigen::Vector2d::Zero();  // response to a unit move j alone
    for (int i = 0; i < hp; ++i) {
      const double u = (std::min(i, hc - 1) == j) ? 1.0 : 0.0;
      x = p.model.Ad * x + p.model.Bd * u;
      phi(i, j) = x(0);
    }
  }
  // Moves: du = D U - d0, with d0 = (u_prev, 0, ...).
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(hc, hc);
  for (int j = 1; j < hc; ++j) D(j, j - 1) = -1.0;
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(hc);
  d0(0) = p.u_prev;
  Eigen::VectorXd e_free = psi_free.array() - p.psi_ref;
  if (!p.ref_preview.empty()) e_free -= Eigen::Map<const Eigen::VectorXd>(p.ref_preview.data(), hp);

  QuadraticForm f;
  f.H = 2.0 * (p.q * phi.transpose() * phi + p.r * D.transpose() * D);
  f.g = 2.0 * (p.q * phi.transpose() * e_free - p.r * D.transpose() * d0);
  f.c = p.q * e_free.squaredNorm() + p.r * d0.squaredNorm();
  return f;
}

QpResult solve_box_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, double lo, double hi) {
  const int n = static_cast<int>(g.size());
  // state: 0 free, -1 at lo, +1 at hi. Start with every variable free at the point of the box
  // nearest 0 (0 itself for the rudder's symmetric box): feasible, which is all a primal active-set
  // method needs; the first iteration then steps towards the unconstrained optimum.
  std::vector<int> state(n, 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n).cwiseMax(lo).cwiseMin(hi);
  QpResult res;
  for (int iter = 0; iter < 10 * n + 50; ++iter) {
    res.iterations = iter + 1;
    std::vector<int> free;
    for (int i = 0; i < n; ++i)
      if (state[i] == 0) free.push_back(i);
    // Minimiser over the free variables with the fixed ones held.
    Eigen::VectorXd target = x;
    if (!free.empty()) {
      const int m = static_cast<int>(free.size());
      Eigen::MatrixXd Hff(m, m);
      Eigen::VectorXd rhs(m);
      for (int a = 0; a < m; ++a) {
        rhs(a) = -g(free[a]);
        for (int i = 0; i < n; ++i)
          if (state[i] != 0) rhs(a) -= H(free[a], i) * x(i);
        for (int b = 0; b < m; ++b) Hff(a, b) = H(free[a], free[b]);
      }
      const Eigen::VectorXd xf = Hff.llt().solve(rhs);
      for (int a = 0; a < m; ++a) target(free[a]) = xf(a);
    }
    // Step towards it as far as the box allows.
    double alpha = 1.0;
    int blocking = -1;
    for (int i : free) {
      const double d = target(i) - x(i);
      if (d > 0 && x(i) + d > hi) {
        const double a = (hi - x(i)) / d;
        if (a < alpha) {
          alpha = a;
          blocking = i;
        }
      } else if (d < 0 && x(i) + d < lo) {
        const double a = (lo - x(i)) / d;
        if (a < alpha) {
          alpha = a;
          blocking = i;
        }
      }
    }
    for (int i : free) x(i) += alpha * (target(i) - x(i));
    if (blocking >= 0) {
      const bool upper = target(blocking) > x(blocking) || std::abs(x(blocking) - hi) < 1e-15;
      x(blocking) = upper ? hi : lo;
      state[blocking] = upper ? +1 : -1;
      continue;
    }
    // At the free minimiser: check the multipliers of the bounds held.
    const Eigen::VectorXd grad = H * x + g;
    int worst = -1;
    double worst_violation = 1e-12 * (1.0 + grad.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      // At lo the cost must not decrease upwards (grad >= 0); at hi not downwards (grad <= 0).
      const double violation = state[i] < 0 ? -grad(i) : state[i] > 0 ? grad(i) : 0.0;
      if (violation > worst_violation) {
        worst_violation = violation;
        worst = i;
      }
    }
    if (worst < 0) break;  // KKT conditions hold: optimal
    state[worst] = 0;
  }
  res.u = x;
  res.cost = 0.5 * x.dot(H * x) + g.dot(x);
  return res;
}

QpResult solve_inequality_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                             const Eigen::VectorXd& b, Eigen::VectorXd x) {
  const int n = static_cast<int>(g.size()), m = static_cast<int>(b.size());
  std::vector<int> working;
  std::vector<bool> in_working(m, false);
  QpResult res;
  const double tol = 1e-12;
  for (int iter = 0; iter < 10 * (n + m) + 50; ++iter) {
    res.iterations = iter + 1;
    const int w = static_cast<int>(working.size());
    // The step p and the multipliers of the working set: [H A_W'; A_W 0] [p; lambda] = [-grad; 0].
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + w, n + w);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + w);
    kkt.topLeftCorner(n, n) = H;
    rhs.head(n) = -(H * x + g);
    for (int k = 0; k < w; ++k) {
      kkt.block(n + k, 0, 1, n) = A.row(working[k]);
      kkt.block(0, n + k, n, 1) = A.row(working[k]).transpose();
    }
    // Least squares: a working set with a dependent row (two bounds on one move that coincide) still solves.
    const Eigen::VectorXd sol = kkt.completeOrthogonalDecomposition().solve(rhs);
    const Eigen::VectorXd step = sol.head(n);
    if (step.cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + x.cwiseAbs().maxCoeff())) {
      int worst = -1;
      double most_negative = -tol * (1.0 + rhs.cwiseAbs().maxCoeff());
      for (int k = 0; k < w; ++k)
        if (sol(n + k) < most_negative) most_negative = sol(n + k), worst = k;
      if (worst < 0) break;  // KKT conditions hold: optimal
      in_working[working[worst]] = false;
      working.erase(working.begin() + worst);
      continue;
    }
    double alpha = 1.0;
    int blocking = -1;
    for (int i = 0; i < m; ++i) {
      if (in_working[i]) continue;
      const double ap = A.row(i).dot(step);
      if (ap <= tol) continue;
      const double a = std::max(0.0, (b(i) - A.row(i).dot(x)) / ap);
      if (a < alpha) alpha = a, blocking = i;
    }
    x += alpha * step;
    if (blocking >= 0) {
      working.push_back(blocking);
      in_working[blocking] = true;
    }
  }
  res.u = x;
  res.cost = 0.5 * x.dot(H * x) + g.dot(x);
  return res;
}

namespace {
// The box and slew constraints of the moves as A u <= b: u_j <= u_max, -u_j <= u_max, and
// u_j - u_{j-1} <= du_max, u_{j-1} - u_j <= du_max with u_{-1} the rudder in place.
void slew_constraints(const MpcProblem& p, Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  const int n = p.hc;
  A = Eigen::MatrixXd::Zero(4 * n, n);
  b = Eigen::VectorXd::Zero(4 * n);
  for (int j = 0; j < n; ++j) {
    A(4 * j, j) = 1, b(4 * j) = p.u_max;
    A(4 * j + 1, j) = -1, b(4 * j + 1) = p.u_max;
    A(4 * j + 2, j) = 1, A(4 * j + 3, j) = -1;
    if (j > 0) A(4 * j + 2, j - 1) = -1, A(4 * j + 3, j - 1) = 1;
    b(4 * j + 2) = p.du_max + (j == 0 ? p.u_prev : 0.0);
    b(4 * j + 3) = p.du_max - (j == 0 ? p.u_prev : 0.0);
  }
}
}  // namespace

QpResult solve_exact(const MpcProblem& p) {
  const QuadraticForm f = quadratic_form(p);
  QpResult r;
  // The rudder in place reachable within the box: hold it (feasible for both limits). A rudder
  // beyond the MPC's own limit by more than a slew step leaves no feasible plan: the box alone then.
  const double held = std::clamp(p.u_prev, -p.u_max, p.u_max);
  if (p.du_max > 0 && std::abs(held - p.u_prev) <= p.du_max) {
    Eigen::MatrixXd A;
    Eigen::VectorXd b;
    slew_constraints(p, A, b);
    r = solve_inequality_qp(f.H, f.g, A, b, Eigen::VectorXd::Constant(p.hc, held));
  } else {
    r = solve_box_qp(f.H, f.g, -p.u_max, p.u_max);
  }
  r.cost = cost(p, r.u.data());  // the same cost function the GA is scored with
  return r;
}

}  // namespace auv::mpc
