// The exact MPC solver: optimal on the box, matching a brute-force search, and never beaten by the GA.
#include <gtest/gtest.h>

#include <cmath>

#include "auv/common/angles.hpp"
#include "auv/common/random.hpp"
#include "ga_optimizer.hpp"
#include "qp_solver.hpp"

using namespace auv;
using namespace auv::mpc;

namespace {

// A random but realistic tick: Nomoto-like models around the NPS vehicle's, any heading error,
// yaw rate and rudder in place; sometimes a full (a, c != 0) model and other horizons.
MpcProblem random_problem(Random& rng, int hp = 5, int hc = 3) {
  YawModelParams m;
  const double T = rng.uniform(2.0, 10.0), K = -rng.uniform(0.1, 0.6);
  m.b = 1;
  m.d = -1 / T;
  m.f = K / T;
  if (rng.uniform() < 0.3) {
    m.a = rng.uniform(-0.05, 0.05);
    m.c = rng.uniform(-0.02, 0.02);
    m.e = rng.uniform(-0.01, 0.01);
  }
  const DiscreteYawModel d = discretise_zoh(m, 0.5);
  return make_problem(d, hp, hc, rng.uniform(0.1, 5), rng.uniform(0.01, 2), deg2rad(25), rng.uniform(-kPi, kPi),
                      rng.uniform(-0.1, 0.1), rng.uniform(-kPi, kPi), rng.uniform(-deg2rad(25), deg2rad(25)));
}

// Whether the moves keep the slew limit of the problem (any, when it has none).
bool within_slew(const MpcProblem& p, const std::vector<double>& u, double tol = 1e-12) {
  if (p.du_max <= 0) return true;
  double prev = p.u_prev;
  for (double v : u) {
    if (std::abs(v - prev) > p.du_max + tol) return false;
    prev = v;
  }
  return true;
}

// Brute force: a grid of the box (the feasible part of it), then a finer grid around the best
// point, three times.
double brute_force(const MpcProblem& p, std::vector<double>& best_u) {
  const int n = p.hc;
  std::vector<double> center(n, 0.0), u(n);
  double half = p.u_max, best = 1e300;
  for (int level = 0; level < 4; ++level) {
    const int steps = 21;
    std::vector<int> idx(n, 0);
    while (true) {
      for (int k = 0; k < n; ++k) {
        const double v = center[k] - half + 2 * half * idx[k] / (steps - 1);
        u[k] = std::clamp(v, -p.u_max, p.u_max);
      }
      const double c = within_slew(p, u) ? cost(p, u.data()) : 1e300;  // infeasible points do not count
      if (c < best) {
        best = c;
        best_u = u;
      }
      int k = 0;
      while (k < n && ++idx[k] == steps) idx[k++] = 0;
      if (k == n) break;
    }
    center = best_u;
    half /= 8;
  }
  return best;
}

}  // namespace

TEST(QuadraticForm, ReproducesTheCostFunctionExactly) {
  Random rng(11);
  for (int t = 0; t < 200; ++t) {
    const MpcProblem p = random_problem(rng);
    const QuadraticForm f = quadratic_form(p);
    Eigen::VectorXd u(3);
    for (int k = 0; k < 3; ++k) u(k) = rng.uniform(-p.u_max, p.u_max);
    const double quad = 0.5 * u.dot(f.H * u) + f.g.dot(u) + f.c;
    EXPECT_NEAR(quad, cost(p, u.data()), 1e-10 * (1 + cost(p, u.data())));
  }
}

TEST(ExactQp, MatchesABruteForceGridSearchOnRandomInstances) {
  Random rng(2026);
  int on_bound = 0;
  for (int t = 0; t < 300; ++t) {
    const MpcProblem p = random_problem(rng);
    const QpResult qp = solve_exact(p);
    std::vector<double> grid_u;
    const double grid = brute_force(p, grid_u);
    // The grid can only come close from above; the QP must never be worse than the grid.
    EXPECT_LE(qp.cost, grid + 1e-12 * (1 + grid)) << "instance " << t;
    EXPECT_NEAR(qp.cost, grid, 1e-6 * (1 + grid)) << "instance " << t;
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::abs(qp.u(k)), p.u_max + 1e-15);
      if (std::abs(std::abs(qp.u(k)) - p.u_max) < 1e-12) ++on_bound;
    }
  }
  EXPECT_GT(on_bound, 50);  // the random instances do exercise the constraints
}

TEST(ExactQp, SatisfiesTheOptimalityConditions) {
  // KKT on a box: zero gradient on free variables, gradient pointing out of the box on bounds.
  Random rng(7);
  for (int t = 0; t < 500; ++t) {
    const int hc = 1 + static_cast<int>(rng.below(6));
    const MpcProblem p = random_problem(rng, hc + static_cast<int>(rng.below(6)), hc);
    const QuadraticForm f = quadratic_form(p);
    const QpResult r = solve_box_qp(f.H, f.g, -p.u_max, p.u_max);
    const Eigen::VectorXd grad = f.H * r.u + f.g;
    const double tol = 1e-9 * (1 + f.g.cwiseAbs().maxCoeff());
    for (int k = 0; k < hc; ++k) {
      if (r.u(k) >= p.u_max - 1e-12) EXPECT_LE(grad(k), tol);
      else if (r.u(k) <= -p.u_max + 1e-12) EXPECT_GE(grad(k), -tol);
      else EXPECT_NEAR(grad(k), 0.0, tol);
    }
  }
}

TEST(GeneticAlgorithm, IsNeverBelowTheExactOptimum) {
  Random rng(99);
  const GaOptimizer ga(GaParams{});
  double worst_ratio = 1.0;
  for (int t = 0; t < 300; ++t) {
    const MpcProblem p = random_problem(rng);
    const double exact = solve_exact(p).cost;
    const GaResult r = ga.solve(p, static_cast<std::uint64_t>(t) + 1);
    EXPECT_GE(r.cost, exact - 1e-12 * (1 + exact)) << "instance " << t;
    worst_ratio = std::max(worst_ratio, r.cost / std::max(exact, 1e-300));
  }
  EXPECT_GT(worst_ratio, 1.0);  // and it is indeed a heuristic: somewhere it falls short
}

// The rudder's slew limit (10 deg per tick: 20 deg/s at T = 0.5 s) as a constraint of both solvers.
namespace {
MpcProblem slewed(MpcProblem p, double du_max_deg) {
  p.du_max = deg2rad(du_max_deg);
  p.u_prev = std::clamp(p.u_prev, -p.u_max, p.u_max);
  return p;
}
}  // namespace

TEST(ExactQpWithSlewLimit, MatchesABruteForceSearchOfTheFeasiblePlans) {
  Random rng(17);
  int slew_active = 0;
  for (int t = 0; t < 60; ++t) {
    const MpcProblem p = slewed(random_problem(rng, t % 2 ? 10 : 5, t % 3 ? 3 : 2), 10.0);
    const QpResult r = solve_exact(p);
    const std::vector<double> u(r.u.data(), r.u.data() + r.u.size());
    ASSERT_TRUE(within_slew(p, u, 1e-9)) << "instance " << t;
    for (double v : u) EXPECT_LE(std::abs(v), p.u_max + 1e-12);
    std::vector<double> best;
    const double grid = brute_force(p, best);
    EXPECT_LE(r.cost, grid + 1e-9 * (1 + grid)) << "instance " << t;
    const QpResult box = solve_box_qp(quadratic_form(p).H, quadratic_form(p).g, -p.u_max, p.u_max);
    if (!within_slew(p, std::vector<double>(box.u.data(), box.u.data() + box.u.size()))) ++slew_active;
  }
  EXPECT_GT(slew_active, 10);  // the limit decided many of them: the test tests it
}

TEST(ExactQpWithSlewLimit, AnInactiveLimitGivesTheBoxOptimum) {
  Random rng(5);
  for (int t = 0; t < 50; ++t) {
    const MpcProblem p = slewed(random_problem(rng), 60.0);  // wider than the whole box
    const QuadraticForm f = quadratic_form(p);
    const QpResult box = solve_box_qp(f.H, f.g, -p.u_max, p.u_max);
    const QpResult slew = solve_exact(p);
    EXPECT_LE((box.u - slew.u).cwiseAbs().maxCoeff(), 1e-9) << "instance " << t;
  }
}

TEST(ExactQpWithSlewLimit, GeneralSolverAgreesWithTheBoxSolverOnABox) {
  Random rng(8);
  for (int t = 0; t < 50; ++t) {
    const MpcProblem p = random_problem(rng);
    const QuadraticForm f = quadratic_form(p);
    const int n = p.hc;
    Eigen::MatrixXd A(2 * n, n);
    Eigen::VectorXd b = Eigen::VectorXd::Constant(2 * n, p.u_max);
    A << Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
    const QpResult general = solve_inequality_qp(f.H, f.g, A, b, Eigen::VectorXd::Zero(n));
    const QpResult box = solve_box_qp(f.H, f.g, -p.u_max, p.u_max);
    EXPECT_LE((general.u - box.u).cwiseAbs().maxCoeff(), 1e-9) << "instance " << t;
  }
}

TEST(GeneticAlgorithmWithSlewLimit, FliesOnlyPlansTheActuatorCanFollowAndIsNeverBelowTheOptimum) {
  Random rng(23);
  const GaOptimizer ga(GaParams{});
  for (int t = 0; t < 100; ++t) {
    const MpcProblem p = slewed(random_problem(rng, 15, 3), 10.0);
    const GaResult r = ga.solve(p, static_cast<std::uint64_t>(t) + 1);
    EXPECT_TRUE(within_slew(p, r.u, 1e-12)) << "instance " << t;
    const double exact = solve_exact(p).cost;
    EXPECT_GE(r.cost, exact - 1e-9 * (1 + exact)) << "instance " << t;
  }
}

TEST(GeneticAlgorithmWithSlewLimit, RepairBringsAPlanWithinTheLimit) {
  MpcProblem p;
  p.hc = 3;
  p.u_max = deg2rad(25);
  p.du_max = deg2rad(10);
  p.u_prev = deg2rad(-20);
  double u[3] = {deg2rad(25), deg2rad(-25), deg2rad(0)};
  repair_slew(p, u);
  EXPECT_NEAR(rad2deg(u[0]), -10, 1e-9);  // from -20, at most 10 a tick
  EXPECT_NEAR(rad2deg(u[1]), -20, 1e-9);
  EXPECT_NEAR(rad2deg(u[2]), -10, 1e-9);
}
