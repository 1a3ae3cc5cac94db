#pragma once
// Shared by the localisation tests: finite-difference Jacobians and seeded
// Gaussian draws.
#include <cstdint>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/sim/noise.hpp"

namespace travkit_test {

/// Central-difference Jacobian of fn at x; output components flagged in
/// `angle_outputs` (a bit mask) have their differences wrapped to [-pi, pi).
template <class Fn, class X>
auto numeric_jacobian(const Fn& fn, const X& x, std::uint32_t angle_outputs = 0, double step = 1e-6) {
  using Y = decltype(fn(x));
  Eigen::Matrix<double, Y::RowsAtCompileTime, X::RowsAtCompileTime> J;
  for (int j = 0; j < x.size(); ++j) {
    X plus = x, minus = x;
    plus(j) += step;
    minus(j) -= step;
    Y diff = fn(plus) - fn(minus);
    for (int i = 0; i < diff.size(); ++i) {
      if ((angle_outputs >> i) & 1u) diff(i) = travkit::wrap_to_pi(diff(i));
    }
    J.col(j) = diff / (2.0 * step);
  }
  return J;
}

/// Seeded multivariate normal draws (travkit's own Box-Muller: the same
/// numbers with every standard library).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : source_(travkit::sim::RangeNoise::none(), seed) {}
  double normal() { return source_.standard_normal(); }
  template <int N>
  Eigen::Matrix<double, N, 1> draw(const Eigen::Matrix<double, N, N>& covariance) {
    Eigen::Matrix<double, N, 1> w;
    for (int i = 0; i < N; ++i) w(i) = normal();
    // LDLT tolerates the semi-definite Q of a noise that drives only some states.
    const Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(covariance);
    const Eigen::Matrix<double, N, 1> d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
    return ldlt.transpositionsP().transpose() * (ldlt.matrixL() * (d.asDiagonal() * w));
  }

 private:
  travkit::sim::NoiseSource source_;
};

}  // namespace travkit_test
