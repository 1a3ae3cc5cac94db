#pragma once
// Adaptive Monte-Carlo localisation on a 2D occupancy grid: odometry motion
// model, likelihood-field sensor model, KLD-sampling particle count,
// low-variance resampling and augmented-MCL random particles for recovery
// (Probabilistic Robotics, Tables 4.4, 5.6, 6.3, 8.3, 8.4).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/amcl_params.hpp"
#include "travkit/localization/likelihood_field.hpp"
#include "travkit/localization/motion_model_differential.hpp"
#include "travkit/localization/motion_model_omni.hpp"
#include "travkit/localization/particle_clusters.hpp"
#include "travkit/localization/particle_kld.hpp"
#include "travkit/localization/particle_resampling.hpp"
#include "travkit/localization/particle_rng.hpp"
#include "travkit/localization/pose2_estimate.hpp"
#include "travkit/core/grid.hpp"

namespace travkit::localization {

/// A pose hypothesis of the robot's base in the map frame and its
/// importance weight (the set's weights sum to 1).
struct Particle {
  Pose2 pose;
  double weight = 0.0;
};

/// Why the last update() did or did not run the filter.
enum class AmclStatus : std::uint8_t {
  kUpdated,             ///< motion, weighting, estimate and resampling ran
  kMotionOnly,          ///< the scan had no usable beam: particles moved, weights kept
  kBelowMotionThreshold,  ///< odometry moved less than the update thresholds: nothing ran
  kNotInitialized,      ///< initialize() or initialize_global() has not been called
  kOdometryRejected,    ///< the odometry pose, or its increment, was not finite: skipped, state kept
  kOdometryJump,        ///< the increment was longer than max_odometry_step_m (an odometry reset
                        ///< or a corrupt reading): particles kept, odometry re-anchored here
  kScanRejected,        ///< the scan's header failed LaserScan::check_header, or T_base_sensor
                        ///< was not finite: skipped, state kept
  kScanOutOfOrder,      ///< the scan's stamp is older than the last one used: skipped, state kept
};

/// What a user can do with the estimate, from the last filter run.
enum class LocalizationState : std::uint8_t {
  kNotInitialized,  ///< no initialize() or initialize_global() yet
  kConverged,       ///< one cluster holds at least converged_cluster_weight of the particle weight: act on estimate()
  kAmbiguous,       ///< several clusters share the weight (a global start, look-alike places): estimate() is the
                    ///< heaviest, not yet to be trusted
  kLost,            ///< the scans fit the map far worse than they used to (recovery is drawing random
                    ///< particles): the estimate is stale
};

/// A short name of a status, for logs.
[[nodiscard]] inline const char* to_string(AmclStatus status) noexcept {
  switch (status) {
    case AmclStatus::kUpdated: return "updated";
    case AmclStatus::kMotionOnly: return "motion only (no usable beam)";
    case AmclStatus::kBelowMotionThreshold: return "below the motion threshold";
    case AmclStatus::kNotInitialized: return "not initialised";
    case AmclStatus::kOdometryRejected: return "odometry rejected (not finite)";
    case AmclStatus::kOdometryJump: return "odometry jump rejected (longer than max_odometry_step_m; re-anchored)";
    case AmclStatus::kScanRejected: return "scan rejected (bad header or sensor pose)";
    case AmclStatus::kScanOutOfOrder: return "scan rejected (stamp older than the last scan used)";
  }
  return "unknown";
}

/// A short name of a state, for logs and CSV columns.
[[nodiscard]] inline const char* to_string(LocalizationState state) noexcept {
  switch (state) {
    case LocalizationState::kNotInitialized: return "not_initialized";
    case LocalizationState::kConverged: return "converged";
    case LocalizationState::kAmbiguous: return "ambiguous";
    case LocalizationState::kLost: return "lost";
  }
  return "unknown";
}

/// What the last filter update did.
struct AmclUpdateStats {
  std::size_t particles = 0;         ///< particles after resampling
  std::size_t beams_used = 0;        ///< beams scored per particle
  std::size_t kld_bins = 0;          ///< histogram bins the resampled set occupied
  std::size_t random_particles = 0;  ///< random particles drawn (augmented MCL), near the estimate or over free space
  double effective_particles = 0.0;  ///< 1 / sum w^2 before resampling
  double w_avg = 0.0;   ///< [1/m] weighted mean per-beam likelihood, exp(log p(z | x) / beams), over the particles
  double w_best = 0.0;  ///< [1/m] the best particle's per-beam likelihood: what recovery follows
  double w_slow = 0.0;  ///< [1/m] long-term average of w_best (alpha_slow)
  double w_fast = 0.0;  ///< [1/m] short-term average of w_best (alpha_fast)
  std::size_t clusters = 0;     ///< clusters of the weighted set (ParticleClusters, KLD bin sizes)
  double cluster_weight = 0.0;  ///< the heaviest cluster's share of the weight: the estimate's support
  /// Share of the beams used that pass through a mapped obstacle, more than
  /// see_through_margin_m before their end, at the estimate
  /// (LikelihoodField::count_see_through): high when the pose is wrong, not
  /// when people block the view.
  double see_through = 0.0;
  double see_through_avg = 0.0;  ///< its running average (see_through_alpha), what gates recovery
  /// The motion was drawn a second time with wider noise and that draw kept
  /// (AmclParams::retry_fit_ratio): the odometry missed part of the motion.
  bool motion_retried = false;
};

/// The filter. update() takes the odometry pose (the robot's base in the
/// odometry frame), a scan and the sensor's pose on the robot, and runs
/// when odometry moved update_min_distance_m or turned update_min_angle_rad
/// since the last run (or after an initialise or force_update()):
/// 1. motion: each particle moves by a noisy draw of the odometry increment;
/// 2. sensor: log w = sum over the selected beams of log p(z) (likelihood field).
///    When the best particle fits the scan far worse than usual, the motion
///    is drawn once more, retry_noise_scale times wider, and that draw is
///    kept if it fits clearly better (AmclParams::retry_fit_ratio): real
///    odometry can miss a 25 deg turn between two scans;
/// 3. estimate: the weighted particles are clustered (ParticleClusters,
///    bins of the KLD sizes) and the estimate is the heaviest cluster's
///    weighted mean (circular mean of yaw) and covariance, so it stays on
///    one hypothesis when the set splits; state() says converged,
///    ambiguous or lost;
/// 4. recovery: w_best is the best particle's per-beam likelihood
///    exp(log p(z | x) / beams), the geometric mean over beams, so it does
///    not swing by orders of magnitude with the number of beams as the
///    full product would. The best particle, not the weighted mean of all
///    (the book's w_avg): motion noise after a fast turn spreads the set
///    and lowers the mean while the best particle still fits. w_slow and
///    w_fast follow it, p = 1 - w_fast / w_slow; random particles are drawn
///    only when p exceeds recovery_min_p while the running share of beams
///    that pass through mapped walls at the estimate (see_through) is at
///    least recovery_see_through: people around the robot lower the fit as
///    much as a kidnapping does, but only a wrong pose puts beams through
///    walls. Half of them are drawn around the estimate (a slip), the rest
///    over free space, each the best of recovery_candidates uniform draws
///    scored on the scan (a kidnapping);
/// 5. resampling: the count n = clamp(KLD bound of the bins occupied by a
///    resample of the current size and by the random particles, min, max),
///    then low-variance selection of n minus the random particles.
/// A global start (initialize_global()) spreads max_particles over free
/// space, and the first scan after it makes each particle the best of
/// global_start_candidates uniform draws scored on that scan.
/// The buffers are sized for max_particles at construction; after the
/// first scan sets the end-point buffer, an update allocates nothing.
///
/// Per-call data is checked: a non-finite odometry pose (or increment), a
/// scan whose header fails LaserScan::check_header or a non-finite sensor
/// pose, or a scan stamped before the last one used, is skipped with a
/// status saying so (last_status(), and counted in rejected_updates()). A
/// scan with a different beam count from the last is used (its beams are
/// selected afresh; the end-point buffer grows once if it is longer). The
/// filter keeps its state and the next good input
/// continues from the last good odometry pose, so bad lines in a log never
/// turn the particles into NaN.
///
/// `Engine` is the random engine (any UniformRandomBitGenerator giving full
/// 32- or 64-bit words); `Amcl` is the seeded std::mt19937_64 default.
template <class Engine>
class BasicAmcl {
 public:
  /// From any grid meeting the Grid concept of core/grid.hpp (travkit's
  /// OccupancyGrid, a RosGridView over a nav_msgs/OccupancyGrid, a user's
  /// type), by its own free/occupied thresholds. Keeps no reference to
  /// `map`: the likelihood field and the list of free cells are built here.
  /// \throw travkit::Error when params fail validate() or the grid fails check_grid.
  template <class Grid, class = std::enable_if_t<is_grid_v<Grid>>>
  BasicAmcl(const Grid& map, const AmclParams& params, std::uint64_t seed)
      : BasicAmcl(map, params, BasicParticleRng<Engine>(seed)) {}

  /// The same with the caller's engine, e.g. one shared with the rest of a
  /// simulation, or a faster one than mt19937_64.
  template <class Grid, class = std::enable_if_t<is_grid_v<Grid>>>
  BasicAmcl(const Grid& map, const AmclParams& params, Engine engine)
      : BasicAmcl(map, params, BasicParticleRng<Engine>(std::move(engine))) {}

 private:
  template <class Grid>
  BasicAmcl(const Grid& map, const AmclParams& params, BasicParticleRng<Engine> rng)
      : params_((params.validate(), params)), field_(map, params.likelihood), rng_(std::move(rng)),
        bins_(2 * params.max_particles, params.bin_xy_m, params.bin_yaw_rad),
        clusters_(params.max_particles, params.bin_xy_m, params.bin_yaw_rad), resolution_(double(map.resolution())),
        width_(int(map.width())), height_(int(map.height())), origin_(Pose2(map.origin())) {
    const GridThresholds thresholds = grid_thresholds(map);
    for (int j = 0; j < int(map.height()); ++j) {
      for (int i = 0; i < width_; ++i) {
        if (cell_state(map, i, j, thresholds) == CellState::kFree) {
          free_cells_.push_back(std::uint32_t(j) * std::uint32_t(width_) + std::uint32_t(i));
        }
      }
    }
    particles_.reserve(params.max_particles);
    next_.reserve(params.max_particles);
    before_move_.reserve(params.max_particles);
    log_w_.reserve(params.max_particles);
    weights_.reserve(params.max_particles);
    indices_.reserve(params.max_particles);
  }

 public:
  /// max_particles particles drawn from N(mean, covariance), covariance over
  /// (x [m], y [m], yaw [rad]).
  /// \throw travkit::Error unless mean is finite and within one map size
  ///        of the map, and covariance finite, symmetric, positive
  ///        semi-definite and with variances of at most 1e12.
  void initialize(const Pose2& mean, const Eigen::Matrix3d& covariance) {
    using travkit::detail::throw_error;
    if (!(std::isfinite(mean.x) && std::isfinite(mean.y) && std::isfinite(mean.yaw))) {
      throw_error("Amcl::initialize: the mean pose must be finite");
    }
    // Off the map every particle scores alike and nothing can pull the set
    // back: a start more than one map size away from it is a mistake.
    const Eigen::Vector2d in_grid = origin_.inverse().transform(Eigen::Vector2d(mean.x, mean.y)) / resolution_;
    const double margin = double(width_ + height_);
    if (!(in_grid.x() >= -margin && in_grid.y() >= -margin && in_grid.x() <= width_ + margin &&
          in_grid.y() <= height_ + margin)) {
      throw_error("Amcl::initialize: the mean pose (", mean.x, ", ", mean.y, ") m is more than a map size off the map");
    }
    if (!covariance.allFinite() || !covariance.isApprox(covariance.transpose(), 1e-9)) {
      throw_error("Amcl::initialize: the covariance must be finite and symmetric");
    }
    if (!(covariance.diagonal().maxCoeff() <= 1e12)) {
      throw_error("Amcl::initialize: covariance diagonal up to ", covariance.diagonal().maxCoeff(),
                  " is beyond any map (at most 1e12 m^2 or rad^2)");
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    if (eigen.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, eigen.eigenvalues().maxCoeff())) {
      throw_error("Amcl::initialize: the covariance must be positive semi-definite");
    }
    const Eigen::Matrix3d root =
        eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    particles_.resize(params_.max_particles);
    for (Particle& p : particles_) {
      const Eigen::Vector3d d = root * Eigen::Vector3d(rng_.normal(), rng_.normal(), rng_.normal());
      p = {{mean.x + d.x(), mean.y + d.y(), wrap_to_pi(mean.yaw + d.z())}, 1.0 / double(particles_.size())};
    }
    start();
  }

  /// Global localisation: max_particles particles over the map's free
  /// cells, uniform in yaw. Stratified rather than independent draws:
  /// free cells are taken systematically (every free_cells / n-th in
  /// row-major order from a random offset, at a random point of the cell)
  /// and yaws follow the golden-ratio sequence from a random start, so no
  /// large region of pose space is left without a particle, as independent
  /// uniform draws leave by chance.
  /// \throw travkit::Error when the map has no free cell.
  void initialize_global() {
    if (free_cells_.empty()) travkit::detail::throw_error("Amcl::initialize_global: the map has no free cell");
    particles_.resize(params_.max_particles);
    const double n = double(particles_.size());
    const double stride = double(free_cells_.size()) / n;
    const double offset = rng_.uniform() * stride;
    constexpr double kGolden = 0.6180339887498949;
    double yaw_fraction = rng_.uniform();
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      const auto c = std::min(free_cells_.size() - 1, static_cast<std::size_t>(offset + double(k) * stride));
      yaw_fraction += kGolden;
      yaw_fraction -= std::floor(yaw_fraction);
      particles_[k] = {free_pose(free_cells_[c], kPi<double> * (2.0 * yaw_fraction - 1.0)), 1.0 / n};
    }
    start();
    global_start_pending_ = params_.global_start_candidates > 1;
  }

  /// Runs the next update() whatever the motion since the last one.
  void force_update() noexcept { force_ = true; }

  /// One step with the odometry pose `odometry` (base in the odometry
  /// frame) and `scan`, taken by the sensor at T_base_sensor on the robot.
  /// Returns true when the filter ran (kUpdated or kMotionOnly); otherwise
  /// last_status() says why not. Never throws for bad per-call data.
  bool update(const Pose2& odometry, const LaserScan& scan, const Pose2& T_base_sensor) {
    status_ = step(odometry, scan, T_base_sensor);
    if (status_ == AmclStatus::kOdometryRejected || status_ == AmclStatus::kOdometryJump ||
        status_ == AmclStatus::kScanRejected || status_ == AmclStatus::kScanOutOfOrder) {
      ++rejected_;
    }
    return status_ == AmclStatus::kUpdated || status_ == AmclStatus::kMotionOnly;
  }

  /// Why the last update() did or did not run.
  [[nodiscard]] AmclStatus last_status() const noexcept { return status_; }
  /// update() calls skipped for bad data (kOdometryRejected, kOdometryJump,
  /// kScanRejected, kScanOutOfOrder) since construction.
  [[nodiscard]] std::size_t rejected_updates() const noexcept { return rejected_; }

  /// The mean pose and covariance of the heaviest particle cluster at the
  /// last update (of the initial particles before one), stamped with the
  /// scan's stamp.
  [[nodiscard]] const Pose2Estimate& estimate() const noexcept { return estimate_; }
  /// Whether estimate() can be acted on.
  [[nodiscard]] LocalizationState state() const noexcept { return state_; }
  [[nodiscard]] const std::vector<Particle>& particles() const noexcept { return particles_; }
  [[nodiscard]] const AmclUpdateStats& last_update() const noexcept { return stats_; }
  [[nodiscard]] const LikelihoodField& likelihood_field() const noexcept { return field_; }
  [[nodiscard]] const AmclParams& params() const noexcept { return params_; }
  [[nodiscard]] std::size_t free_cell_count() const noexcept { return free_cells_.size(); }

 private:
  AmclStatus step(const Pose2& odometry, const LaserScan& scan, const Pose2& T_base_sensor) {
    if (particles_.empty()) return AmclStatus::kNotInitialized;
    if (!is_finite(odometry)) return AmclStatus::kOdometryRejected;
    if (scan.header_problem() != nullptr || !is_finite(T_base_sensor)) return AmclStatus::kScanRejected;
    if (has_stamp_ && scan.stamp < last_stamp_) return AmclStatus::kScanOutOfOrder;
    if (!has_odometry_) {
      odometry_last_ = odometry;
      has_odometry_ = true;
    }
    const Pose2 delta = odometry_last_.inverse() * odometry;
    // Finite poses far apart (1e308 and -1e308) can still give an infinite increment.
    if (!is_finite(delta)) return AmclStatus::kOdometryRejected;
    if (!(std::hypot(delta.x, delta.y) <= params_.max_odometry_step_m)) {
      odometry_last_ = odometry;
      return AmclStatus::kOdometryJump;
    }
    const bool moved = std::hypot(delta.x, delta.y) >= params_.update_min_distance_m ||
                       std::abs(delta.yaw) >= params_.update_min_angle_rad;
    if (!moved && !force_) return AmclStatus::kBelowMotionThreshold;
    const Pose2 odometry_before = odometry_last_;
    if (params_.retry_fit_ratio > 0.0) before_move_ = particles_;  // within the reserved capacity
    move(odometry);
    last_stamp_ = scan.stamp;
    has_stamp_ = true;
    stats_ = AmclUpdateStats{};
    field_.endpoints(scan, T_base_sensor, endpoints_);
    stats_.beams_used = endpoints_.size();
    if (endpoints_.empty()) {  // nothing to weigh the particles with: motion only
      compute_estimate(scan.stamp);
      stats_.particles = particles_.size();
      return AmclStatus::kMotionOnly;
    }
    const bool global_start = global_start_pending_;
    if (global_start_pending_) search_global_start();
    const double w_slow_before = w_slow_, w_fast_before = w_fast_;
    weigh();
    if (!global_start) retry_motion(odometry_before, odometry, w_slow_before, w_fast_before);
    compute_estimate(scan.stamp);
    stats_.see_through = double(field_.count_see_through(estimate_.pose, T_base_sensor, endpoints_,
                                                         params_.see_through_margin_m)) /
                         double(endpoints_.size());
    see_through_avg_ += params_.see_through_alpha * (stats_.see_through - see_through_avg_);
    stats_.see_through_avg = see_through_avg_;
    const double p_random = recovery_probability();
    state_ = p_random > 0.0 ? LocalizationState::kLost : state_from_clusters();
    resample(p_random);
    return AmclStatus::kUpdated;
  }

  /// The first scan after a global start: each particle is the best of
  /// itself and global_start_candidates - 1 uniform draws over free space,
  /// scored on this scan. A uniform set of max_particles leaves well under
  /// one particle within 0.5 m and 10 deg of the truth on a building-sized
  /// map, and the set then locks onto whatever look-alike place had one;
  /// drawing the start from the first measurement as well (the dual of the
  /// motion proposal, as Mixture-MCL does) puts dozens there.
  void search_global_start() {
    global_start_pending_ = false;
    for (Particle& p : particles_) {
      double best = field_.log_likelihood(p.pose, endpoints_);
      for (std::size_t c = 1; c < params_.global_start_candidates; ++c) {
        const Pose2 candidate = random_free_pose();
        const double score = field_.log_likelihood(candidate, endpoints_);
        if (score > best) {
          best = score;
          p.pose = candidate;
        }
      }
    }
  }

  void start() {
    force_ = true;
    has_odometry_ = false;  // the next odometry pose is where these particles are
    has_stamp_ = false;     // a new start may replay from an earlier time
    global_start_pending_ = false;
    w_slow_ = w_fast_ = 0.0;
    see_through_avg_ = 0.0;
    compute_estimate(estimate_.stamp);
    state_ = state_from_clusters();
  }

  [[nodiscard]] LocalizationState state_from_clusters() const noexcept {
    return stats_.cluster_weight >= params_.converged_cluster_weight ? LocalizationState::kConverged
                                                                     : LocalizationState::kAmbiguous;
  }

  /// The share of random particles, 0 unless augmented MCL's
  /// p = 1 - w_fast / w_slow exceeds recovery_min_p while the running
  /// see-through share is at least recovery_see_through; then the larger of
  /// the two ramps from 0 at their thresholds to 1. 0 when there is no free
  /// cell to draw from.
  [[nodiscard]] double recovery_probability() const noexcept {
    if (!(params_.alpha_fast > 0.0 && w_slow_ > 0.0) || free_cells_.empty()) return 0.0;
    // A worse fit alone may be a crowd around the robot; only a fit that
    // fell while the map contradicts the estimate means the pose is wrong.
    if (see_through_avg_ < params_.recovery_see_through) return 0.0;
    const double p = std::max(0.0, 1.0 - w_fast_ / w_slow_);
    if (!(p > params_.recovery_min_p)) return 0.0;
    // The share grows with whichever evidence is stronger: how far the fit
    // fell, or how much of the scan the map rules out at the estimate (in
    // a look-alike corridor the fit barely falls).
    const double from_fit = (p - params_.recovery_min_p) / (1.0 - params_.recovery_min_p);
    const double from_map = params_.recovery_see_through < 1.0 ? (see_through_avg_ - params_.recovery_see_through) /
                                                                    (1.0 - params_.recovery_see_through)
                                                              : 0.0;
    return std::min(1.0, std::max(from_fit, from_map));
  }

  void move(const Pose2& odometry) {
    if (params_.motion_model == MotionModel::kDifferential) {
      const DifferentialMotion motion(params_.odometry_noise, odometry_last_, odometry);
      for (Particle& p : particles_) p.pose = motion.sample(p.pose, rng_);
    } else {
      const OmniMotion motion(params_.odometry_noise, odometry_last_, odometry);
      for (Particle& p : particles_) p.pose = motion.sample(p.pose, rng_);
    }
    odometry_last_ = odometry;
    force_ = false;
  }

  /// The second, wider motion draw of AmclParams::retry_fit_ratio, from the
  /// particles as they were before this update's motion.
  void retry_motion(const Pose2& from, const Pose2& to, double w_slow_before, double w_fast_before) {
    if (!(params_.retry_fit_ratio > 0.0 && w_slow_before > 0.0 && stats_.w_best < params_.retry_fit_ratio * w_slow_before))
      return;
    OdometryNoise wide = params_.odometry_noise;
    const double scale2 = params_.retry_noise_scale * params_.retry_noise_scale;
    wide.alpha1 *= scale2;
    wide.alpha2 *= scale2;
    wide.alpha3 *= scale2;
    wide.alpha4 *= scale2;
    next_ = before_move_;
    double best = -1e300;
    const auto draw = [&](const auto& motion) {
      for (Particle& p : next_) {
        p.pose = motion.sample(p.pose, rng_);
        best = std::max(best, field_.log_likelihood(p.pose, endpoints_));
      }
    };
    if (params_.motion_model == MotionModel::kDifferential) {
      draw(DifferentialMotion(wide, from, to));
    } else {
      draw(OmniMotion(wide, from, to));
    }
    const double w_best_retry = std::exp(best / double(endpoints_.size()));
    if (!(w_best_retry >= params_.retry_min_gain * stats_.w_best && w_best_retry >= params_.retry_min_fit * w_slow_before))
      return;
    particles_.swap(next_);
    // The averages see this update once, with the draw that was kept.
    w_slow_ = w_slow_before;
    w_fast_ = w_fast_before;
    weigh();
    stats_.motion_retried = true;
  }

  void weigh() {
    const std::size_t n = particles_.size();
    log_w_.resize(n);
    double best = -1e300;
    for (std::size_t i = 0; i < n; ++i) {
      log_w_[i] = field_.log_likelihood(particles_[i].pose, endpoints_);
      best = std::max(best, log_w_[i]);
    }
    weights_.resize(n);
    const double inv_beams = 1.0 / double(endpoints_.size());
    const double gamma = params_.likelihood.beam_exponent;
    double total = 0.0, w_avg = 0.0;
    const double w_best = std::exp(best * inv_beams);
    for (std::size_t i = 0; i < n; ++i) {
      w_avg += particles_[i].weight * std::exp(log_w_[i] * inv_beams);
      weights_[i] = particles_[i].weight * std::exp(gamma * (log_w_[i] - best));
      total += weights_[i];
    }
    double sum_sq = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      weights_[i] /= total;
      particles_[i].weight = weights_[i];
      sum_sq += weights_[i] * weights_[i];
    }
    stats_.effective_particles = 1.0 / sum_sq;
    w_slow_ = w_slow_ == 0.0 ? w_best : w_slow_ + params_.alpha_slow * (w_best - w_slow_);
    w_fast_ = w_fast_ == 0.0 ? w_best : w_fast_ + params_.alpha_fast * (w_best - w_fast_);
    stats_.w_avg = w_avg;
    stats_.w_best = w_best;
    stats_.w_slow = w_slow_;
    stats_.w_fast = w_fast_;
  }

  void resample(double p_random) {
    // KLD: the bins of a resample at the current size give the count.
    low_variance_select(weights_, particles_.size(), rng_.uniform(), indices_);
    bins_.clear();
    for (const std::uint32_t i : indices_) bins_.add(particles_[i].pose);
    std::size_t n = kld_count();
    // Augmented MCL: random particles are counted in the bins too, as every
    // sample is in KLD-sampling, so a spread of random particles raises
    // the count (to max_particles when more than a few percent are random).
    next_.clear();
    const double u = rng_.uniform();
    while (p_random > 0.0) {
      const auto target = std::min(n, static_cast<std::size_t>(p_random * double(n) + u));
      while (next_.size() < target) {
        // Every other one near the estimate: a slip or a small error is
        // found again there long before a uniform draw lands close to it.
        const bool local = params_.recovery_local_share > 0.0 &&
                           rng_.uniform() < params_.recovery_local_share;
        next_.push_back({local ? near_estimate_pose() : scan_matched_free_pose(), 0.0});
        bins_.add(next_.back().pose);
      }
      const std::size_t grown = std::max(n, kld_count());
      if (grown == n) break;
      n = grown;
    }
    stats_.kld_bins = bins_.count();
    const std::size_t n_random = next_.size();
    low_variance_select(weights_, n - n_random, rng_.uniform(), indices_);
    for (const std::uint32_t i : indices_) next_.push_back({particles_[i].pose, 0.0});
    const double w = 1.0 / double(n);
    for (Particle& p : next_) p.weight = w;
    particles_.swap(next_);
    stats_.particles = n;
    stats_.random_particles = n_random;
  }

  /// clamp(KLD bound of the bins counted so far, min_particles, max_particles).
  [[nodiscard]] std::size_t kld_count() const noexcept {
    const double bound = std::ceil(kld_particle_bound(bins_.count(), params_.kld_err, params_.kld_z));
    return std::clamp(static_cast<std::size_t>(std::min(bound, double(params_.max_particles))), params_.min_particles,
                      params_.max_particles);
  }

  void compute_estimate(double stamp) {
    double total = 0.0;
    for (const Particle& p : particles_) total += p.weight;
    const ParticleCluster cluster = clusters_.heaviest(particles_, total);
    stats_.clusters = clusters_.cluster_count();
    stats_.cluster_weight = cluster.weight;
    estimate_ = {stamp, cluster.mean, cluster.covariance};
  }

  /// A random point of free cell `c` with heading `yaw`.
  Pose2 free_pose(std::uint32_t c, double yaw) noexcept {
    const double i = double(c % std::uint32_t(width_)) + rng_.uniform();
    const double j = double(c / std::uint32_t(width_)) + rng_.uniform();
    const Eigen::Vector2d p = origin_.transform(Eigen::Vector2d(i * resolution_, j * resolution_));
    return {p.x(), p.y(), yaw};
  }

  Pose2 near_estimate_pose() noexcept {
    const Pose2& e = estimate_.pose;
    return {e.x + rng_.normal(params_.recovery_local_std_m), e.y + rng_.normal(params_.recovery_local_std_m),
            wrap_to_pi(e.yaw + rng_.normal(params_.recovery_local_std_rad))};
  }

  /// The best of recovery_candidates uniform draws over free space, scored
  /// on the current scan: a uniform draw lands near a kidnapped robot's
  /// true pose once in thousands, the best of 20 twenty times as often.
  Pose2 scan_matched_free_pose() noexcept {
    Pose2 best = random_free_pose();
    if (params_.recovery_candidates <= 1 || endpoints_.empty()) return best;
    double best_score = field_.log_likelihood(best, endpoints_);
    for (std::size_t c = 1; c < params_.recovery_candidates; ++c) {
      const Pose2 candidate = random_free_pose();
      const double score = field_.log_likelihood(candidate, endpoints_);
      if (score > best_score) {
        best_score = score;
        best = candidate;
      }
    }
    return best;
  }

  Pose2 random_free_pose() noexcept {
    const std::uint32_t c = free_cells_[rng_.below(static_cast<std::uint32_t>(free_cells_.size()))];
    return free_pose(c, rng_.uniform(-kPi<double>, kPi<double>));
  }

  AmclParams params_;
  LikelihoodField field_;
  BasicParticleRng<Engine> rng_;
  KldBins bins_;
  ParticleClusters clusters_;
  double resolution_;
  int width_;
  int height_;
  Pose2 origin_;
  std::vector<std::uint32_t> free_cells_;
  std::vector<Particle> particles_, next_, before_move_;
  std::vector<double> log_w_, weights_;
  std::vector<std::uint32_t> indices_;
  std::vector<BeamEndpoint> endpoints_;
  Pose2 odometry_last_;
  bool has_odometry_ = false;
  double last_stamp_ = 0.0;
  bool has_stamp_ = false;
  bool force_ = false;
  bool global_start_pending_ = false;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  double see_through_avg_ = 0.0;
  AmclUpdateStats stats_;
  AmclStatus status_ = AmclStatus::kNotInitialized;
  LocalizationState state_ = LocalizationState::kNotInitialized;
  std::size_t rejected_ = 0;
  Pose2Estimate estimate_{0.0, Pose2{}, Eigen::Matrix3d::Zero()};
};

/// AMCL with the seeded std::mt19937_64 engine: the same particles for a
/// seed with every standard library.
using Amcl = BasicAmcl<std::mt19937_64>;

}  // namespace travkit::localization
