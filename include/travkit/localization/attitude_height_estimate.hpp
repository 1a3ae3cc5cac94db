#pragma once
// The part of a 6-DOF pose a planar localiser cannot give: height, roll and
// pitch with their uncertainty, as an IMU-driven EKF hands them on.
#include <Eigen/Core>

namespace travkit::localization {

/// The base's height z [m] in the map frame and its roll, pitch [rad]
/// (R = Rz(yaw) Ry(pitch) Rx(roll), as make_pose) at `stamp` [s], with the
/// covariance over (z, roll, pitch), in that order.
struct AttitudeHeightEstimate {
  double stamp = 0.0;
  double z = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

}  // namespace travkit::localization
