#pragma once
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::sensors {

/// Tilt correction from an IMU's gravity estimate (paper 001, Sec. V-B): a
/// sensor that rolls and pitches paints the floor and the ceiling into a
/// planar map, so its returns are rotated into a gravity-aligned frame first.
///
/// Conventions (REP-103, REP-145): frames are x forward, y left, z up, and
/// attitude is R_world_sensor = Rz(yaw) Ry(pitch) Rx(roll), as make_pose.
/// An accelerometer measures specific force f = a - g; at rest that is -g,
/// which points up, so a level sensor at rest reads f = (0, 0, +9.81).
/// Then f_sensor = |g| (-sin pitch, sin roll cos pitch, cos roll cos pitch).
struct RollPitch {
  float roll_rad = 0.f;   ///< [rad] about x, in [-pi, pi]
  float pitch_rad = 0.f;  ///< [rad] about y, in [-pi/2, pi/2]
};

/// Roll and pitch from an accelerometer reading at rest, in any unit (only
/// its direction matters, so raw counts work). Yaw is unobservable from
/// gravity. Acceleration of the body biases the result: feed a low-passed
/// or fused gravity estimate when the sensor moves.
/// \throw travkit::Error for a zero or non-finite reading.
[[nodiscard]] inline RollPitch roll_pitch_from_gravity(const Eigen::Vector3f& accel) {
  if (!accel.allFinite() || !(accel.squaredNorm() > 0.f))
    travkit::detail::throw_error("roll_pitch_from_gravity: accel = (", accel.x(), ", ", accel.y(), ", ", accel.z(),
                                 ") must be finite and non-zero");
  // atan2 of the components, not asin of a normalised one, keeps precision
  // near +-90 deg and needs no unit.
  const float roll = std::atan2(accel.y(), accel.z());
  const float pitch = std::atan2(-accel.x(), std::hypot(accel.y(), accel.z()));
  return {roll, pitch};
}

/// R_level_sensor = Ry(pitch) Rx(roll): maps a sensor-frame vector into the
/// gravity-aligned frame that keeps the sensor's yaw (its x axis, projected
/// on the horizontal plane, stays the level frame's x).
[[nodiscard]] inline Eigen::Matrix3f level_rotation(const RollPitch& tilt) {
  return make_pose<float>(0.f, 0.f, 0.f, tilt.roll_rad, tilt.pitch_rad, 0.f).linear();
}

/// R_level_sensor straight from an accelerometer reading.
/// \throw travkit::Error for a zero or non-finite reading.
[[nodiscard]] inline Eigen::Matrix3f level_rotation_from_gravity(const Eigen::Vector3f& accel) {
  return level_rotation(roll_pitch_from_gravity(accel));
}

/// A sensor-frame point in the levelled frame: its z is then the height
/// above (negative: below) the sensor, so floor returns share one z.
[[nodiscard]] inline Eigen::Vector3f level_point(const Eigen::Matrix3f& R_level_sensor,
                                                 const Eigen::Vector3f& p_sensor) noexcept {
  return R_level_sensor * p_sensor;
}

/// Angle between the sensor's z axis and the vertical [rad], in [0, pi]:
/// paper 001's rig keeps it under about 10 deg for planar scan matching.
[[nodiscard]] inline float tilt_angle_rad(const RollPitch& tilt) noexcept {
  const float c = std::cos(tilt.roll_rad) * std::cos(tilt.pitch_rad);
  return std::acos(c < -1.f ? -1.f : (c > 1.f ? 1.f : c));
}

}  // namespace travkit::sensors
