// The lateral (sway / yaw / roll) model of paper Eq. 17, E x' = F x + G u with x = [v r psi p phi],
// built from a vehicle's prime hydrodynamic coefficients at one forward speed. The plant flies it;
// it lives in common because every process checks a mission's vehicle with it when loading the file.
#pragma once

#include <Eigen/Dense>

#include "auv/common/mission_config.hpp"

namespace auv::plant {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;

enum StateIndex { kV = 0, kR = 1, kPsi = 2, kP = 3, kPhi = 4 };

struct LateralModel {
  Matrix5 E, F;                                         // paper Eq. 17
  Eigen::Matrix<double, 5, Eigen::Dynamic> G_surfaces;  // one column per steering surface (canard)
  Eigen::VectorXd surfaces_per_command;                 // how the one command drives each surface: all alike
  Vector5 G;                                            // G_surfaces * surfaces_per_command: the command's column
  Matrix5 A;                                            // E^-1 F
  Vector5 B;                                            // E^-1 G
};

// Dimensional E, F, G at surge speed U [m/s] (vehicle-models.md section 2a gives the scaling).
LateralModel build_lateral_model(const VehicleParams& vehicle, double speed_mps);

// The first-order Nomoto model r/u = K / (1 + T s) of the sway-yaw pair (roll dropped), with
// T = T1 + T2 - T3: how the 2-state yaw model of paper Eq. 19 is derived from Eq. 17.
struct NomotoModel {
  double K = 0;  // [1/s] yaw-rate gain per rad of command
  double T = 0;  // [s]
  double T1 = 0, T2 = 0, T3 = 0;
};
NomotoModel nomoto_from_sway_yaw(const VehicleParams& vehicle, double speed_mps);

}  // namespace auv::plant
