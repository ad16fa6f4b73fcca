// The 2-state yaw model of paper Eq. 19 and its exact zero-order-hold discretisation.
#pragma once

#include <Eigen/Dense>

#include "auv/common/mission_config.hpp"

namespace auv::mpc {

// x[k+1] = Ad x[k] + Bd u[k], x = [psi r].
struct DiscreteYawModel {
  Eigen::Matrix2d Ad;
  Eigen::Vector2d Bd;
};

// Continuous A, B of Eq. 19.
Eigen::Matrix2d continuous_a(const YawModelParams& m);
Eigen::Vector2d continuous_b(const YawModelParams& m);

// Exact ZOH: exp([[A B]; [0 0]] T) = [[Ad Bd]; [0 1]], by the matrix exponential.
DiscreteYawModel discretise_zoh(const YawModelParams& m, double period_s);

}  // namespace auv::mpc
