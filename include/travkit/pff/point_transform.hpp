#pragma once
#include <Eigen/Core>

#include "travkit/core/pose.hpp"
#include "travkit/sensors/tilt.hpp"

namespace travkit::pff {

/// The sensor-to-base transform as 12 floats, applied with plain
/// multiply-adds so the compiler can keep it in registers across the loop.
class PointTransform {
 public:
  static PointTransform from(const Pose3f& T_base_sensor) noexcept {
    PointTransform t;
    t.rotation_ = T_base_sensor.linear();
    t.translation_ = T_base_sensor.translation();
    return t;
  }

  /// Roll and pitch from an IMU's gravity reading in the sensor frame, yaw
  /// and translation from the mounting pose: R = Rz(yaw_mount) * R_level_sensor.
  /// \throw travkit::Error for a zero or non-finite gravity vector.
  static PointTransform levelled(const Pose3f& T_base_sensor, const Eigen::Vector3f& gravity_in_sensor) {
    const float yaw = roll_pitch_yaw(T_base_sensor.linear()).z();
    PointTransform t;
    t.rotation_ = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix() *
                  sensors::level_rotation_from_gravity(gravity_in_sensor);
    t.translation_ = T_base_sensor.translation();
    return t;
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
