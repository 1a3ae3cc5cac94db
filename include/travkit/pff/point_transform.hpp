#pragma once
#include <Eigen/Core>

#include "travkit/core/pose.hpp"
#include "travkit/sensors/tilt.hpp"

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
  static PointTransform from(const Pose3f& T_base_sensor) noexcept {
    PointTransform t;
    t.rotation_ = T_base_sensor.linear();
    t.translation_ = Eigen::Vector3f(0.0f, 0.0f, T_base_sensor.translation().z());
    return t;
  }

  /// Roll and pitch from an IMU's gravity reading in the sensor frame, yaw
  /// and position from the mounting pose: R = Rz(yaw_mount) * R_level_sensor.
  /// \throw travkit::Error for a zero or non-finite gravity vector.
  static PointTransform levelled(const Pose3f& T_base_sensor, const Eigen::Vector3f& gravity_in_sensor) {
    const float yaw = roll_pitch_yaw(T_base_sensor.linear()).z();
    PointTransform t = from(T_base_sensor);
    t.rotation_ = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix() *
                  sensors::level_rotation_from_gravity(gravity_in_sensor);
    return t;
  }

  /// T_base_scan: the scan frame's origin in the base frame.
  [[nodiscard]] static Pose3f scan_origin_in_base(const Pose3f& T_base_sensor) noexcept {
    Pose3f T = Pose3f::Identity();
    T.translation() = Eigen::Vector3f(T_base_sensor.translation().x(), T_base_sensor.translation().y(), 0.0f);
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
