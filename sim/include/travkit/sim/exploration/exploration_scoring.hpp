#pragma once
// Scores an explored map against the simulator's ground truth: coverage of
// the reachable free area inside the valid area, and the position errors of
// named obstacles (paper 003 Table 1).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "travkit/exploration/classified_grid.hpp"
#include "travkit/exploration/distance_field.hpp"
#include "travkit/exploration/passability.hpp"
#include "travkit/exploration/valid_area.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::exploration {

/// The scene as a map of `like`'s geometry, seen at one height: a cell is
/// occupied when a solid meets the vertical segment [z_low, z_high] [m] at
/// its centre, open otherwise, unknown outside `area` (so nothing outside
/// it is reachable). A 2D LiDAR's view is z_low = z_high = its height.
[[nodiscard]] inline ClassifiedGrid ground_truth_map(const sim::Scene& scene, const ClassifiedGrid& like,
                                                     const ValidArea& area, double z_low, double z_high) {
  ClassifiedGrid truth(like.width(), like.height(), like.resolution(), like.origin());
  for (int j = 0; j < truth.height(); ++j) {
    for (int i = 0; i < truth.width(); ++i) {
      const Eigen::Vector2d c = truth.cell_center(i, j);
      if (!area.contains(c)) continue;
      truth.set(i, j, scene.column_blocked(c.x(), c.y(), z_low, z_high) ? CellClass::kOccupied : CellClass::kOpen);
    }
  }
  return truth;
}

struct Coverage {
  std::size_t reachable_cells = 0;  ///< ground-truth cells the robot can reach (inflated, inside the area)
  std::size_t covered_cells = 0;    ///< of those, the cells the map knows as open
  double reachable_m2 = 0.0;        ///< [m^2]
  [[nodiscard]] double fraction() const noexcept {
    return reachable_cells == 0 ? 0.0 : double(covered_cells) / double(reachable_cells);
  }
};

/// Coverage of `map` (classified, same geometry as `truth`): the share of
/// the ground truth's reachable free cells, with the robot's radius and the
/// planner's moves, from `start_m`, that the map holds as open.
[[nodiscard]] inline Coverage coverage(const ClassifiedGrid& map, const ClassifiedGrid& truth,
                                       const Eigen::Vector2d& start_m, double robot_radius_m) {
  Coverage result;
  PassabilityMap passable;
  passable.build(truth, robot_radius_m);
  DistanceField field;
  const std::optional<Eigen::Vector2i> start = truth.world_to_cell(start_m.x(), start_m.y());
  if (!start || !map.same_geometry(truth) || !field.compute(passable, start->x(), start->y())) return result;
  for (int j = 0; j < truth.height(); ++j) {
    for (int i = 0; i < truth.width(); ++i) {
      if (!field.reachable(i, j)) continue;
      ++result.reachable_cells;
      if (map.at(i, j) == CellClass::kOpen) ++result.covered_cells;
    }
  }
  result.reachable_m2 = double(result.reachable_cells) * truth.resolution() * truth.resolution();
  return result;
}

struct ObstacleError {
  std::string name;
  Eigen::Vector2d true_center_m{0, 0};    ///< [m] centre of the objects' xy bounding box
  Eigen::Vector2d mapped_center_m{0, 0};  ///< [m] centre of the bounding box of the occupied cells found for it
  std::size_t cells = 0;                  ///< occupied cells found
  double error_m = 0.0;                   ///< [m] distance between the two centres
};

/// Paper 003 Table 1 measures where an obstacle ended up in the map by
/// placing its true-size rectangle over it: here the centre of the bounding
/// box of the map's occupied cells (cell extents) inside the xy bounding box
/// of every scene object named `name_prefix`* grown by `margin_m`, against
/// that box's centre. A box, not a centroid, because a 2D LiDAR sees a rack
/// as two poles that may get unequal numbers of cells. nullopt when no
/// object has the name or no cell is occupied.
[[nodiscard]] inline std::optional<ObstacleError> obstacle_error(const sim::Scene& scene, const ClassifiedGrid& map,
                                                                 const std::string& name_prefix,
                                                                 double margin_m = 0.15) {
  Eigen::AlignedBox2d box;
  for (const std::uint32_t id : scene.find_prefix(name_prefix)) {
    if (const auto b = scene.aabb(id)) {
      box.extend(Eigen::Vector2d(b->min().head<2>()));
      box.extend(Eigen::Vector2d(b->max().head<2>()));
    }
  }
  if (box.isEmpty()) return std::nullopt;
  ObstacleError e;
  e.name = name_prefix;
  e.true_center_m = box.center();
  const Eigen::AlignedBox2d search(box.min().array() - margin_m, box.max().array() + margin_m);
  Eigen::AlignedBox2d found;
  const double half = 0.5 * map.resolution();
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      if (map.at(i, j) != CellClass::kOccupied) continue;
      const Eigen::Vector2d c = map.cell_center(i, j);
      if (!search.contains(c)) continue;
      found.extend(Eigen::Vector2d(c.array() - half));
      found.extend(Eigen::Vector2d(c.array() + half));
      ++e.cells;
    }
  }
  if (e.cells == 0) return std::nullopt;
  e.mapped_center_m = found.center();
  e.error_m = (e.mapped_center_m - e.true_center_m).norm();
  return e;
}

}  // namespace travkit::exploration
