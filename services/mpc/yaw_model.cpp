#include "yaw_model.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace auv::mpc {

Eigen::Matrix2d continuous_a(const YawModelParams& m) {
  Eigen::Matrix2d A;
  A << m.a, m.b, m.c, m.d;
  return A;
}

Eigen::Vector2d continuous_b(const YawModelParams& m) { return Eigen::Vector2d(m.e, m.f); }

DiscreteYawModel discretise_zoh(const YawModelParams& m, double T) {
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug.topLeftCorner<2, 2>() = continuous_a(m) * T;
  aug.topRightCorner<2, 1>() = continuous_b(m) * T;
  const Eigen::Matrix3d e = aug.exp();
  DiscreteYawModel d;
  d.Ad = e.topLeftCorner<2, 2>();
  d.Bd = e.topRightCorner<2, 1>();
  return d;
}

}  // namespace auv::mpc
