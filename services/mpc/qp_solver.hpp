// The exact solver of the MPC problem: the cost of paper Eq. 16 is a strictly convex quadratic in
// the Hc moves and the rudder limit a box, so the optimum is found exactly by an active-set method.
// Used as the MPC's solver (solver: qp) and, in GA mode, as the yardstick of the GA's answers.
#pragma once

#include <Eigen/Dense>

#include "mpc_problem.hpp"

namespace auv::mpc {

// J(U) = 0.5 U' H U + g' U + c, exactly the cost() of the problem.
struct QuadraticForm {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  double c = 0;
};
QuadraticForm quadratic_form(const MpcProblem& p);

struct QpResult {
  Eigen::VectorXd u;
  double cost = 0;
  int iterations = 0;
};

// min 0.5 x'Hx + g'x  s.t.  lo <= x_i <= hi, H symmetric positive definite. Primal active set:
// fixed variables sit on a bound; each iteration either frees the bound with the most wrong-signed
// multiplier or moves towards the free minimiser until a bound blocks. Finite for strictly convex H.
QpResult solve_box_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, double lo, double hi);

// min 0.5 x'Hx + g'x  s.t.  A x <= b, from a feasible x, H symmetric positive definite. Primal
// active set (Nocedal & Wright, Numerical Optimization, Algorithm 16.3): each iteration solves the
// problem with the working set's constraints as equalities; a step blocked by a constraint adds it,
// a zero step with a negative multiplier drops the most negative one. For the rudder's slew limit,
// whose constraints couple neighbouring moves, where the box solver above does not reach.
QpResult solve_inequality_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                             const Eigen::VectorXd& b, Eigen::VectorXd x);

// The MPC problem's exact optimum: within the box, and within the slew limit when it has one.
QpResult solve_exact(const MpcProblem& p);

}  // namespace auv::mpc
