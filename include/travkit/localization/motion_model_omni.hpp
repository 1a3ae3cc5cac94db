#pragma once
// The odometry motion model for a holonomic (omnidirectional) base, which
// translates in any direction while it turns: Probabilistic Robotics'
// sample_motion_model_odometry with the same four alphas, the increment
// taken as a translation in the robot frame plus a rotation.
#include <cmath>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/motion_model_params.hpp"
#include "travkit/localization/particle_rng.hpp"

namespace travkit::localization {

/// One odometry increment of a holonomic base, from `odom_before` to
/// `odom_after`, as a translation (forward, left) [m] in the frame of
/// odom_before and a rotation [rad]. An omnidirectional base does not turn
/// towards its direction of travel, so there is no rot1 / rot2 split: with
/// translation t = |(forward, left)| and rotation r, sampling adds a normal
/// draw of standard deviation sqrt(alpha3 t^2 + alpha4 r^2) to each of
/// forward and left (translation noise from translation and from rotation,
/// independent along and across the travel) and one of
/// sqrt(alpha1 r^2 + alpha2 t^2) to the rotation (rotation noise from
/// rotation and from translation), the alphas meaning what they mean in
/// Table 5.6.
class OmniMotion {
 public:
  /// Precondition: noise.validate() passed (Amcl checks it).
  OmniMotion(const OdometryNoise& noise, const Pose2& odom_before, const Pose2& odom_after) noexcept {
    const Pose2 delta = odom_before.inverse() * odom_after;
    forward_ = delta.x;
    left_ = delta.y;
    rot_ = delta.yaw;
    const double t2 = forward_ * forward_ + left_ * left_, r2 = rot_ * rot_;
    sigma_trans_ = std::sqrt(noise.alpha3 * t2 + noise.alpha4 * r2);
    sigma_rot_ = std::sqrt(noise.alpha1 * r2 + noise.alpha2 * t2);
  }

  /// `pose` moved by one noisy draw of the increment, in its own frame.
  template <class Rng>
  [[nodiscard]] Pose2 sample(const Pose2& pose, Rng& rng) const noexcept {
    const double forward = forward_ + rng.normal(sigma_trans_);
    const double left = left_ + rng.normal(sigma_trans_);
    const double rot = rot_ + rng.normal(sigma_rot_);
    return pose * Pose2{forward, left, rot};
  }

  /// `pose` moved by the increment without noise.
  [[nodiscard]] Pose2 apply(const Pose2& pose) const noexcept { return pose * Pose2{forward_, left_, rot_}; }

  [[nodiscard]] double forward() const noexcept { return forward_; }  ///< [m]
  [[nodiscard]] double left() const noexcept { return left_; }        ///< [m]
  [[nodiscard]] double rotation() const noexcept { return rot_; }     ///< [rad]
  [[nodiscard]] double sigma_trans() const noexcept { return sigma_trans_; }  ///< [m] per axis
  [[nodiscard]] double sigma_rot() const noexcept { return sigma_rot_; }      ///< [rad]

 private:
  double forward_ = 0.0, left_ = 0.0, rot_ = 0.0;
  double sigma_trans_ = 0.0, sigma_rot_ = 0.0;
};

}  // namespace travkit::localization
