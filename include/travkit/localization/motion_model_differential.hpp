#pragma once
// sample_motion_model_odometry for a differential-drive robot
// (Probabilistic Robotics, Table 5.6): an odometry increment is a rotation
// towards the direction of travel, a straight translation and a final
// rotation, each perturbed before it is applied to a particle.
#include <algorithm>
#include <cmath>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/motion_model_params.hpp"
#include "travkit/localization/particle_rng.hpp"

namespace travkit::localization {

/// One odometry increment from `odom_before` to `odom_after` (poses in the
/// odometry frame), decomposed once and applied to many particles.
/// Following Table 5.6: rot1 = atan2(dy, dx) - yaw_before, trans = |(dx, dy)|,
/// rot2 = yaw_after - yaw_before - rot1; sampling subtracts from each a
/// normal draw of standard deviation
///   rot1: sqrt(alpha1 rot1^2 + alpha2 trans^2)
///   trans: sqrt(alpha3 trans^2 + alpha4 (rot1^2 + rot2^2))
///   rot2: sqrt(alpha1 rot2^2 + alpha2 trans^2).
/// Two departures from the table, both for robots that reverse or turn in
/// place: below `kInPlaceTranslationM` of translation rot1 is 0 (atan2 of a
/// tiny displacement is meaningless), and the rotation noise uses rot1 or
/// rot1 - pi, whichever is smaller, so driving backwards is not taken for
/// a half turn.
class DifferentialMotion {
 public:
  /// [m] below this translation the increment is treated as a turn in place.
  static constexpr double kInPlaceTranslationM = 0.01;

  /// Precondition: noise.validate() passed (Amcl checks it).
  DifferentialMotion(const OdometryNoise& noise, const Pose2& odom_before, const Pose2& odom_after) noexcept {
    const double dx = odom_after.x - odom_before.x, dy = odom_after.y - odom_before.y;
    trans_ = std::hypot(dx, dy);
    rot1_ = trans_ < kInPlaceTranslationM ? 0.0 : angle_difference(std::atan2(dy, dx), odom_before.yaw);
    rot2_ = angle_difference(angle_difference(odom_after.yaw, odom_before.yaw), rot1_);
    // The smaller of the forward and the backward reading of rot1.
    const auto folded = [](double a) { return std::min(std::abs(a), std::abs(angle_difference(a, kPi<double>))); };
    const double r1 = folded(rot1_), r2 = folded(rot2_);
    sigma_rot1_ = std::sqrt(noise.alpha1 * r1 * r1 + noise.alpha2 * trans_ * trans_);
    sigma_trans_ = std::sqrt(noise.alpha3 * trans_ * trans_ + noise.alpha4 * (r1 * r1 + r2 * r2));
    sigma_rot2_ = std::sqrt(noise.alpha1 * r2 * r2 + noise.alpha2 * trans_ * trans_);
  }

  /// `pose` moved by one noisy draw of the increment.
  template <class Rng>
  [[nodiscard]] Pose2 sample(const Pose2& pose, Rng& rng) const noexcept {
    const double rot1 = rot1_ - rng.normal(sigma_rot1_);
    const double trans = trans_ - rng.normal(sigma_trans_);
    const double rot2 = rot2_ - rng.normal(sigma_rot2_);
    const double heading = pose.yaw + rot1;
    return {pose.x + trans * std::cos(heading), pose.y + trans * std::sin(heading), wrap_to_pi(heading + rot2)};
  }

  /// `pose` moved by the increment without noise.
  [[nodiscard]] Pose2 apply(const Pose2& pose) const noexcept {
    const double heading = pose.yaw + rot1_;
    return {pose.x + trans_ * std::cos(heading), pose.y + trans_ * std::sin(heading), wrap_to_pi(heading + rot2_)};
  }

  [[nodiscard]] double rot1() const noexcept { return rot1_; }    ///< [rad]
  [[nodiscard]] double trans() const noexcept { return trans_; }  ///< [m]
  [[nodiscard]] double rot2() const noexcept { return rot2_; }    ///< [rad]
  [[nodiscard]] double sigma_rot1() const noexcept { return sigma_rot1_; }    ///< [rad]
  [[nodiscard]] double sigma_trans() const noexcept { return sigma_trans_; }  ///< [m]
  [[nodiscard]] double sigma_rot2() const noexcept { return sigma_rot2_; }    ///< [rad]

 private:
  double rot1_ = 0.0, trans_ = 0.0, rot2_ = 0.0;
  double sigma_rot1_ = 0.0, sigma_trans_ = 0.0, sigma_rot2_ = 0.0;
};

}  // namespace travkit::localization
