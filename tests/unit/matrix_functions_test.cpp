#include "auv/common/matrix_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

template <int N>
double max_abs_diff(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, N>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

TEST(MatrixFunctions, ExpOfARotationGeneratorIsTheRotation) {
  for (double theta : {0.1, 1.0, 3.0, 10.0}) {
    Eigen::Matrix2d a;
    a << 0, -theta, theta, 0;
    Eigen::Matrix2d r;
    r << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    EXPECT_LT(max_abs_diff<2>(auv::matrix_exp<2>(a), r), 1e-13) << theta;
  }
}

TEST(MatrixFunctions, LogOfAZeroOrderHoldGivesBackTheContinuousYawModel) {
  // psi' = r, r' = d r + f u, the rudder held over T: the augmented [[A B]; [0 0]] T has the
  // closed-form exponential [[1, (e^{dT}-1)/d, f (e^{dT}-1-dT)/d^2]; [0, e^{dT}, f (e^{dT}-1)/d]; [0 0 1]].
  const double d = -0.3, f = -0.1, T = 0.5, e = std::exp(d * T);
  Eigen::Matrix3d hold;
  hold << 1, (e - 1) / d, f * (e - 1 - d * T) / (d * d), 0, e, f * (e - 1) / d, 0, 0, 1;
  Eigen::Matrix3d continuous;
  continuous << 0, T, 0, 0, d * T, f * T, 0, 0, 0;
  EXPECT_LT(max_abs_diff<3>(auv::matrix_log<3>(hold), continuous), 1e-14);
  EXPECT_LT(max_abs_diff<3>(auv::matrix_exp<3>(continuous), hold), 1e-15);
}

TEST(MatrixFunctions, LogInvertsExpFarFromTheIdentity) {
  Eigen::Matrix3d a;
  a << -2.0, 0.5, 0.1, 0.3, -1.0, 0.7, 0.0, -0.4, -0.5;
  EXPECT_LT(max_abs_diff<3>(auv::matrix_log<3>(auv::matrix_exp<3>(a)), a), 1e-12);
  const Eigen::Matrix2d diag = Eigen::Vector2d(20.0, 0.05).asDiagonal();
  const Eigen::Matrix2d log_diag = Eigen::Vector2d(std::log(20.0), std::log(0.05)).asDiagonal();
  EXPECT_LT(max_abs_diff<2>(auv::matrix_log<2>(diag), log_diag), 1e-13);
}

TEST(MatrixFunctions, ANegativeEigenvalueHasNoRealLogarithmAndThrows) {
  const Eigen::Matrix2d m = Eigen::Vector2d(-1.0, 1.0).asDiagonal();
  EXPECT_THROW(auv::matrix_log<2>(m), std::runtime_error);
}

}  // namespace
