// The nonlinear NPS AUV of Healey & Lienard (1993) in the horizontal plane: surge, sway, roll and yaw
// with their nonlinear hydrodynamics, the propeller at a constant shaft speed and strip-theory
// cross-flow drag. The equations and coefficients are those of cybergalactic/MSS
// CRAFT/AUV/models/npsauv.m at commit 736a3d128ccd5ecb3736eba231bbf046de7bdafa (Fossen 2024,
// revised 2025), written anew here for 4 DOF; the coefficients come from the vehicle file
// (config/vehicles/nps_auv.yaml: prime, nonlinear). Pure computation.
//
// Design (issue 16):
// - The depth plane is HELD: w = q = theta = 0, z constant. The missions fly at constant depth,
//   neutrally buoyant; a depth autopilot rejects the heave / pitch coupling (Zvv, Zrr, Mvv, ...),
//   which the paper's Eq. 17 drops too. Every npsauv.m term that survives w = q = 0 and stern / bow
//   planes at 0 is kept.
// - The mass matrix is the [u v p r] submatrix of MRB + MA: for v, p, r the entries of the linear E
//   (common/src/lateral_model.cpp); M(u,u) = m - Xudot' r3, uncoupled from the others (xG = 0).
// - u, v are velocities RELATIVE to the water. For a constant irrotational current this is exact
//   (it is what MSS's Dnu_c term does for the absolute velocities); the current adds in the
//   kinematics only, as in the linear plant.
// - The rudder is the project's one steering command (positive turns to port: Ydr' > 0, Ndr' < 0);
//   all surfaces of the set sit at that deflection, so the published derivatives (the whole set's)
//   apply to it directly, as in the linear model's G.
// - Kprop' = Nprop' = 0 in the data set and are left out; the project's kdr' (0 for this vehicle,
//   npsauv.m has no rudder roll term) is kept so the linearisation is the linear model's exactly.
#pragma once

#include <Eigen/Dense>

#include "auv/common/mission_config.hpp"

namespace auv::plant {

// Indices of the nonlinear plant's state.
namespace nps {
enum Index : int {
  kU = 0,  // [m/s] surge through the water
  kV,      // [m/s] sway through the water
  kP,      // [rad/s] roll rate
  kR,      // [rad/s] yaw rate
  kX,      // [m] earth frame (north)
  kY,      // [m] earth frame (east)
  kPhi,    // [rad] roll angle
  kPsi,    // [rad] heading, unwrapped
  kSize
};
}  // namespace nps
using NpsState = Eigen::Matrix<double, nps::kSize, 1>;

// The dimensional model of one vehicle: every prime coefficient times its (rho/2) L^k.
struct NpsAuvModel {
  double L = 0, mass = 0, weight_zg = 0;  // weight_zg = W zG: the roll restoring moment per sin(phi)
  double mass_zg = 0;
  double ixy = 0, iyz = 0;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();  // mass matrix on [u v p r]
  Eigen::Matrix4d M_inv = Eigen::Matrix4d::Zero();
  // Surge
  double Xvv = 0, Xvr = 0, Xvp = 0, Xrr = 0, Xpr = 0, Xpp = 0;  // Xvr, Xpr include the rigid body's m, -m zG
  double Xrdr = 0, Xvdr = 0, Xdrdr = 0;
  double propulsion = 0;  // r2 Cd0': Xprop = propulsion (|eta| eta - 1) u^2
  // Sway, roll, yaw (linear in the speed, as the linear model's F, and the rudder as its G)
  double Yuv = 0, Yur = 0, Yup = 0, Yuud = 0;
  double Kuv = 0, Kur = 0, Kup = 0, Kuud = 0, Kpn = 0;
  double Nuv = 0, Nur = 0, Nup = 0, Nuud = 0;
  // Cross-flow drag: (rho/2) Cdy Hx, integrated over the length in strips.
  double cross_flow = 0;
  // Propeller
  double advance_m_per_rad = 0;  // eta = advance n / u
  double thrust_ct = 0;          // epsilon: Ct = thrust_ct L^2 |eta| eta / 2
  double shaft_speed_radps = 0;  // n, constant: eta = 1 (self-propulsion) at the vehicle's speed_mps
};

// Throws std::invalid_argument when the vehicle has no nonlinear coefficients.
NpsAuvModel build_nps_auv_model(const VehicleParams& vehicle);

// The forces and moments [X Y K N] (N, N m) on the vehicle in a state, rudder deflection [rad].
Eigen::Vector4d nps_auv_forces(const NpsAuvModel& model, const NpsState& s, double rudder_rad);

// The state derivative; current_x/y: the earth-frame current [m/s] (kinematics only).
NpsState nps_auv_derivative(const NpsAuvModel& model, const NpsState& s, double rudder_rad, double current_x_mps,
                            double current_y_mps);

// The propeller's roll-damping factor of npsauv.m: 0 at eta = 1, > 0 when the propeller works
// harder (eta > 1: the vehicle slower than the shaft speed's equilibrium).
double propeller_epsilon(const NpsAuvModel& model, double eta);

}  // namespace auv::plant
