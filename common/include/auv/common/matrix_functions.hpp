#pragma once
// The principal logarithm of a small fixed-size real matrix (auv_identify recovers a continuous
// model from its fitted zero-order hold with it) and the exponential that inverts it. Written here
// instead of taken from Eigen's unsupported MatrixFunctions, whose logarithm cost half a minute of
// compile time per build; for the well-scaled matrices of a sampled vehicle model they agree with
// closed forms to about 1e-15 (tests/unit/matrix_functions_test.cpp). The MPC's own discretisation
// keeps Eigen's exp(), so its numbers, and every log, stay bit for bit what they were.

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace auv {

// exp(A) by scaling and squaring: A / 2^s has a norm of at most 1/2, where its Taylor series has
// converged to double precision within 30 terms; then squared s times.
template <int N>
Eigen::Matrix<double, N, N> matrix_exp(const Eigen::Matrix<double, N, N>& a) {
  using M = Eigen::Matrix<double, N, N>;
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int s = 0;
  if (norm > 0.5) s = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const M x = a / std::ldexp(1.0, s);
  M sum = M::Identity(), term = M::Identity();
  for (int k = 1; k <= 30; ++k) {
    term = term * x / k;
    sum += term;
    if (term.cwiseAbs().maxCoeff() <= 1e-18 * sum.cwiseAbs().maxCoeff()) break;
  }
  for (int i = 0; i < s; ++i) sum = sum * sum;
  return sum;
}

// log(M), the principal logarithm, by inverse scaling and squaring: square roots (Denman-Beavers
// iteration) until M^(1/2^k) is within 1/4 of the identity, where the series of log(I + X)
// converges to double precision within 60 terms; then times 2^k. The caller makes sure the
// principal logarithm is real (no eigenvalue on the closed negative real axis); where the
// iteration does not converge, it throws.
template <int N>
Eigen::Matrix<double, N, N> matrix_log(const Eigen::Matrix<double, N, N>& m) {
  using M = Eigen::Matrix<double, N, N>;
  const M identity = M::Identity();
  auto off_identity = [&](const M& y) { return (y - identity).cwiseAbs().rowwise().sum().maxCoeff(); };
  M y = m;
  int k = 0;
  while (off_identity(y) > 0.25) {
    if (++k > 60) throw std::runtime_error("matrix_log: no square root close enough to the identity");
    M z = identity;
    for (int it = 0;; ++it) {
      if (it > 100) throw std::runtime_error("matrix_log: the square root did not converge");
      const M y_next = 0.5 * (y + z.inverse());
      const M z_next = 0.5 * (z + y.inverse());
      const double change = (y_next - y).cwiseAbs().maxCoeff();
      y = y_next;
      z = z_next;
      if (!std::isfinite(change)) throw std::runtime_error("matrix_log: the square root diverged");
      if (change <= 1e-15 * y.cwiseAbs().maxCoeff()) break;
    }
  }
  const M x = y - identity;
  M sum = M::Zero(), power = identity;
  for (int j = 1; j <= 60; ++j) {
    power = power * x;
    const M term = power / j;
    if (j % 2 == 1) sum += term;
    else sum -= term;
    if (term.cwiseAbs().maxCoeff() <= 1e-18 * std::max(sum.cwiseAbs().maxCoeff(), 1e-300)) break;
  }
  return sum * std::ldexp(1.0, k);
}

}  // namespace auv
