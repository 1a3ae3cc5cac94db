#pragma once
// The map a perfect sensor would build: a scene's free and blocked floor
// cells for a robot of a given height, in any OccupancyGrid geometry, so a
// map and its ground truth can be compared cell for cell.
#include <cmath>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "travkit/core/error.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// Which column above a cell must be clear for the cell to be free.
struct GroundTruthBand {
  double z_low_m = 0.05;  ///< [m] ground clearance: solids wholly below do not block
  double z_high_m = 0.40;  ///< [m] robot height h_r (a 2D LiDAR: z_low_m = z_high_m = its height)
  /// Cells whose floor is not at z = 0 (stairwells, holes) are blocked: a
  /// robot must not drive there. false: only solids count, as for a 2D LiDAR.
  bool require_level_floor = true;
  /// Samples per cell side, >= 1: the cell is blocked when any of the
  /// n x n samples is. 1 samples the centre only; n >= 2 spreads the samples
  /// from corner to corner (inset by 1e-6 of a cell so a surface lying on a
  /// cell border blocks one cell, not two), so any solid wider than
  /// 1 / (n - 1) of a cell is caught: a map cell that holds part of an
  /// obstacle is an occupied cell, and the truth must say so too.
  int samples_per_side = 3;

  /// \throw travkit::Error unless both heights are finite with z_low_m <= z_high_m and samples_per_side is in [1, 16].
  void validate() const {
    if (!(std::isfinite(z_low_m) && std::isfinite(z_high_m) && z_low_m <= z_high_m)) {
      travkit::detail::throw_error("GroundTruthBand: z_low_m = ", z_low_m, " m and z_high_m = ", z_high_m,
                                   " m must be finite with z_low_m <= z_high_m");
    }
    if (samples_per_side < 1 || samples_per_side > 16) {
      travkit::detail::throw_error("GroundTruthBand: samples_per_side = ", samples_per_side, " must be in [1, 16]");
    }
  }
};

/// Overwrites `grid` with the scene's truth: a cell whose centre lies in
/// `area` (closed) is occupied (clamp_max) when at one of its samples (see
/// GroundTruthBand::samples_per_side) the column [z_low_m, z_high_m] meets
/// a solid or, with require_level_floor, the floor is missing or not at 0;
/// otherwise free (clamp_min). Cells outside `area` are left as they are, so a fresh grid
/// keeps them unknown: the truth is only claimed where maps are scored.
/// \throw travkit::Error when band fails validate().
inline void fill_ground_truth(const Scene& scene, const Rect& area, const GroundTruthBand& band,
                              mapping::OccupancyGrid& grid) {
  band.validate();
  const mapping::LogOddsParams& p = grid.params();
  const int n = band.samples_per_side;
  // Offset of sample k from the cell centre [cells], in (-0.5, 0.5).
  const auto offset = [n](int k) { return n == 1 ? 0.0 : (-0.5 + 1e-6) + (1.0 - 2e-6) * double(k) / double(n - 1); };
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(grid.origin().yaw).toRotationMatrix();
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const Eigen::Vector2d c = grid.cell_center(i, j);
      if (!area.contains(c.x(), c.y())) continue;
      bool blocked = false;
      for (int sj = 0; sj < n && !blocked; ++sj) {
        for (int si = 0; si < n && !blocked; ++si) {
          const Eigen::Vector2d q = grid.cell_center(i, j) +
                                    grid.resolution() * (rotation * Eigen::Vector2d(offset(si), offset(sj)));
          blocked = scene.column_blocked(q.x(), q.y(), band.z_low_m, band.z_high_m);
          if (!blocked && band.require_level_floor) {
            const std::optional<double> floor = scene.floor_height(q.x(), q.y());
            blocked = !floor || std::abs(*floor) > 1e-9;
          }
        }
      }
      grid.set_probability(i, j, blocked ? p.clamp_max : p.clamp_min);
    }
  }
}

/// A grid covering `area` plus `margin_m` on every side, axis-aligned
/// (origin yaw 0), at `resolution_m`.
/// \throw travkit::Error as OccupancyGrid's constructor does, or for a
///        negative or non-finite margin.
[[nodiscard]] inline mapping::OccupancyGrid grid_covering(const Rect& area, double resolution_m, double margin_m,
                                                          const mapping::LogOddsParams& params = {}) {
  if (!(std::isfinite(margin_m) && margin_m >= 0.0)) {
    travkit::detail::throw_error("grid_covering: margin_m = ", margin_m, " m must be finite and >= 0");
  }
  if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) {
    travkit::detail::throw_error("grid_covering: resolution_m = ", resolution_m, " m must be finite and > 0");
  }
  const double cells_x = std::ceil((area.width() + 2.0 * margin_m) / resolution_m - 1e-9);
  const double cells_y = std::ceil((area.height() + 2.0 * margin_m) / resolution_m - 1e-9);
  // Checked in double first: a huge area must not overflow the int cast.
  if (!(cells_x >= 1.0 && cells_y >= 1.0 && cells_x * cells_y <= double(mapping::kMaxGridCells))) {
    travkit::detail::throw_error("grid_covering: ", cells_x, " x ", cells_y, " cells for a ", area.width(), " x ",
                                 area.height(), " m area must be between 1 and ", mapping::kMaxGridCells);
  }
  const int width = static_cast<int>(cells_x), height = static_cast<int>(cells_y);
  return mapping::OccupancyGrid(width, height, resolution_m,
                                Pose2{area.x_min - margin_m, area.y_min - margin_m, 0.0}, params);
}

/// The map a 2D LiDAR at `height_m` would have of a room: a grid of
/// `resolution_m` over `area` and `wall_m` around it (where the walls
/// stand), filled with the scene's ground truth at that one height and no
/// floor check. What the AMCL tests, bench and soak localise against.
/// \throw travkit::Error as grid_covering() does.
[[nodiscard]] inline mapping::OccupancyGrid lidar_truth_map(const Scene& scene, const Rect& area, double height_m,
                                                            double resolution_m = 0.05, double wall_m = 0.1) {
  mapping::OccupancyGrid grid = grid_covering(area, resolution_m, wall_m);
  Rect with_walls = area;
  with_walls.x_min -= wall_m;
  with_walls.x_max += wall_m;
  with_walls.y_min -= wall_m;
  with_walls.y_max += wall_m;
  GroundTruthBand band;
  band.z_low_m = band.z_high_m = height_m;
  band.require_level_floor = false;
  fill_ground_truth(scene, with_walls, band, grid);
  return grid;
}

}  // namespace travkit::sim
