#pragma once
// A planar pose estimate with its uncertainty, as the localisation blocks
// hand it on (AMCL's weighted mean, the planar EKF).
#include <Eigen/Core>

#include "travkit/core/pose.hpp"

namespace travkit::localization {

/// The pose of the robot's base in the map frame at `stamp` and its
/// covariance over (x [m], y [m], yaw [rad]), in that order.
struct Pose2Estimate {
  double stamp;
  Pose2 pose;
  Eigen::Matrix3d covariance;
};

}  // namespace travkit::localization
