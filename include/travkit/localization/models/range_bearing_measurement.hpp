#pragma once
// Range and bearing from a planar pose to a known landmark: the reference
// nonlinear measurement model.
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"

namespace travkit::localization::models {

/// z = (range [m], bearing [rad]) from the pose (x, y, yaw) of a planar
/// state (indices 0, 1, 2 of an N >= 3 state) to the landmark at
/// `landmark` [m] in the map frame; the bearing is counter-clockwise from
/// the robot's +x, wrapped to [-pi, pi). The Jacobian is singular at the
/// landmark itself (range 0), which the EKF then refuses as non-finite.
template <int N = 3>
struct RangeBearingMeasurement {
  static_assert(N >= 3, "RangeBearingMeasurement: the state must start with x, y, yaw");
  static constexpr int kStateDim = N;
  static constexpr int kMeasurementDim = 2;
  using State = Eigen::Matrix<double, N, 1>;

  Eigen::Vector2d landmark = Eigen::Vector2d::Zero();  ///< [m] landmark position in the map frame

  [[nodiscard]] Eigen::Vector2d h(const State& x) const {
    const double dx = landmark.x() - x(0), dy = landmark.y() - x(1);
    return {std::hypot(dx, dy), wrap_to_pi(std::atan2(dy, dx) - x(2))};
  }
  [[nodiscard]] Eigen::Matrix<double, 2, N> J_h_x(const State& x) const {
    const double dx = landmark.x() - x(0), dy = landmark.y() - x(1);
    const double q = dx * dx + dy * dy, r = std::sqrt(q);
    Eigen::Matrix<double, 2, N> H = Eigen::Matrix<double, 2, N>::Zero();
    H(0, 0) = -dx / r;
    H(0, 1) = -dy / r;
    H(1, 0) = dy / q;
    H(1, 1) = -dx / q;
    H(1, 2) = -1.0;
    return H;
  }
  [[nodiscard]] Eigen::Vector2d residual(const Eigen::Vector2d& z, const Eigen::Vector2d& z_predicted) const {
    return {z(0) - z_predicted(0), wrap_to_pi(z(1) - z_predicted(1))};
  }
  void normalize(State& x) const { x(2) = wrap_to_pi(x(2)); }
};

}  // namespace travkit::localization::models
