#pragma once
#include <Eigen/Core>

#include "travkit/core/pose.hpp"
#include "travkit/core/error.hpp"

namespace travkit::pff {

/// The sensor-to-scan transform as 12 floats, applied with plain
/// multiply-adds so the compiler keeps it in registers across the loop.
///
/// The scan frame is the base frame moved under the sensor: its origin is
/// the sensor's footprint on the floor, (x, y) of T_base_sensor at z = 0,
/// and its axes are the base's. Ranges and angles are then measured from
/// the sensor, as a laser scan's are, and a depth pixel's angle does not
/// depend on its depth. T_base_scan (scan_origin_in_base) places the scan
/// on the robot.
class PointTransform {
 public:
  /// The pose arrives in double, as every pose in travkit's API; the
  /// per-point work runs in float, so it is converted here, once.
  static PointTransform from(const Pose3d& T_base_sensor) noexcept {
    PointTransform t;
    t.rotation_ = T_base_sensor.linear().cast<float>();
    t.translation_ = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(T_base_sensor.translation().z()));
    return t;
  }

  /// Levelled by an accelerometer's specific force at rest in the sensor
  /// frame (it points up; any unit): the rotation is the one that takes that
  /// "up" to +z and keeps the heading of the sensor axis the mount sends
  /// forward (base +x). Yaw is unobservable from gravity, so the mount
  /// supplies it. For an x-forward sensor mounted with no yaw this is
  /// R = Ry(pitch) Rx(roll) of the accelerometer's roll and pitch; for a
  /// camera's optical frame the kept axis is the optical axis, so a camera
  /// rolled and pitched about its own axes still looks where it looks.
  /// Position comes from the mount.
  /// \throw travkit::Error for a zero or non-finite gravity vector, or one
  /// along the sensor's forward axis (tilted 90 degrees: no heading left).
  static PointTransform levelled(const Pose3d& T_base_sensor, const Eigen::Vector3f& gravity_in_sensor) {
    if (!gravity_in_sensor.allFinite() || !(gravity_in_sensor.squaredNorm() > 0.0f)) {
      detail::throw_error("PointTransform::levelled: gravity = (", gravity_in_sensor.x(), ", ", gravity_in_sensor.y(),
                          ", ", gravity_in_sensor.z(), ") must be finite and non-zero");
    }
    const Eigen::Vector3f up = gravity_in_sensor.normalized();
    const Eigen::Vector3f forward = T_base_sensor.linear().cast<float>().transpose() * Eigen::Vector3f::UnitX();
    const Eigen::Vector3f level_forward = forward - forward.dot(up) * up;
    if (!(level_forward.squaredNorm() > 1e-8f)) {
      detail::throw_error("PointTransform::levelled: gravity is along the sensor's forward axis (tilted 90 deg)");
    }
    PointTransform t = from(T_base_sensor);
    t.rotation_.row(0) = level_forward.normalized().transpose();
    t.rotation_.row(2) = up.transpose();
    t.rotation_.row(1) = up.cross(t.rotation_.row(0).transpose()).transpose();
    return t;
  }

  /// T_base_scan: the scan frame's origin in the base frame.
  [[nodiscard]] static Pose3d scan_origin_in_base(const Pose3d& T_base_sensor) noexcept {
    Pose3d T = Pose3d::Identity();
    T.translation() = Eigen::Vector3d(T_base_sensor.translation().x(), T_base_sensor.translation().y(), 0.0);
    return T;
  }

  [[nodiscard]] Eigen::Vector3f apply(float x, float y, float z) const noexcept {
    const Eigen::Matrix3f& r = rotation_;
    return {r(0, 0) * x + r(0, 1) * y + r(0, 2) * z + translation_.x(),
            r(1, 0) * x + r(1, 1) * y + r(1, 2) * z + translation_.y(),
            r(2, 0) * x + r(2, 1) * y + r(2, 2) * z + translation_.z()};
  }

  [[nodiscard]] const Eigen::Matrix3f& rotation() const noexcept { return rotation_; }
  [[nodiscard]] const Eigen::Vector3f& translation() const noexcept { return translation_; }

 private:
  Eigen::Matrix3f rotation_ = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation_ = Eigen::Vector3f::Zero();
};

}  // namespace travkit::pff
