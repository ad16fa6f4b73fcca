// The MPC problem of paper Eq. 16, shared by every solver so that their costs are comparable:
//   J(U) = sum_{i=1..Hp} Q e(k+i)^2 + sum_{j=0..Hc-1} R (u_j - u_{j-1})^2,   |u_j| <= u_max,
// with u_{-1} the rudder in place now, u held at u_{Hc-1} after the control horizon, and
// e = psi_predicted - psi_ref. The moves are du(k) ... du(k+Hc-1), the first one from the rudder in
// place: an interpretation of Eq. 16, which writes sum_{j=1..Hc} du(k+j) (read literally, the first
// move du(k) would cost nothing and du(k+Hc) would lie beyond the control horizon). The heading is
// first brought to the branch nearest the reference, so the error is wrapped to (-pi, pi] and the
// prediction stays linear in U.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "yaw_model.hpp"

namespace auv::mpc {

struct MpcProblem {
  DiscreteYawModel model;
  int hp = 5;
  int hc = 3;
  double q = 1;
  double r = 0.5;
  double u_max = 0;  // [rad]
  // [rad per sample] |u_j - u_{j-1}| <= du_max, the actuator's slew over a period (0: no limit,
  // Table 1). The GA repairs each decoded plan into it; the exact QP holds it as a constraint.
  double du_max = 0;
  // The tick's data
  double psi0 = 0;     // [rad] measured heading, already on the branch nearest psi_ref
  double r0 = 0;       // [rad/s] measured yaw rate
  double psi_ref = 0;  // [rad] held over the horizon, unless previewed:
  // [rad] the previewed reference's offset from psi_ref at each step k+1 .. k+hp (size hp); empty:
  // psi_ref held over the horizon (the paper).
  std::vector<double> ref_preview;
  double u_prev = 0;  // [rad] rudder in place now
};

// Builds the tick's problem (wrapping the heading error).
MpcProblem make_problem(const DiscreteYawModel& model, int hp, int hc, double q, double r, double u_max, double psi,
                        double yaw_rate, double psi_ref, double u_prev);

// Brings the moves u[0..hc) within the slew limit, each from the one before (the first from the
// rudder in place) and within the box: the nearest plan the actuator can fly. No-op without a limit.
void repair_slew(const MpcProblem& p, double* u);

// The cost of the move sequence U (size hc). Cheap: the GA calls it thousands of times a tick.
double cost(const MpcProblem& p, const double* u);
inline double cost(const MpcProblem& p, const Eigen::VectorXd& u) { return cost(p, u.data()); }

}  // namespace auv::mpc
