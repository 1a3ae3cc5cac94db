#pragma once
// A 6-DOF pose estimate with its uncertainty, as HybridPose hands it to 3D
// mapping.
#include <Eigen/Core>

#include "travkit/core/pose.hpp"

namespace travkit::localization {

/// T_map_base at `stamp` [s] and its covariance over (x, y, z [m], roll,
/// pitch, yaw [rad]), in that order (ROS PoseWithCovariance's order).
struct Pose3Estimate {
  double stamp = 0.0;
  Pose3d pose = Pose3d::Identity();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace travkit::localization
