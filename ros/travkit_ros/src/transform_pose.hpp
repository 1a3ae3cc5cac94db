#pragma once
// A geometry_msgs/Transform as travkit's pose: the one conversion pff_node
// applies to a tf lookup, kept free of ROS so that the roscore test's
// reference program (test/scan_reference.cpp) builds the very same pose
// from the same seven numbers.
#include <Eigen/Geometry>

#include "travkit/core/pose.hpp"

namespace travkit_ros {

/// T_target_source from any type with `translation.{x,y,z}` and
/// `rotation.{x,y,z,w}` (geometry_msgs/Transform in ROS 1 and ROS 2). The
/// quaternion is normalised first: tf passes on what its publisher sent.
template <class TransformMsg>
travkit::Pose3d pose_from_transform(const TransformMsg& t) {
  const Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  travkit::Pose3d T = travkit::Pose3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return T;
}

}  // namespace travkit_ros
