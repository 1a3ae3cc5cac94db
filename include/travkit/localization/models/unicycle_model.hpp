#pragma once
// The planar unicycle (x, y, yaw) driven by measured forward speed and yaw
// rate: the reference nonlinear process model.
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"

namespace travkit::localization::models {

/// State (x [m], y [m], yaw [rad]) in the map frame; input (v [m/s], omega
/// [rad/s]) held over the step. The step moves along the mid-step heading,
/// x' = x + v dt cos(yaw + omega dt / 2) (and sin for y), yaw' = yaw + omega dt,
/// which is exact to second order in omega dt. The noise is that of the input
/// (standard deviations over one step) mapped through df/du: Q = G M G^T.
struct UnicycleModel {
  static constexpr int kStateDim = 3;
  using State = Eigen::Vector3d;
  using Input = Eigen::Vector2d;
  using Matrix = Eigen::Matrix3d;

  double speed_sigma = 0.05;     ///< [m/s] standard deviation of the measured v, >= 0
  double yaw_rate_sigma = 0.02;  ///< [rad/s] standard deviation of the measured omega, >= 0

  /// \throw travkit::Error naming the first negative or non-finite sigma.
  void validate() const {
    if (!(speed_sigma >= 0.0) || !std::isfinite(speed_sigma))
      travkit::detail::throw_error("UnicycleModel: speed_sigma = ", speed_sigma, " must be finite and >= 0");
    if (!(yaw_rate_sigma >= 0.0) || !std::isfinite(yaw_rate_sigma))
      travkit::detail::throw_error("UnicycleModel: yaw_rate_sigma = ", yaw_rate_sigma, " must be finite and >= 0");
  }

  [[nodiscard]] State f(const State& x, const Input& u, double dt) const {
    const double heading = x(2) + 0.5 * u(1) * dt;
    return {x(0) + u(0) * dt * std::cos(heading), x(1) + u(0) * dt * std::sin(heading), x(2) + u(1) * dt};
  }
  [[nodiscard]] Matrix J_f_x(const State& x, const Input& u, double dt) const {
    const double heading = x(2) + 0.5 * u(1) * dt;
    Matrix F = Matrix::Identity();
    F(0, 2) = -u(0) * dt * std::sin(heading);
    F(1, 2) = u(0) * dt * std::cos(heading);
    return F;
  }
  /// df/du, the map of input noise into the state.
  [[nodiscard]] Eigen::Matrix<double, 3, 2> J_f_u(const State& x, const Input& u, double dt) const {
    const double heading = x(2) + 0.5 * u(1) * dt;
    const double c = std::cos(heading), s = std::sin(heading);
    Eigen::Matrix<double, 3, 2> G;
    G << dt * c, -0.5 * u(0) * dt * dt * s, dt * s, 0.5 * u(0) * dt * dt * c, 0.0, dt;
    return G;
  }
  [[nodiscard]] Matrix Q(const State& x, const Input& u, double dt) const {
    const Eigen::Matrix<double, 3, 2> G = J_f_u(x, u, dt);
    const Eigen::Vector2d variances(speed_sigma * speed_sigma, yaw_rate_sigma * yaw_rate_sigma);
    return G * variances.asDiagonal() * G.transpose();
  }
  void normalize(State& x) const { x(2) = wrap_to_pi(x(2)); }
};

}  // namespace travkit::localization::models
