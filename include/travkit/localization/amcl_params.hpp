#pragma once
// Every setting of Amcl in one struct, grouped as the filter uses them.
#include <cmath>
#include <cstddef>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/localization/likelihood_field.hpp"
#include "travkit/localization/motion_model_params.hpp"

namespace travkit::localization {

/// Which odometry motion model moves the particles.
enum class MotionModel { kDifferential, kOmni };

struct AmclParams {
  // Particle count (KLD-sampling, Fox 2003).
  std::size_t min_particles = 500;   ///< fewest particles, >= 1
  std::size_t max_particles = 5000;  ///< most particles (also the count of a global start), >= min_particles
  double kld_err = 0.01;             ///< err: largest KL divergence to the true posterior, > 0
  double kld_z = 2.326;              ///< z: upper 1 - delta standard normal quantile (2.326: delta = 0.01), > 0
  double bin_xy_m = 0.5;             ///< [m] KLD histogram bin side in x and y, > 0
  double bin_yaw_rad = deg_to_rad(10.0);  ///< [rad] KLD histogram bin width in yaw, > 0

  /// Poses scored per particle at the first scan after a global start,
  /// the best kept (Amcl::initialize_global), >= 1; 1 is the book's plain
  /// uniform start. Costs that many times one update, once.
  std::size_t global_start_candidates = 20;

  // Recovery (augmented MCL, Probabilistic Robotics Table 8.3).
  double alpha_slow = 0.001;  ///< decay of the long-term average likelihood, in [0, 1)
  double alpha_fast = 0.1;    ///< decay of the short-term average, in [0, 1); 0 = no random particles
  /// Random particles are drawn only when p = 1 - w_fast / w_slow exceeds
  /// this, in [0, 1), and then as a share (p - recovery_min_p) /
  /// (1 - recovery_min_p) of the set. The book's 0 lets the everyday
  /// jitter of w_fast around w_slow (p ~ 0.001) seed single random
  /// particles that, on a large map with look-alike places, grow into a
  /// wrong mode. On real logs the fit also swings with the surroundings
  /// (down to 0.16 of its average on the museum log
  /// tests/data/laser2d/fhw-corrected.log.gz, where visitors block half the
  /// beams, while tracking within 0.2 m): there 0.9 tracks and 0.05 loses
  /// the robot, while a simulated 0.6 m wheel slip needs the low value to
  /// recover (soak_amcl). See docs/localization.md, "On real logs".
  double recovery_min_p = 0.05;

  // The estimate.
  /// Share of the particle weight the heaviest cluster must hold for
  /// LocalizationState::kConverged, in (0, 1].
  double converged_cluster_weight = 0.9;
  /// [m] how far past a mapped obstacle a beam must end to count as seeing
  /// through it (AmclUpdateStats::see_through), > 0: beyond the sensor
  /// model's noise and the map's cell.
  double see_through_margin_m = 0.5;
  /// Decay of the running average of see_through, in (0, 1].
  double see_through_alpha = 0.3;
  /// Random particles are drawn only while that average is at least this,
  /// in [0, 1]: a fit that drops while the beams agree with the map at the
  /// estimate is people or clutter in front of the sensor, not a wrong
  /// pose. 0 draws on the fit alone, as the book does.
  double recovery_see_through = 0.2;
  /// Share of the random particles drawn around the estimate, N(estimate,
  /// diag(recovery_local_std_m^2, .., recovery_local_std_rad^2)), rather
  /// than uniformly over free space, in [0, 1]: a wheel slip or a short
  /// kidnapping is found again near where the filter was.
  double recovery_local_share = 0.5;
  double recovery_local_std_m = 1.0;    ///< [m], > 0
  double recovery_local_std_rad = 0.5;  ///< [rad], > 0
  /// Each random particle drawn over free space is the best of this many
  /// uniform draws, scored on the current scan, in [1, 1000]; 1 is the
  /// book's plain uniform draw.
  std::size_t recovery_candidates = 20;

  // A second motion draw when the scan says the odometry was wrong.
  /// When the best particle fits the scan worse than this share of its
  /// long-term average (w_best < retry_fit_ratio w_slow), the update draws
  /// the motion again from the same particles with retry_noise_scale times
  /// the odometry noise (in standard deviation), and keeps that draw when
  /// its best particle fits at least retry_min_gain times better and at
  /// least retry_min_fit of the long-term average: a turn the wheels did not
  /// report (25 deg between two scans of a real log) is found at once.
  /// A crowd lowers the fit of every draw alike, so the wide draw is not
  /// kept there. In [0, 1]; 0 never retries.
  double retry_fit_ratio = 0.6;
  double retry_noise_scale = 3.0;  ///< see retry_fit_ratio, in [1, 100]
  double retry_min_gain = 1.5;     ///< see retry_fit_ratio, >= 1
  double retry_min_fit = 0.9;      ///< see retry_fit_ratio, in [0, 10]

  // When to update.
  double update_min_distance_m = 0.2;          ///< [m] odometry travel that triggers an update, >= 0
  /// [rad] odometry rotation that triggers an update, >= 0. Between updates
  /// the pose is the last estimate moved on by odometry, and odometry is
  /// worst in turns (wheels slip as they skid), so this bounds the yaw error
  /// a user sees. ROS amcl's pi/6 saved CPU on the machines of its day; an
  /// update here costs well under 1 ms.
  double update_min_angle_rad = 0.3;
  /// [m] longest odometry travel between two filter runs that is taken as
  /// motion, > update_min_distance_m. Updates run every update_min_distance_m,
  /// so a longer increment is an odometry reset or a corrupt reading, not a
  /// drive: it is rejected (AmclStatus::kOdometryJump) and the odometry is
  /// re-anchored at the new pose, so the filter carries on from there.
  double max_odometry_step_m = 10.0;

  // Models.
  MotionModel motion_model = MotionModel::kDifferential;
  OdometryNoise odometry_noise;
  LikelihoodFieldParams likelihood;

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (min_particles < 1) throw_error("AmclParams.min_particles = ", min_particles, " must be >= 1");
    if (!(retry_fit_ratio >= 0.0 && retry_fit_ratio <= 1.0))
      throw_error("AmclParams.retry_fit_ratio = ", retry_fit_ratio, " must be in [0, 1]");
    if (!(retry_noise_scale >= 1.0 && retry_noise_scale <= 100.0))
      throw_error("AmclParams.retry_noise_scale = ", retry_noise_scale, " must be in [1, 100]");
    if (!(retry_min_gain >= 1.0 && std::isfinite(retry_min_gain)))
      throw_error("AmclParams.retry_min_gain = ", retry_min_gain, " must be finite and >= 1");
    if (!(retry_min_fit >= 0.0 && retry_min_fit <= 10.0))
      throw_error("AmclParams.retry_min_fit = ", retry_min_fit, " must be in [0, 10]");
    if (max_particles < min_particles) {
      throw_error("AmclParams.max_particles = ", max_particles, " must be >= min_particles = ", min_particles);
    }
    if (max_particles > (std::size_t(1) << 24)) throw_error("AmclParams.max_particles = ", max_particles, " must be <= 2^24");
    const auto positive = [](double v, const char* name) {
      if (!(std::isfinite(v) && v > 0.0)) throw_error("AmclParams.", name, " = ", v, " must be finite and > 0");
    };
    if (global_start_candidates < 1 || global_start_candidates > 1000) {
      throw_error("AmclParams.global_start_candidates = ", global_start_candidates, " must be in [1, 1000]");
    }
    positive(kld_err, "kld_err");
    positive(kld_z, "kld_z");
    positive(bin_xy_m, "bin_xy_m");
    positive(bin_yaw_rad, "bin_yaw_rad");
    positive(max_odometry_step_m, "max_odometry_step_m");
    if (!(alpha_slow >= 0.0 && alpha_slow < 1.0)) throw_error("AmclParams.alpha_slow = ", alpha_slow, " must be in [0, 1)");
    if (!(alpha_fast >= 0.0 && alpha_fast < 1.0)) throw_error("AmclParams.alpha_fast = ", alpha_fast, " must be in [0, 1)");
    if (!(converged_cluster_weight > 0.0 && converged_cluster_weight <= 1.0)) {
      throw_error("AmclParams.converged_cluster_weight = ", converged_cluster_weight, " must be in (0, 1]");
    }
    if (!(std::isfinite(see_through_margin_m) && see_through_margin_m > 0.0)) {
      throw_error("AmclParams.see_through_margin_m = ", see_through_margin_m, " m must be finite and > 0");
    }
    if (!(see_through_alpha > 0.0 && see_through_alpha <= 1.0)) {
      throw_error("AmclParams.see_through_alpha = ", see_through_alpha, " must be in (0, 1]");
    }
    if (!(recovery_see_through >= 0.0 && recovery_see_through <= 1.0)) {
      throw_error("AmclParams.recovery_see_through = ", recovery_see_through, " must be in [0, 1]");
    }
    if (!(recovery_local_share >= 0.0 && recovery_local_share <= 1.0)) {
      throw_error("AmclParams.recovery_local_share = ", recovery_local_share, " must be in [0, 1]");
    }
    if (recovery_candidates < 1 || recovery_candidates > 1000) {
      throw_error("AmclParams.recovery_candidates = ", recovery_candidates, " must be in [1, 1000]");
    }
    positive(recovery_local_std_m, "recovery_local_std_m");
    positive(recovery_local_std_rad, "recovery_local_std_rad");
    if (!(recovery_min_p >= 0.0 && recovery_min_p < 1.0)) {
      throw_error("AmclParams.recovery_min_p = ", recovery_min_p, " must be in [0, 1)");
    }
    if (alpha_fast > 0.0 && !(alpha_fast > alpha_slow)) {
      throw_error("AmclParams.alpha_fast = ", alpha_fast, " must be > alpha_slow = ", alpha_slow, " (or 0)");
    }
    if (!(std::isfinite(update_min_distance_m) && update_min_distance_m >= 0.0)) {
      throw_error("AmclParams.update_min_distance_m = ", update_min_distance_m, " m must be finite and >= 0");
    }
    if (!(std::isfinite(update_min_angle_rad) && update_min_angle_rad >= 0.0)) {
      throw_error("AmclParams.update_min_angle_rad = ", update_min_angle_rad, " rad must be finite and >= 0");
    }
    if (!(max_odometry_step_m > update_min_distance_m)) {
      throw_error("AmclParams.max_odometry_step_m = ", max_odometry_step_m, " m must be > update_min_distance_m = ",
                  update_min_distance_m, " m");
    }
    odometry_noise.validate();
    likelihood.validate();
  }
};

}  // namespace travkit::localization
