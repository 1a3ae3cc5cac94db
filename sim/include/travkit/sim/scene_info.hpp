#pragma once
// What an experiment needs to know about a ready scene, and the ground-truth
// free floor area maps are scored against.
#include <cmath>
#include <optional>
#include <string>

#include "travkit/core/pose.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// A scene with what an experiment needs to know about it.
struct SceneWithInfo {
  Scene scene;
  std::string name;
  Rect area;           ///< the floor inside the walls, where maps are scored [m]
  Pose2 robot_start;   ///< a free pose on the floor, facing the objects of interest
  std::string description;
};

/// Ground-truth free floor area [m^2] of `area`, sampled at the centres of
/// square cells of side `cell` [m]: a cell is free when no solid meets the
/// column [z_low, z_high] above it and, if `require_level_floor`, the floor
/// under it is at z = 0 (no stairwell). A 2D LiDAR's idea of free space is
/// z_low = z_high = its height with require_level_floor = false; a robot of
/// height h_r with ground clearance c needs [c, h_r].
[[nodiscard]] inline double free_floor_area(const Scene& scene, const Rect& area, double z_low, double z_high,
                                            double cell = 0.05, bool require_level_floor = true) {
  const auto nx = static_cast<long>(std::floor(area.width() / cell + 0.5));
  const auto ny = static_cast<long>(std::floor(area.height() / cell + 0.5));
  long free_cells = 0;
  for (long i = 0; i < nx; ++i) {
    for (long j = 0; j < ny; ++j) {
      const double x = area.x_min + (static_cast<double>(i) + 0.5) * cell;
      const double y = area.y_min + (static_cast<double>(j) + 0.5) * cell;
      if (require_level_floor) {
        const std::optional<double> floor = scene.floor_height(x, y);
        if (!floor || std::abs(*floor) > 1e-9) continue;
      }
      if (!scene.column_blocked(x, y, z_low, z_high)) ++free_cells;
    }
  }
  return static_cast<double>(free_cells) * cell * cell;
}

}  // namespace travkit::sim
