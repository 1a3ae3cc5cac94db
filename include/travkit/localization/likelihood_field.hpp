#pragma once
// The likelihood-field sensor model (Probabilistic Robotics, Sec. 6.4,
// Table 6.3) on an exact distance transform of the map's occupied cells:
// a beam's end point scores by its distance to the nearest obstacle.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/distance_transform.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/range_reading.hpp"

namespace travkit::localization {

/// The mixture p(z) = z_hit N(d; 0, sigma_hit) + z_rand / max_range_m for
/// a beam whose end point lies d [m] from the nearest occupied cell.
struct LikelihoodFieldParams {
  double z_hit = 0.7;           ///< weight of the Gaussian around obstacles, in [0, 1]
  double z_rand = 0.3;          ///< weight of random readings, uniform over [0, max_range_m], in [0, 1]
  /// [m] standard deviation of the hit Gaussian, > 0. It stands for the
  /// range noise of an indoor LiDAR (1-3 cm) plus how far the map's walls
  /// may sit from where the scans put them: cell quantisation (0.05 m cells)
  /// and the error of the poses the map was built from. 0.2 (ROS amcl)
  /// blurs the field more than a 0.05 m map needs, which leaves the
  /// posterior wider than the map is accurate.
  double sigma_hit_m = 0.15;
  double max_distance_m = 2.0;  ///< [m] distance-transform cap: farther end points (and those off the map) count as this far, > 0
  double max_range_m = 30.0;    ///< [m] readings at or beyond min(this, scan.range_max) are "no return" and skipped, > 0
  int max_beams = 60;           ///< beams used per scan, spread evenly over it; 0 uses all
  /// Exponent of each beam's p(z) in a particle's weight (Amcl applies it),
  /// in (0, 1]. The beams of one scan are not independent (one map error or
  /// unmapped object shows in neighbouring beams alike), and the full
  /// product lets a single scan collapse the particle set onto whichever
  /// particle happens to fit best, which makes global localisation fail;
  /// 0.2 weighs 60 beams as if 12 were independent. 1 is Table 6.3's product.
  double beam_exponent = 0.2;

  /// \throw travkit::Error naming the first field out of range, or when
  ///        z_hit + z_rand is not in (0, 1].
  void validate() const {
    using travkit::detail::throw_error;
    if (!(z_hit >= 0.0 && z_hit <= 1.0)) throw_error("LikelihoodFieldParams.z_hit = ", z_hit, " must be in [0, 1]");
    if (!(z_rand >= 0.0 && z_rand <= 1.0)) throw_error("LikelihoodFieldParams.z_rand = ", z_rand, " must be in [0, 1]");
    if (!(z_hit + z_rand > 0.0 && z_hit + z_rand <= 1.0 + 1e-12)) {
      throw_error("LikelihoodFieldParams: z_hit + z_rand = ", z_hit + z_rand, " must be in (0, 1]");
    }
    if (!(std::isfinite(sigma_hit_m) && sigma_hit_m > 0.0)) {
      throw_error("LikelihoodFieldParams.sigma_hit_m = ", sigma_hit_m, " m must be finite and > 0");
    }
    if (!(std::isfinite(max_distance_m) && max_distance_m > 0.0)) {
      throw_error("LikelihoodFieldParams.max_distance_m = ", max_distance_m, " m must be finite and > 0");
    }
    if (!(std::isfinite(max_range_m) && max_range_m > 0.0)) {
      throw_error("LikelihoodFieldParams.max_range_m = ", max_range_m, " m must be finite and > 0");
    }
    if (!(beam_exponent > 0.0 && beam_exponent <= 1.0)) {
      throw_error("LikelihoodFieldParams.beam_exponent = ", beam_exponent, " must be in (0, 1]");
    }
    if (max_beams < 0) throw_error("LikelihoodFieldParams.max_beams = ", max_beams, " must be >= 0");
  }
};

/// A beam end point in the robot's base frame, pre-divided by the map
/// resolution [cells], so scoring a particle is a rotation and a lookup.
struct BeamEndpoint {
  double x = 0.0;
  double y = 0.0;
};

/// log p(z) per map cell, precomputed once from the distance transform; a
/// particle's log-likelihood is the sum over the scan's selected beams
/// (independent beams, Table 6.3's product).
class LikelihoodField {
 public:
  /// From any grid meeting the Grid concept of core/grid.hpp (travkit's
  /// OccupancyGrid, a RosGridView over a nav_msgs/OccupancyGrid, a user's
  /// type); obstacles are its occupied cells by its own thresholds. The grid
  /// is read once and not kept.
  /// \throw travkit::Error when params fail validate(), the grid fails
  ///        check_grid, or the cap is too many cells for DistanceTransform.
  template <class Grid, class = std::enable_if_t<is_grid_v<Grid>>>
  LikelihoodField(const Grid& map, const LikelihoodFieldParams& params)
      : params_(params), width_(int(map.width())), height_(int(map.height())), resolution_(double(map.resolution())),
        T_grid_map_(Pose2(map.origin()).inverse()) {
    params.validate();
    check_grid(map, "LikelihoodField");
    const double cap_cells = std::ceil(params.max_distance_m / resolution_);
    if (!(cap_cells <= double(DistanceTransform::kMaxCapCells))) {
      travkit::detail::throw_error("LikelihoodFieldParams.max_distance_m = ", params.max_distance_m,
                                   " m is more than ", DistanceTransform::kMaxCapCells, " cells");
    }
    DistanceTransform transform;
    transform.compute(map, std::max(1, static_cast<int>(cap_cells)));
    log_p_.resize(transform.squared_distances().size());
    clearance_.resize(log_p_.size());
    for (std::size_t c = 0; c < log_p_.size(); ++c) {
      const double cells = std::sqrt(double(transform.squared_distances()[c]));
      log_p_[c] = log_p(std::min(cells * resolution_, params.max_distance_m));
      // 0 only on an obstacle; elsewhere at least 1, the floor of the capped distance.
      clearance_[c] = cells == 0.0 ? std::uint8_t(0) : std::uint8_t(std::clamp(std::floor(cells), 1.0, 255.0));
    }
    log_p_far_ = log_p(params.max_distance_m);
  }

  [[nodiscard]] const LikelihoodFieldParams& params() const noexcept { return params_; }

  /// log p(z) of a beam ending at distance `d_m` [m] from the nearest obstacle.
  [[nodiscard]] float log_p(double d_m) const noexcept {
    const double norm = 1.0 / (std::sqrt(2.0 * kPi<double>) * params_.sigma_hit_m);
    const double p = params_.z_hit * norm * std::exp(-0.5 * d_m * d_m / (params_.sigma_hit_m * params_.sigma_hit_m)) +
                     params_.z_rand / params_.max_range_m;
    return static_cast<float>(std::log(std::max(p, 1e-30)));
  }

  /// log p(z) for an end point in map-frame world coordinates (x, y) [m].
  [[nodiscard]] float log_p_at(double x, double y) const noexcept {
    const Eigen::Vector2d g = T_grid_map_.transform(Eigen::Vector2d(x, y)) / resolution_;
    return lookup(g.x(), g.y());
  }

  /// Fills `out` with the end points of the selected beams of `scan`, taken
  /// by the sensor at T_base_sensor on the robot: max_beams beams spread
  /// evenly (beam round(k (n - 1) / (m - 1))), of which those that are not
  /// hits by core/range_reading.hpp, with range_max taken as
  /// min(max_range_m, range_max), are skipped. The scan's header is the
  /// caller's to check (Amcl::update does). Allocates only when `out` has room for
  /// fewer than the selected beams: it is grown to hold all of them, hits or
  /// not, so after one scan no later scan of that size allocates, however
  /// many more of its beams hit.
  /// Returns the number of beams selected before skipping.
  std::size_t endpoints(const LaserScan& scan, const Pose2& T_base_sensor, std::vector<BeamEndpoint>& out) const {
    out.clear();
    const std::size_t n = scan.ranges.size();
    if (n == 0) return 0;
    const std::size_t m = params_.max_beams == 0 ? n : std::min(n, std::size_t(params_.max_beams));
    // Not left to push_back: growing to this scan's hits alone would make
    // the next scan with more hits allocate (Amcl promises no allocation
    // after its first scan).
    out.reserve(m);
    const double max_range = std::min(double(scan.range_max), params_.max_range_m);
    const double inv_res = 1.0 / resolution_;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t b = m == 1 ? 0 : (k * (n - 1) * 2 + (m - 1)) / (2 * (m - 1));  // round(k (n-1) / (m-1))
      const double r = double(scan.ranges[b]);
      if (!is_hit(r, double(scan.range_min), max_range)) continue;
      const double a = double(scan.angle_min) + double(b) * double(scan.angle_increment);
      const Eigen::Vector2d p = T_base_sensor.transform(Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
      out.push_back({p.x() * inv_res, p.y() * inv_res});
    }
    return m;
  }

  /// How many of `points` (from endpoints(), taken by the sensor at
  /// T_base_sensor) pass through an obstacle of the map, more than
  /// `margin_m` [m] before their end, for the robot at T_map_base: readings
  /// the map says cannot be, whatever moves in front of the sensor. People,
  /// furniture and other unmapped objects shorten readings; none lengthen
  /// one through a mapped wall, so a pose at which many beams see through
  /// walls is a wrong pose (or the map is out of date), where a low
  /// likelihood alone may be a crowd. Obstacles are the cells at distance 0
  /// in the distance transform; off the map nothing blocks.
  [[nodiscard]] std::size_t count_see_through(const Pose2& T_map_base, const Pose2& T_base_sensor,
                                              const std::vector<BeamEndpoint>& points, double margin_m) const noexcept {
    const Pose2 q = T_grid_map_ * T_map_base;
    const double c = std::cos(q.yaw), s = std::sin(q.yaw);
    const double inv_res = 1.0 / resolution_;
    const double qx = q.x * inv_res, qy = q.y * inv_res;
    // The sensor's origin in cells, and each end point, in the grid frame.
    const double ox = qx + c * T_base_sensor.x * inv_res - s * T_base_sensor.y * inv_res;
    const double oy = qy + s * T_base_sensor.x * inv_res + c * T_base_sensor.y * inv_res;
    const double margin_cells = margin_m * inv_res;
    std::size_t count = 0;
    for (const BeamEndpoint& p : points) {
      const double ex = qx + c * p.x - s * p.y, ey = qy + s * p.x + c * p.y;
      const double length = std::hypot(ex - ox, ey - oy);
      const double clear = length - margin_cells;  // the part of the ray that must be free
      if (!(clear > 0.0)) continue;
      count += ray_hits_obstacle(ox, oy, (ex - ox) / length, (ey - oy) / length, clear) ? 1 : 0;
    }
    return count;
  }

  /// Sum of log p(z) over `points` (from endpoints()) for the robot at
  /// T_map_base. End points off the map count as max_distance_m away.
  [[nodiscard]] double log_likelihood(const Pose2& T_map_base, const std::vector<BeamEndpoint>& points) const noexcept {
    const Pose2 q = T_grid_map_ * T_map_base;
    const double c = std::cos(q.yaw), s = std::sin(q.yaw);
    const double inv_res = 1.0 / resolution_;
    const double qx = q.x * inv_res, qy = q.y * inv_res;
    double sum = 0.0;
    for (const BeamEndpoint& p : points) sum += double(lookup(qx + c * p.x - s * p.y, qy + s * p.x + c * p.y));
    return sum;
  }

 private:
  [[nodiscard]] float lookup(double gx, double gy) const noexcept {
    // Negated test so NaN lands outside too.
    if (!(gx >= 0.0 && gy >= 0.0 && gx < double(width_) && gy < double(height_))) return log_p_far_;
    const auto i = static_cast<std::size_t>(gx), j = static_cast<std::size_t>(gy);
    return log_p_[j * std::size_t(width_) + i];
  }

  /// Whether the ray from (ox, oy) along the unit (dx, dy) [cells] meets an
  /// obstacle cell within `length` cells. The ray is first clipped to the
  /// grid (so a sensor pose far off the map costs nothing), then stepped
  /// by the clearance less one cell (an obstacle cell centred c cells away
  /// has no point nearer than c - 0.71), at least half a cell, so open
  /// space costs a few lookups.
  [[nodiscard]] bool ray_hits_obstacle(double ox, double oy, double dx, double dy, double length) const noexcept {
    double t0 = 0.5, t1 = length;  // from half a cell out: the sensor's own cell does not count
    const auto clip = [&](double origin, double direction, double size) {
      if (direction == 0.0) return origin >= 0.0 && origin < size;
      const double a = (0.0 - origin) / direction, b = (size - origin) / direction;
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
      return true;
    };
    if (!clip(ox, dx, double(width_)) || !clip(oy, dy, double(height_)) || !(t0 <= t1)) return false;
    // Steps of half a cell or more across at most the grid's diagonal; the
    // bound also stops a ray whose t no longer moves (an origin 1e300 away).
    const int max_steps = 2 * (width_ + height_) + 4;
    double t = t0;
    for (int step = 0; step < max_steps && t <= t1; ++step) {
      const double gx = ox + t * dx, gy = oy + t * dy;
      // A hair outside at the clipped ends, by rounding: nothing there.
      if (!(gx >= 0.0 && gy >= 0.0 && gx < double(width_) && gy < double(height_))) {
        t += 0.5;
        continue;
      }
      const std::uint8_t clearance =
          clearance_[static_cast<std::size_t>(gy) * std::size_t(width_) + static_cast<std::size_t>(gx)];
      if (clearance == 0) return true;
      t += std::max(0.5, double(clearance) - 1.0);
    }
    return false;
  }

  LikelihoodFieldParams params_;
  int width_;
  int height_;
  double resolution_;
  Pose2 T_grid_map_;
  std::vector<float> log_p_;
  std::vector<std::uint8_t> clearance_;  // [cells] floor of the capped distance to an obstacle, 0 on one
  float log_p_far_ = 0.0f;
};

}  // namespace travkit::localization
