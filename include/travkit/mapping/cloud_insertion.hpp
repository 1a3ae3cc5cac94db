#pragma once
// A 3D cloud's obstacle band, taken at a 6-DOF pose, inserted into a 2D
// occupancy grid: the map a robot of a given height needs, without going
// through a laser scan first.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/writable_grid.hpp"

namespace travkit::mapping {

/// Which points of a cloud are obstacles for the robot, in the MAP frame
/// (z = 0 is the floor the robot drives on).
struct CloudBandParams {
  float z_min_m = 0.05f;        ///< [m] ground clearance: lower points (floor, cables) are not obstacles
  float z_max_m = 0.40f;        ///< [m] robot height h_r: higher points cannot touch it
  float range_max_m = 30.0f;    ///< [m] horizontal distance from the sensor: points at or beyond it are dropped
  bool clear_free_space = true;  ///< trace free cells from the sensor to every obstacle cell

  /// \throw travkit::Error naming the field unless the band is finite with
  ///        z_min_m < z_max_m and range_max_m is finite and > 0.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(std::isfinite(z_min_m) && std::isfinite(z_max_m) && z_min_m < z_max_m)) {
      throw_error("CloudBandParams: z_min_m = ", z_min_m, " m and z_max_m = ", z_max_m,
                  " m must be finite with z_min_m < z_max_m");
    }
    if (!(std::isfinite(range_max_m) && range_max_m > 0.0f)) {
      throw_error("CloudBandParams: range_max_m = ", range_max_m, " m must be finite and > 0");
    }
  }
};

/// What one CloudBandInserter::insert call did.
struct CloudInsertionStats {
  std::size_t points_in_band = 0;   ///< finite points inside the band and range
  std::size_t points_ignored = 0;   ///< NaN/inf, outside the band, too far, or off the grid
  std::size_t obstacle_cells = 0;   ///< distinct cells marked occupied
  std::size_t free_cells = 0;       ///< distinct cells marked free
};

/// Inserts the obstacle band of 3D clouds at 6-DOF poses.
///
/// Per frame, every point is moved into the map frame (T_map_sensor, any
/// roll and pitch) and kept when z_min_m <= z <= z_max_m and its horizontal
/// distance to the sensor is < range_max_m (the half-open range of
/// core/range_reading.hpp, as every block reads ranges). Each distinct cell holding a
/// kept point gets ONE hit per frame, however many points fall into it, and
/// with clear_free_space each distinct cell crossed by the 2D rays from the
/// sensor's cell to those cells gets ONE miss, unless it is an obstacle cell
/// of the same frame (the rule OctoMap uses for a scan). Without the
/// per-frame de-duplication a dense cloud would saturate a cell in one
/// frame and the log-odds model would stop being a vote over frames.
///
/// This is the band-only reduction: points below the floor are ignored, so
/// stairwells and holes are not walled off. Use pff::Filter (virtual walls)
/// and insert_scan when the robot can meet descending stairs.
///
/// The inserter keeps a stamp per cell and the frame's cell lists; once a
/// grid size and a cloud size were seen, insert() allocates nothing.
class CloudBandInserter {
 public:
  /// \throw travkit::Error when params fail validate().
  explicit CloudBandInserter(const CloudBandParams& params = {}) : params_((params.validate(), params)) {}

  [[nodiscard]] const CloudBandParams& params() const noexcept { return params_; }

  /// Inserts `cloud` (sensor frame, any travkit cloud type) seen from
  /// T_map_sensor into `grid`, any WritableGrid (mapping/writable_grid.hpp).
  /// Non-finite points are skipped and counted.
  /// \throw travkit::Error when T_map_sensor has a non-finite entry or the
  ///        grid's geometry fails check_grid.
  template <class Grid, class Cloud>
  CloudInsertionStats insert(Grid& grid, const Cloud& cloud, const Pose3d& T_map_sensor) {
    require_writable_grid<Grid>();
    if (!T_map_sensor.matrix().allFinite()) {
      travkit::detail::throw_error("CloudBandInserter::insert: T_map_sensor has a non-finite entry");
    }
    check_grid(grid, "CloudBandInserter::insert");
    const GridGeometry geometry(grid);
    start_frame(std::size_t(geometry.width()) * std::size_t(geometry.height()));
    CloudInsertionStats stats;
    const Eigen::Matrix3f R = T_map_sensor.linear().cast<float>();
    const Eigen::Vector3f t = T_map_sensor.translation().cast<float>();
    const float range2 = params_.range_max_m * params_.range_max_m;
    const auto width = static_cast<std::size_t>(geometry.width());
    for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
      const Eigen::Vector3f p = R * Eigen::Vector3f(x, y, z) + t;
      const float dx = p.x() - t.x(), dy = p.y() - t.y();
      // Written so NaN fails every test and lands in the ignored count.
      const bool keep = p.z() >= params_.z_min_m && p.z() <= params_.z_max_m && dx * dx + dy * dy < range2;
      if (!keep) {
        ++stats.points_ignored;
        return;
      }
      const Eigen::Vector2d g = geometry.to_grid(double(p.x()), double(p.y()));
      if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < double(geometry.width()) && g.y() < double(geometry.height()))) {
        ++stats.points_ignored;
        return;
      }
      ++stats.points_in_band;
      const std::size_t cell = static_cast<std::size_t>(g.y()) * width + static_cast<std::size_t>(g.x());
      if (stamps_[cell] == hit_stamp_) return;
      stamps_[cell] = hit_stamp_;
      hit_cells_.push_back(static_cast<std::uint32_t>(cell));
    });
    stats.obstacle_cells = hit_cells_.size();

    if (params_.clear_free_space) {
      const Eigen::Vector2d sensor =
          geometry.to_grid(T_map_sensor.translation().x(), T_map_sensor.translation().y());
      const double w = geometry.width(), h = geometry.height();
      for (const std::uint32_t cell : hit_cells_) {
        const Eigen::Vector2d end(double(cell % width) + 0.5, double(cell / width) + 0.5);
        const Eigen::Vector2d d = end - sensor;
        double t0 = 0.0, t1 = 1.0;
        if (!detail::clip_segment(sensor, d, w, h, t0, t1)) continue;
        const Eigen::Vector2d a = sensor + t0 * d;
        traverse_cells(a, end, [&](int i, int j) {
          if (!geometry.contains(i, j)) return true;  // the clipped start may sit on the border
          const std::size_t c = std::size_t(j) * width + std::size_t(i);
          if (stamps_[c] == hit_stamp_ || stamps_[c] == free_stamp_) return true;
          stamps_[c] = free_stamp_;
          grid.update_miss(i, j);
          ++stats.free_cells;
          return true;
        });
      }
    }
    for (const std::uint32_t cell : hit_cells_) {
      grid.update_hit(static_cast<int>(cell % width), static_cast<int>(cell / width));
    }
    return stats;
  }

 private:
  // Two stamp values per frame mark "obstacle this frame" and "cleared this
  // frame", so the per-cell buffer is never wiped between frames.
  void start_frame(std::size_t n) {
    if (stamps_.size() != n || free_stamp_ >= 0xFFFFFFF0u) {
      stamps_.assign(n, 0);
      free_stamp_ = 0;
    }
    hit_stamp_ = free_stamp_ + 1;
    free_stamp_ += 2;
    hit_cells_.clear();
    if (hit_cells_.capacity() < 1024) hit_cells_.reserve(1024);
  }

  CloudBandParams params_;
  std::vector<std::uint32_t> stamps_;
  std::vector<std::uint32_t> hit_cells_;
  std::uint32_t hit_stamp_ = 0;
  std::uint32_t free_stamp_ = 0;
};

}  // namespace travkit::mapping
