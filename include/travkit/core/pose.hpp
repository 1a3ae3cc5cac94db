#pragma once
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "travkit/core/angles.hpp"

namespace travkit {

/// travkit's pose vocabulary, used by every block's public API:
///   Pose2   a planar pose (x, y [m], yaw [rad]) of a ground robot;
///   Pose3   a 6-DOF pose, an Eigen isometry in double.
/// Poses are rigid transforms named after the frames they connect:
/// `T_parent_child` maps a point from the child frame into the parent frame,
/// p_parent = T_parent_child * p_child, so T_a_c = T_a_b * T_b_c reads
/// left to right.
///
/// Scalar policy: poses cross every API in double, since a pose in a
/// building-sized map frame loses millimetres in float. A block that runs
/// its per-point work in float (PFF) converts once, at its edge, when it is
/// configured. Pose3f remains for such internals and for callers who hold
/// float isometries: cast with `.cast<double>()`.
using Pose3d = Eigen::Isometry3d;
using Pose3 = Pose3d;
using Pose3f = Eigen::Isometry3f;

/// Builds T_parent_child from a translation [m] and roll, pitch, yaw [rad]
/// applied as R = Rz(yaw) * Ry(pitch) * Rx(roll) (REP-103 fixed-axis order).
/// The scalar follows the arguments: make_pose(0.0, 0.0, 0.4) is a Pose3.
template <class T = double>
Eigen::Transform<T, 3, Eigen::Isometry> make_pose(T x, T y, T z, T roll = 0, T pitch = 0, T yaw = 0) {
  using Vector = Eigen::Matrix<T, 3, 1>;
  Eigen::Transform<T, 3, Eigen::Isometry> pose = Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
  pose.linear() = (Eigen::AngleAxis<T>(yaw, Vector::UnitZ()) * Eigen::AngleAxis<T>(pitch, Vector::UnitY()) *
                   Eigen::AngleAxis<T>(roll, Vector::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Vector(x, y, z);
  return pose;
}

/// Roll, pitch, yaw [rad] of a rotation, inverse of make_pose's convention;
/// pitch in [-pi/2, pi/2].
template <class Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> roll_pitch_yaw(const Eigen::MatrixBase<Derived>& R) {
  using T = typename Derived::Scalar;
  const T pitch = std::asin(std::clamp(-R(2, 0), T(-1), T(1)));
  const T roll = std::atan2(R(2, 1), R(2, 2));
  const T yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

/// A planar pose (x, y [m], yaw [rad]) of a ground robot in its map frame.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  /// this * other: `other` expressed in this pose's frame, moved to the parent.
  Pose2 operator*(const Pose2& other) const noexcept {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, wrap_to_pi(yaw + other.yaw)};
  }
  Pose2 inverse() const noexcept {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {-c * x - s * y, s * x - c * y, wrap_to_pi(-yaw)};
  }
  /// A point in this pose's frame moved to the parent frame.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const noexcept {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  /// The same pose as a 3D transform at height z [m]; planar() is its inverse.
  Pose3d to_pose3(double z = 0.0) const { return make_pose<double>(x, y, z, 0.0, 0.0, yaw); }
};

/// True when x, y and yaw are all finite.
[[nodiscard]] inline bool is_finite(const Pose2& pose) noexcept {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
}

/// True when every entry of the transform's matrix is finite.
template <class T, int Mode, int Options>
[[nodiscard]] bool is_finite(const Eigen::Transform<T, 3, Mode, Options>& pose) noexcept {
  return pose.matrix().allFinite();
}

/// The planar projection of a 6-DOF pose: its x, y and the heading of its
/// x axis projected on the ground plane (the yaw of roll_pitch_yaw, well
/// defined unless the x axis points straight up or down). For a 2D
/// localiser or map fed by a 6-DOF SLAM pose: planar(T_map_base).
template <class T, int Mode, int Options>
[[nodiscard]] Pose2 planar(const Eigen::Transform<T, 3, Mode, Options>& pose) noexcept {
  const auto R = pose.linear();
  return {double(pose.translation().x()), double(pose.translation().y()),
          std::atan2(double(R(1, 0)), double(R(0, 0)))};
}

}  // namespace travkit
