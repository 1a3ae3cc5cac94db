#pragma once
// The camera-frame observation h of paper 003, eq. 10, for the 10-state UAV
// EKF, and the visual pose fix (x, y, z, roll, pitch, yaw) beside it.
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/localization/models/component_measurement.hpp"
#include "travkit/localization/models/uav_model.hpp"

namespace travkit::localization::models {

/// Eq. 10: h(x_t) = (horizontal velocity in the drone's yaw frame [m/s] (2),
/// vz [m/s], roll, pitch [rad], yaw rate [rad/s]), what the drone's own
/// odometry (optical flow, sonar, IMU) reports.
///
/// Sign of the rotation: eq. 10 prints (vx cos psi - vy sin psi,
/// vx sin psi + vy cos psi), i.e. R(psi) v, which takes world velocity into
/// the drone's frame only when psi is measured clockwise (as the AR.Drone
/// reports it). With travkit's counter-clockwise yaw (REP-103) the same
/// observation is R(psi)^T v = (vx cos psi + vy sin psi, -vx sin psi +
/// vy cos psi), the default; `printed_rotation = true` uses eq. 10 exactly
/// as printed, for a yaw kept clockwise.
struct UavVelocityObservation {
  static constexpr int kStateDim = 10;
  static constexpr int kMeasurementDim = 6;
  using State = UavModel::State;
  using Measurement = Eigen::Matrix<double, 6, 1>;

  bool printed_rotation = false;  ///< true: R(psi) v as eq. 10 prints it (yaw clockwise)

  [[nodiscard]] Measurement h(const State& x) const {
    const double c = std::cos(x(kUavYaw)), s = std::sin(x(kUavYaw)) * sign();
    Measurement z;
    z << c * x(kUavVx) + s * x(kUavVy), -s * x(kUavVx) + c * x(kUavVy), x(kUavVz), x(kUavRoll), x(kUavPitch),
        x(kUavYawRate);
    return z;
  }
  [[nodiscard]] Eigen::Matrix<double, 6, 10> J_h_x(const State& x) const {
    const double sg = sign(), c = std::cos(x(kUavYaw)), sin_yaw = std::sin(x(kUavYaw)), s = sg * sin_yaw;
    Eigen::Matrix<double, 6, 10> H = Eigen::Matrix<double, 6, 10>::Zero();
    H(0, kUavVx) = c;
    H(0, kUavVy) = s;
    H(0, kUavYaw) = -sin_yaw * x(kUavVx) + sg * c * x(kUavVy);
    H(1, kUavVx) = -s;
    H(1, kUavVy) = c;
    H(1, kUavYaw) = -sg * c * x(kUavVx) - sin_yaw * x(kUavVy);
    H(2, kUavVz) = 1.0;
    H(3, kUavRoll) = 1.0;
    H(4, kUavPitch) = 1.0;
    H(5, kUavYawRate) = 1.0;
    return H;
  }
  [[nodiscard]] Measurement residual(const Measurement& z, const Measurement& z_predicted) const {
    Measurement y = z - z_predicted;
    y(3) = wrap_to_pi(y(3));
    y(4) = wrap_to_pi(y(4));
    return y;
  }
  void normalize(State& x) const { UavModel{}.normalize(x); }

 private:
  [[nodiscard]] double sign() const noexcept { return printed_rotation ? -1.0 : 1.0; }
};

/// A visual-SLAM pose fix (PTAM in paper 003): (x, y, z [m], roll, pitch, yaw [rad]).
using UavPoseObservation = ComponentMeasurement<10, kUavX, kUavY, kUavZ, kUavRoll, kUavPitch, kUavYaw>;

[[nodiscard]] inline UavPoseObservation make_uav_pose_observation() {
  UavPoseObservation model;
  model.is_angle = {false, false, false, true, true, true};
  return model;
}

}  // namespace travkit::localization::models
