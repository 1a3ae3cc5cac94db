#pragma once
// sensor_msgs/Imu and sensor_msgs/FluidPressure (ROS 1 or ROS 2) -> the
// samples the floors blocks take: BarometricFloorEstimator::update(t_s,
// pressure_pa), ElevatorDetector::update(t_s, acc_z_mps2) and
// update_pressure(t_s, pressure_pa), and the gravity vector pff::Filter
// levels with.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "travkit/ros/stamp.hpp"

namespace travkit::ros {

/// One barometer reading.
struct PressureSample {
  double t_s = 0.0;          ///< [s] the message's stamp
  double pressure_pa = 0.0;  ///< [Pa] sensor_msgs/FluidPressure is in pascals in both ROS generations
};

/// A FluidPressure message as a sample. NaN or out-of-range pressures are
/// passed through: the floors blocks' sample guard rejects and counts them.
template <class PressureMessage>
[[nodiscard]] PressureSample pressure_sample(const PressureMessage& message) noexcept {
  return {stamp_to_seconds(message.header.stamp), double(message.fluid_pressure)};
}

/// One accelerometer reading, with the orientation when the IMU gives one.
struct ImuSample {
  double t_s = 0.0;                         ///< [s] the message's stamp
  Eigen::Vector3d specific_force_mps2 = Eigen::Vector3d::Zero();  ///< [m/s^2] linear_acceleration in the IMU frame (REP 145: gravity included, +9.81 up at rest)
  bool has_orientation = false;             ///< false when orientation_covariance[0] == -1 (REP 145: "no orientation")
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< IMU frame in the world frame (z up), normalised

  /// Vertical acceleration [m/s^2], up positive, gravity in (about +9.81 at
  /// rest), for ElevatorDetector::update. With an orientation: the world z
  /// of the specific force. Without: its component along `up_in_imu`, the
  /// IMU axis that points up when the robot stands level (+z for a REP-103
  /// mounting).
  [[nodiscard]] double vertical_acceleration_mps2(const Eigen::Vector3d& up_in_imu = Eigen::Vector3d::UnitZ()) const {
    if (has_orientation) return (orientation * specific_force_mps2).z();
    return specific_force_mps2.dot(up_in_imu.normalized());
  }

  /// The gravity reading for pff::Filter::process(cloud, stamp, gravity):
  /// the specific force turned into the sensor frame by R_sensor_imu
  /// (identity when the IMU is the sensor's own, as in a depth camera's or
  /// a LiDAR's built-in IMU). Only meaningful when the robot is not
  /// accelerating hard.
  [[nodiscard]] Eigen::Vector3f gravity_in_sensor(const Eigen::Matrix3d& R_sensor_imu = Eigen::Matrix3d::Identity()) const {
    return (R_sensor_imu * specific_force_mps2).cast<float>();
  }
};

/// An Imu message as a sample. A zero or non-finite orientation quaternion
/// counts as "no orientation", as does orientation_covariance[0] == -1.
template <class ImuMessage>
[[nodiscard]] ImuSample imu_sample(const ImuMessage& message) noexcept {
  ImuSample sample;
  sample.t_s = stamp_to_seconds(message.header.stamp);
  sample.specific_force_mps2 = {message.linear_acceleration.x, message.linear_acceleration.y,
                                message.linear_acceleration.z};
  const auto& o = message.orientation;
  const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
  const double norm = q.norm();
  sample.has_orientation = message.orientation_covariance[0] != -1.0 && std::isfinite(norm) && norm > 1e-6;
  if (sample.has_orientation) sample.orientation = q.normalized();
  return sample;
}

}  // namespace travkit::ros
