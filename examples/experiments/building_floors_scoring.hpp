#pragma once
// Scores of the building run (building_floors.hpp) against the simulated
// building's truth: which level each floor id is, each floor's map by Table
// IV's measures against that level's truth, walls of other levels in a
// floor's map, and every true change of floor against the links.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "experiments/table4.hpp"
#include "travkit/floors/floor_estimate.hpp"
#include "travkit/mapping/floor_map_set.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/traversable_area.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_plan.hpp"
#include "travkit/sim/building_route.hpp"
#include "travkit/sim/ground_truth_grid.hpp"

namespace travkit::experiments {

/// How maps are scored.
struct BuildingScoreOptions {
  /// The truth: what the 2D LiDAR's plane meets, 0.25 m up, no floor check
  /// (the scanner cannot see the stairwell's holes, so a map is not judged
  /// on them; with require_level_floor lane B and the lower landing would
  /// count as wrongly traversable on every floor above level 0).
  sim::GroundTruthBand truth_band{0.25, 0.25, false, 3};
  /// Table IV's radii: robot_radius_m (0: the free area, as the paper) and
  /// region_radius_m (0.2 m: the robot whose reachable region is checked).
  Table4Options table4;
  /// [cells] a map's occupied cell is this floor's wall when the truth has
  /// one within this many cells (range noise and the cell grid).
  int wall_tolerance_cells = 2;
};

/// One floor id's map against its level's truth.
struct FloorScore {
  int floor_id = 0;
  int level = -1;              ///< the true level (levels_of_floors), -1 when none fits
  double height_m = 0.0;       ///< [m] FloorMapSet's height of the floor
  double true_height_m = 0.0;  ///< [m] the level's height above the start level
  Table4Map table4;            ///< Table IV's measures against the level's truth (sensor "2d")
  /// [m^2] occupied cells of the map with no wall of its level within
  /// wall_tolerance_cells, where another level's truth has a wall.
  double other_floor_walls_m2 = 0.0;
};

/// A true change of floor, the estimator's report of it and the link that holds it.
struct TransitionCheck {
  sim::RouteTransition truth;
  /// Index in BuildingFloorsRun::reported: the report between the floor ids
  /// of the same two levels whose time span meets [t_start_s - 10 s,
  /// t_end_s + 60 s] of the truth; none when the change was missed.
  std::optional<std::size_t> report;
  bool kind_ok = false;  ///< the report says stairs or elevator as the truth does
  /// [m] the trip placed as FloorMapSet places it (the pose at the report's
  /// t_departure_s and t_arrival_s) against truth.from_xy and truth.to_xy.
  double trip_from_error_m = std::numeric_limits<double>::infinity();
  double trip_to_error_m = std::numeric_limits<double>::infinity();
  /// Index in FloorMapSet::links(): of the truth's kind between the floor ids
  /// of its levels, the one whose ends (means over its trips) lie nearest
  /// the true places (the larger of the two errors smallest).
  std::optional<std::size_t> link;
  double link_from_error_m = std::numeric_limits<double>::infinity();  ///< [m] its end on from_level to truth.from_xy
  double link_to_error_m = std::numeric_limits<double>::infinity();    ///< [m] its end on to_level to truth.to_xy
};

/// The level of each floor id: the one whose height above `start_level`
/// is nearest the floor's height, -1 when none lies within half a storey.
[[nodiscard]] inline std::map<int, int> levels_of_floors(const mapping::FloorMapSet& maps, const sim::Building& building,
                                                         int start_level) {
  std::map<int, int> levels;
  const std::vector<double> h = building.level_heights_m();
  const double base = h.at(static_cast<std::size_t>(start_level));
  for (const auto& [id, floor] : maps.floors()) {
    int best = -1;
    double best_error = 0.5 * building.spec.storey_m;
    for (std::size_t k = 0; k < h.size(); ++k) {
      const double error = std::abs(floor.height_m - (h[k] - base));
      if (error < best_error) {
        best_error = error;
        best = static_cast<int>(k);
      }
    }
    levels[id] = best;
  }
  return levels;
}

/// Each level's truth in the geometry of `like`, level 0 first.
[[nodiscard]] inline std::vector<mapping::OccupancyGrid> building_truths(const sim::Building& building,
                                                                         const mapping::OccupancyGrid& like,
                                                                         const sim::GroundTruthBand& band) {
  std::vector<mapping::OccupancyGrid> truths;
  for (std::size_t k = 0; k < building.floors.size(); ++k) {
    mapping::OccupancyGrid t(like.width(), like.height(), like.resolution(), like.origin(), like.params());
    sim::fill_floor_truth(building, static_cast<int>(k), band, t);
    truths.push_back(std::move(t));
  }
  return truths;
}

/// [m^2] of `map`'s occupied cells that no wall of `truths[level]` explains
/// (none within `tolerance_cells`) and that are a wall in another level's truth.
[[nodiscard]] inline double other_floor_walls_m2(const mapping::OccupancyGrid& map,
                                                 const std::vector<mapping::OccupancyGrid>& truths, int level,
                                                 int tolerance_cells) {
  const mapping::OccupancyGrid& own = truths.at(static_cast<std::size_t>(level));
  std::size_t cells = 0;
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      if (map.state(i, j) != mapping::CellState::kOccupied) continue;
      bool explained = false;
      for (int dj = -tolerance_cells; dj <= tolerance_cells && !explained; ++dj) {
        for (int di = -tolerance_cells; di <= tolerance_cells && !explained; ++di) {
          explained = own.contains(i + di, j + dj) && own.state(i + di, j + dj) == mapping::CellState::kOccupied;
        }
      }
      if (explained) continue;
      for (std::size_t k = 0; k < truths.size(); ++k) {
        if (static_cast<int>(k) != level && truths[k].state(i, j) == mapping::CellState::kOccupied) {
          ++cells;
          break;
        }
      }
    }
  }
  return double(cells) * map.resolution() * map.resolution();
}

/// `map` scored as the map of `level`: Table IV's measures from the hub
/// (BuildingPlan::hub) and the walls of other levels in it.
[[nodiscard]] inline FloorScore score_floor_map(const mapping::OccupancyGrid& map,
                                                const std::vector<mapping::OccupancyGrid>& truths, int level,
                                                const BuildingScoreOptions& options,
                                                mapping::TraversableAreaSolver& solver) {
  return {0, level, 0.0, 0.0,
          score_table4_map("2d", std::nullopt, map, truths.at(static_cast<std::size_t>(level)),
                           sim::BuildingPlan::hub(), options.table4, solver),
          other_floor_walls_m2(map, truths, level, options.wall_tolerance_cells)};
}

/// Every floor of `maps` scored against the truth of its level (floors
/// with no level are left out), in floor id order.
[[nodiscard]] inline std::vector<FloorScore> score_floors(const mapping::FloorMapSet& maps, const sim::Building& building,
                                                          int start_level, const BuildingScoreOptions& options = {}) {
  std::vector<FloorScore> scores;
  if (maps.floors().empty()) return scores;
  const std::vector<mapping::OccupancyGrid> truths =
      building_truths(building, maps.floors().begin()->second.grid, options.truth_band);
  const std::map<int, int> levels = levels_of_floors(maps, building, start_level);
  const std::vector<double> h = building.level_heights_m();
  mapping::TraversableAreaSolver solver;
  for (const auto& [id, floor] : maps.floors()) {
    const int level = levels.at(id);
    if (level < 0) continue;
    FloorScore s = score_floor_map(floor.grid, truths, level, options, solver);
    s.floor_id = id;
    s.height_m = floor.height_m;
    s.true_height_m = h[static_cast<std::size_t>(level)] - h[static_cast<std::size_t>(start_level)];
    scores.push_back(std::move(s));
  }
  return scores;
}

/// Each true change of floor of `route` with the estimator's report of it
/// (`reported`, as BuildingFloorsRun::reported) and the link that holds it.
[[nodiscard]] inline std::vector<TransitionCheck> check_transitions(const mapping::FloorMapSet& maps,
                                                                    const std::vector<floors::FloorTransition>& reported,
                                                                    const sim::BuildingRoute& route,
                                                                    const std::map<int, int>& levels) {
  std::vector<TransitionCheck> checks;
  const auto level_of = [&](int id) {
    const auto it = levels.find(id);
    return it == levels.end() ? -1 : it->second;
  };
  const auto error = [](const Pose2& p, const Eigen::Vector2d& q) { return std::hypot(p.x - q.x(), p.y - q.y()); };
  for (const sim::RouteTransition& t : route.transitions) {
    TransitionCheck c;
    c.truth = t;
    const floors::TransitionKind kind =
        t.kind == sim::MoveKind::kElevator ? floors::TransitionKind::kElevator : floors::TransitionKind::kStairs;
    for (std::size_t k = 0; k < reported.size() && !c.report; ++k) {
      const floors::FloorTransition& e = reported[k];
      if (level_of(e.from_floor) != t.from_level || level_of(e.to_floor) != t.to_level) continue;
      if (e.t_end_s < t.t_start_s - 10.0 || e.t_start_s > t.t_end_s + 60.0) continue;
      c.report = k;
      c.kind_ok = e.kind == kind;
      c.trip_from_error_m = error(route.pose_at(e.t_departure_s.value_or(e.t_start_s)), t.from_xy);
      c.trip_to_error_m = error(route.pose_at(e.t_arrival_s.value_or(e.t_end_s)), t.to_xy);
    }
    for (std::size_t k = 0; k < maps.links().size(); ++k) {
      const mapping::FloorLink& l = maps.links()[k];
      if (l.kind != kind) continue;
      const int a = level_of(l.floor_a), b = level_of(l.floor_b);
      const bool forward = a == t.from_level && b == t.to_level, backward = a == t.to_level && b == t.from_level;
      if (!forward && !backward) continue;
      const double e_from = error(forward ? l.pose_a : l.pose_b, t.from_xy);
      const double e_to = error(forward ? l.pose_b : l.pose_a, t.to_xy);
      if (!c.link || std::max(e_from, e_to) < std::max(c.link_from_error_m, c.link_to_error_m)) {
        c.link = k;
        c.link_from_error_m = e_from;
        c.link_to_error_m = e_to;
      }
    }
    checks.push_back(c);
  }
  return checks;
}

}  // namespace travkit::experiments
