#pragma once
// Ray casting of a planar laser scan into an occupancy grid (travkit's
// OccupancyGrid or any WritableGrid): exact cell traversal (Amanatides &
// Woo 1987) and the free / occupied update rules.
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/writable_grid.hpp"

namespace travkit::mapping {

/// Visits, in order from a to b, every cell (i, j) = (floor x, floor y)
/// holding a point of the segment a-b (grid coordinates [cells]); cells are
/// half-open [i, i+1) x [j, j+1). At an exact corner crossing this visits
/// the cell that owns the corner point: none extra when both coordinates go
/// the same way, and the cell on the side of the increasing coordinate when
/// they go opposite ways. `visit(i, j)` returns false to stop early.
/// Precondition: a and b finite and not too far apart for int cells.
template <class Visit>
void traverse_cells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) {
  int i = static_cast<int>(std::floor(a.x()));
  int j = static_cast<int>(std::floor(a.y()));
  const int end_i = static_cast<int>(std::floor(b.x()));
  const int end_j = static_cast<int>(std::floor(b.y()));
  const Eigen::Vector2d d = b - a;
  const int step_i = d.x() > 0.0 ? 1 : -1;
  const int step_j = d.y() > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] at which the segment reaches the next cell border
  // on each axis, computed from the border itself each time so that equal
  // crossings (exact corners) compare equal instead of drifting apart.
  const auto next_t = [&](int cell, int step, double start, double delta) {
    if (delta == 0.0) return kNever;
    const double border = step > 0 ? double(cell) + 1.0 : double(cell);
    return (border - start) / delta;
  };
  while (true) {
    if (!visit(i, j)) return;
    if (i == end_i && j == end_j) return;
    const double t_i = i == end_i ? kNever : next_t(i, step_i, a.x(), d.x());
    const double t_j = j == end_j ? kNever : next_t(j, step_j, a.y(), d.y());
    if (t_i < t_j) {
      i += step_i;
    } else if (t_j < t_i) {
      j += step_j;
    } else if (step_i == step_j) {
      i += step_i;  // corner owned by the diagonal cell: step both
      j += step_j;
    } else if (step_i > 0) {
      i += step_i;  // the corner point belongs to the cell on the +x side
    } else {
      j += step_j;  // ... or on the +y side
    }
  }
}

/// How scans are turned into updates.
struct InsertionParams {
  /// [m] beams with no return (+inf, >= range_max) mark free space up to
  /// min(this, range_max) and never an obstacle; 0 disables clearing.
  float no_return_clear_m = 3.0f;
  /// [m] cells whose centre is nearer than this to the sensor are never
  /// cleared. A scan made from a 3D sensor (PFF) says nothing about the
  /// sensor's blind zone: a VLP-16 at h_f sees the top of a band reaching
  /// h_r < h_f only beyond (h_f - h_r) / tan(15 deg), so nearer cells that
  /// its rays cross may hold an obstacle it cannot see. 0 (default) clears
  /// from the sensor's own cell, right for a 2D LiDAR.
  float clear_from_m = 0.0f;

  /// \throw travkit::Error unless no_return_clear_m and clear_from_m are finite and >= 0.
  void validate() const {
    if (!(std::isfinite(no_return_clear_m) && no_return_clear_m >= 0.0f)) {
      travkit::detail::throw_error("InsertionParams.no_return_clear_m = ", no_return_clear_m,
                                   " m must be finite and >= 0");
    }
    if (!(std::isfinite(clear_from_m) && clear_from_m >= 0.0f)) {
      travkit::detail::throw_error("InsertionParams.clear_from_m = ", clear_from_m, " m must be finite and >= 0");
    }
  }
};

/// What one insert_scan call did.
struct InsertionStats {
  std::size_t beams_hit = 0;       ///< beams that ended on an obstacle
  std::size_t beams_cleared = 0;   ///< no-return beams that only cleared
  std::size_t beams_ignored = 0;   ///< too close or invalid: below range_min, -inf, NaN, negative
  std::size_t beams_outside = 0;   ///< used beams whose ray left the grid (stopped at the border)
  std::size_t cells_updated = 0;   ///< update_hit + update_miss calls applied
};

namespace detail {

/// Clips segment a-b to the box [0, w] x [0, h] (Liang-Barsky). Returns false
/// when nothing is left; t0, t1 are the kept parameter range.
[[nodiscard]] inline bool clip_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& d, double w, double h,
                                       double& t0, double& t1) noexcept {
  t0 = 0.0;
  t1 = 1.0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x(), w - a.x(), a.y(), h - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

}  // namespace detail

/// Inserts one scan taken at T_map_sensor (sensor pose in the grid's world
/// frame). Beam k points at angle_min + k * angle_increment. Each range is
/// read by the one rule of core/range_reading.hpp: a hit (range_min <= r <
/// range_max) marks free every cell from the sensor's to the one before the
/// end cell and marks the end cell occupied; a no-return beam (r >=
/// range_max, +inf) only clears, out to min(no_return_clear_m, range_max);
/// too-close and invalid readings (r < range_min, -inf, NaN, negative) are
/// ignored and counted. Rays leaving the grid stop at its border; a hit
/// outside is not marked. Any finite range is safe, however large (a 1e12 m
/// beam with range_max = inf clears to the border), and so is any finite
/// pose, however far from the grid. Allocates nothing. `grid` is any
/// WritableGrid (mapping/writable_grid.hpp): each cell update is one
/// update_hit or update_miss call, for a cell inside the grid.
/// \throw travkit::Error when params are invalid, the scan's header fails
///        LaserScan::check_header, T_map_sensor is not finite, or the
///        grid's geometry fails check_grid.
template <class Grid>
InsertionStats insert_scan(Grid& grid, const LaserScan& scan, const Pose2& T_map_sensor,
                           const InsertionParams& params = {}) {
  require_writable_grid<Grid>();
  params.validate();
  scan.check_header("insert_scan");
  if (!is_finite(T_map_sensor)) travkit::detail::throw_error("insert_scan: T_map_sensor must be finite");
  check_grid(grid, "insert_scan");
  const GridGeometry geometry(grid);
  InsertionStats stats;
  const Eigen::Vector2d sensor = geometry.to_grid(T_map_sensor.x, T_map_sensor.y);
  const double w = geometry.width(), h = geometry.height();
  const double clear_m = std::min(double(params.no_return_clear_m), double(scan.range_max));
  const double blind_cells = double(params.clear_from_m) / geometry.resolution();
  const double blind2 = blind_cells * blind_cells;
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    const float r = scan.ranges[k];
    const RangeReading reading = scan.reading(r);
    const bool hit = reading == RangeReading::kHit;
    if (!hit && reading != RangeReading::kNoReturn) {
      ++stats.beams_ignored;
      continue;
    }
    if (hit) {
      ++stats.beams_hit;
    } else {
      ++stats.beams_cleared;
    }
    const double length = hit ? double(r) : clear_m;
    if (length <= 0.0) continue;
    const double angle = double(scan.angle(k)) + T_map_sensor.yaw;
    const Eigen::Vector2d end = geometry.to_grid(T_map_sensor.x + length * std::cos(angle),
                                                 T_map_sensor.y + length * std::sin(angle));
    const Eigen::Vector2d d = end - sensor;
    double t0 = 0.0, t1 = 1.0;
    if (!(d.allFinite() && detail::clip_segment(sensor, d, w, h, t0, t1))) {
      ++stats.beams_outside;
      continue;
    }
    const bool clipped = t0 > 0.0 || t1 < 1.0;
    if (clipped) ++stats.beams_outside;
    const Eigen::Vector2d a = t0 > 0.0 ? Eigen::Vector2d(sensor + t0 * d) : sensor;
    const Eigen::Vector2d b = t1 < 1.0 ? Eigen::Vector2d(sensor + t1 * d) : end;
    // Clipped end points lie on the grid's border up to rounding; with far
    // poses or huge ranges that rounding is large, and an end point far off
    // the grid would overflow the int cell indices, so such a beam is dropped.
    const auto near_grid = [w, h](const Eigen::Vector2d& p) {
      return p.x() >= -2.0 && p.y() >= -2.0 && p.x() <= w + 2.0 && p.y() <= h + 2.0;
    };
    if (!(near_grid(a) && near_grid(b))) {
      if (!clipped) ++stats.beams_outside;
      continue;
    }
    // The end cell exists only when the beam ends inside the grid's box.
    const bool end_inside = t1 >= 1.0;
    const int end_i = end_inside ? static_cast<int>(std::floor(end.x())) : -1;
    const int end_j = end_inside ? static_cast<int>(std::floor(end.y())) : -1;
    // A clipped ray starts on the border it enters by: at x = w or y = h
    // that point's cell is just outside, and rounding (FMA on aarch64) can
    // put an entry at x = 0 a hair outside too. Outside cells before the
    // first inside one are skipped; one after it means the ray has left.
    bool entered = false;
    traverse_cells(a, b, [&](int i, int j) {
      if (!geometry.contains(i, j)) return !entered;
      entered = true;
      const bool is_end = end_inside && i == end_i && j == end_j;
      if (is_end && hit) {
        grid.update_hit(i, j);
      } else {
        if (blind2 > 0.0) {
          const double dx = double(i) + 0.5 - sensor.x(), dy = double(j) + 0.5 - sensor.y();
          if (dx * dx + dy * dy < blind2) return true;
        }
        grid.update_miss(i, j);
      }
      ++stats.cells_updated;
      return true;
    });
  }
  return stats;
}

/// Sets every cell whose centre lies within `radius_m` of (x, y) [m], the
/// robot's footprint, to clamp_min: where the robot stands is free, and
/// that is stronger evidence than any beam (a 3D sensor's blind zone
/// usually covers it, so no beam may ever clear it). Cells outside the grid
/// are skipped. Returns the number of cells set.
/// \throw travkit::Error unless radius_m is finite and >= 0.
inline std::size_t clear_footprint(OccupancyGrid& grid, double x, double y, double radius_m) {
  if (!(std::isfinite(radius_m) && radius_m >= 0.0)) {
    travkit::detail::throw_error("clear_footprint: radius_m = ", radius_m, " m must be finite and >= 0");
  }
  if (!(std::isfinite(x) && std::isfinite(y))) return 0;
  const Eigen::Vector2d c = grid.world_to_grid(x, y);
  const double r = radius_m / grid.resolution();
  std::size_t updated = 0;
  const int i0 = std::max(0, static_cast<int>(std::floor(c.x() - r))), i1 = std::min(grid.width() - 1, static_cast<int>(std::floor(c.x() + r)));
  const int j0 = std::max(0, static_cast<int>(std::floor(c.y() - r))), j1 = std::min(grid.height() - 1, static_cast<int>(std::floor(c.y() + r)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double dx = double(i) + 0.5 - c.x(), dy = double(j) + 0.5 - c.y();
      if (dx * dx + dy * dy <= r * r && grid.set_probability(i, j, grid.params().clamp_min)) ++updated;
    }
  }
  return updated;
}

/// Marks only hits, clearing nothing: for every hit beam k with `keep(k)`,
/// the cells along the beam from its end out to `depth_m` beyond it each
/// get one update_hit (depth_m = 0: the end cell alone). Used to keep
/// hazards that later frames cannot see, e.g. the beams PFF closed with a
/// virtual wall (pff::Filter::winners() == BinAccumulator::kVirtualWall) go
/// into a layer of their own: a stair edge seen from 2 m is invisible from
/// 0.5 m, where a VLP-16's lowest ring passes over the hole, and ordinary
/// insertion would clear it again. A depth of a few decimetres covers the
/// stretch between PFF's wall (the last floor return) and the true edge.
/// Returns the number of cell updates (cells inside the grid). Hits are
/// read by core/range_reading.hpp. `grid` is any WritableGrid.
/// \throw travkit::Error unless depth_m is finite and >= 0, the scan's header
///        passes LaserScan::check_header, T_map_sensor is finite and the
///        grid's geometry passes check_grid.
template <class Grid, class Keep>
std::size_t mark_hits(Grid& grid, const LaserScan& scan, const Pose2& T_map_sensor, Keep&& keep,
                      double depth_m = 0.0) {
  require_writable_grid<Grid>();
  if (!(std::isfinite(depth_m) && depth_m >= 0.0)) {
    travkit::detail::throw_error("mark_hits: depth_m = ", depth_m, " m must be finite and >= 0");
  }
  scan.check_header("mark_hits");
  if (!is_finite(T_map_sensor)) travkit::detail::throw_error("mark_hits: T_map_sensor must be finite");
  check_grid(grid, "mark_hits");
  const GridGeometry geometry(grid);
  std::size_t marked = 0;
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    const float r = scan.ranges[k];
    if (!scan.is_hit(r) || !keep(k)) continue;
    const double angle = double(scan.angle(k)) + T_map_sensor.yaw;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d origin(T_map_sensor.x, T_map_sensor.y);
    const Eigen::Vector2d a = geometry.to_grid((origin + double(r) * dir).x(), (origin + double(r) * dir).y());
    const Eigen::Vector2d b =
        geometry.to_grid((origin + (double(r) + depth_m) * dir).x(), (origin + (double(r) + depth_m) * dir).y());
    // Far outside the grid the int cell indices of traverse_cells could
    // overflow; such beams cannot mark anything anyway.
    const double limit = 4.0 * double(geometry.width() + geometry.height());
    if (!(std::abs(a.x()) < limit && std::abs(a.y()) < limit && std::abs(b.x()) < limit && std::abs(b.y()) < limit)) {
      continue;
    }
    traverse_cells(a, b, [&](int i, int j) {
      if (!geometry.contains(i, j)) return true;
      grid.update_hit(i, j);
      ++marked;
      return true;
    });
  }
  return marked;
}

}  // namespace travkit::mapping
