#pragma once
// The auto-mapping loop of paper 003 Sec. 4.2.2 in travkit's simulator:
// map from simulated 2D LiDAR scans at the true pose, detect frontiers,
// choose the nearest by path, drive the planned path at a fixed speed
// rescanning along it, until no reachable frontier is left in the valid area.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/frontier_cells.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/goal_selection.hpp"
#include "travkit/exploration/grid_planner.hpp"
#include "travkit/exploration/passability.hpp"
#include "travkit/exploration/scan_window.hpp"
#include "travkit/sim/exploration/sim_exploration_config.hpp"
#include "travkit/exploration/valid_area.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::exploration {

enum class ExplorationEnd : std::uint8_t {
  kNoFrontierLeft,       ///< no frontier region inside the valid area
  kNoReachableFrontier,  ///< regions left, none reachable or all blacklisted (the paper's "no goal point")
  kRobotStuck,           ///< the robot's cell is not free any more
  kGoalLimit,            ///< max_goals reached: a bug or a bad configuration, never a normal end
};

[[nodiscard]] inline const char* to_string(ExplorationEnd e) noexcept {
  switch (e) {
    case ExplorationEnd::kNoFrontierLeft: return "no frontier left";
    case ExplorationEnd::kNoReachableFrontier: return "no reachable frontier left";
    case ExplorationEnd::kRobotStuck: return "robot stuck";
    case ExplorationEnd::kGoalLimit: return "goal limit";
  }
  return "?";
}

struct SimExplorationResult {
  mapping::OccupancyGrid map;                 ///< the final log-odds map
  ClassifiedGrid classified;                  ///< map classified by its own thresholds
  std::vector<Eigen::Vector2d> trajectory_m;  ///< [m] robot positions at each scan, start first
  std::vector<Eigen::Vector2d> goals_m;       ///< [m] every goal chosen, in order
  std::vector<std::string> explanations;      ///< one line per goal choice
  ExplorationEnd end = ExplorationEnd::kGoalLimit;
  double path_m = 0.0;                        ///< [m] distance driven
  double time_s = 0.0;                        ///< [s] simulated: path / speed + dwell per goal reached
  std::size_t scans = 0;
  std::size_t replans = 0;                    ///< paths cut short by a newly seen obstacle
  std::size_t blacklisted = 0;
  [[nodiscard]] bool ended_by_itself() const noexcept {
    return end == ExplorationEnd::kNoFrontierLeft || end == ExplorationEnd::kNoReachableFrontier;
  }
};

/// What on_goal sees each time a goal has been chosen (or the loop ends).
struct ExplorationSnapshot {
  const mapping::OccupancyGrid& map;
  const FrontierDetector& detector;
  const GoalChoice& choice;
  const std::vector<Eigen::Vector2d>& trajectory_m;
};

/// Runs the loop from `start` until it ends by itself (or hits max_goals).
/// `bounds` is the scene's extent [m] (the map is that grown by the margin).
/// `on_goal(const ExplorationSnapshot&)` is called after every goal choice,
/// the last one included, e.g. to write a picture per step.
/// \throw travkit::Error when params are invalid or the map would exceed
///        mapping::kMaxGridCells.
template <class OnGoal>
SimExplorationResult explore_scene(const sim::Scene& scene, const sim::Rect& bounds, const Pose2& start,
                                   const ValidArea& area, const SimExplorationParams& params, std::uint64_t seed,
                                   OnGoal&& on_goal) {
  params.validate();
  const double res = params.resolution_m;
  const double width_cells = std::ceil((bounds.width() + 2.0 * params.map_margin_m) / res);
  const double height_cells = std::ceil((bounds.height() + 2.0 * params.map_margin_m) / res);
  // Checked in double: converting a larger (or NaN) count to int is undefined.
  if (!(width_cells >= 1.0 && height_cells >= 1.0 && width_cells * height_cells <= double(mapping::kMaxGridCells))) {
    travkit::detail::throw_error("explore_scene: the map of ", width_cells, " x ", height_cells,
                                 " cells (bounds grown by map_margin_m at resolution_m) must have 1 to ",
                                 mapping::kMaxGridCells, " cells");
  }
  const int width = static_cast<int>(width_cells), height = static_cast<int>(height_cells);
  SimExplorationResult out{
      mapping::OccupancyGrid(width, height, res,
                             Pose2{bounds.x_min - params.map_margin_m, bounds.y_min - params.map_margin_m, 0.0}),
      {}, {}, {}, {}, ExplorationEnd::kGoalLimit, 0.0, 0.0, 0, 0, 0};
  mapping::OccupancyGrid& map = out.map;
  const ClassificationParams thresholds = grid_thresholds(map);
  classify(map, out.classified);
  FrontierDetector detector(params.frontiers);
  detector.set_valid_area(area);
  detector.detect(out.classified);
  sim::NoiseSource noise(params.noise, seed);
  LaserScan scan;
  Pose2 robot = start;

  const auto scan_here = [&] {
    sim::simulate_scan(scene, robot, params.lidar, &noise, scan);
    mapping::insert_scan(map, scan, robot, params.insertion);
    const CellWindow window = scan_window(map, scan, robot, params.insertion);
    classify_window(map, thresholds, window, out.classified);
    detector.update(out.classified, window);
    out.trajectory_m.emplace_back(robot.x, robot.y);
    ++out.scans;
  };
  // Still a frontier cell of the filtered map, i.e. its unknown is not seen yet.
  const auto still_frontier = [&](const Eigen::Vector2i& c) { return is_frontier_cell(detector.filtered(), c.x(), c.y()); };

  GoalSelector selector;
  GridPlanner planner;
  PassabilityMap current;
  Blacklist blacklist;
  blacklist.radius_m = params.blacklist_radius_m;
  scan_here();
  for (int goal_count = 0;; ++goal_count) {
    const GoalChoice choice =
        selector.choose(out.classified, detector.frontiers(), {robot.x, robot.y}, params.robot_radius_m, blacklist);
    out.explanations.push_back(choice.explanation);
    on_goal(ExplorationSnapshot{map, detector, choice, out.trajectory_m});
    if (choice.status == GoalStatus::kNoFrontier) { out.end = ExplorationEnd::kNoFrontierLeft; break; }
    if (choice.status == GoalStatus::kNoneReachable) { out.end = ExplorationEnd::kNoReachableFrontier; break; }
    if (!choice.goal) { out.end = ExplorationEnd::kRobotStuck; break; }
    if (goal_count >= params.max_goals) break;
    const Goal& goal = *choice.goal;
    out.goals_m.push_back(goal.position_m);
    const std::optional<Eigen::Vector2i> robot_cell = out.classified.world_to_cell(robot.x, robot.y);
    const Plan plan = planner.plan(selector.passability(), *robot_cell, goal.cell);
    if (!plan.found()) {  // cannot happen while planner and distance field agree; never loop on it
      blacklist.add(goal.position_m);
      ++out.blacklisted;
      continue;
    }
    // Drive the path cell centre by cell centre, scanning every scan_spacing_m.
    bool cut_short = false;
    double since_scan = 0.0;
    Eigen::Vector2d at(robot.x, robot.y);
    for (std::size_t k = 1; k < plan.cells.size() && !cut_short; ++k) {
      const Eigen::Vector2d to = out.classified.cell_center(plan.cells[k].x(), plan.cells[k].y());
      const double length = (to - at).norm();
      if (length <= 0.0) continue;
      const Eigen::Vector2d from = at;
      robot.yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
      for (double done = 0.0; done < length && !cut_short;) {
        const double step = std::min(params.scan_spacing_m - since_scan, length - done);
        done += step;
        since_scan += step;
        out.path_m += step;
        at = from + (to - from) * (done / length);
        robot.x = at.x();
        robot.y = at.y();
        if (since_scan < params.scan_spacing_m - 1e-9) continue;
        since_scan = 0.0;
        scan_here();
        // Re-choose once the goal's unknown has been seen, or when the rest
        // of the path runs into an obstacle seen on the way. Only a change
        // counts: a path that escapes the inflated band from a blocked start
        // crosses blocked cells by design, and cutting it short at every scan
        // would spend a goal per scan_spacing_m until the band is left.
        if (!still_frontier(goal.cell)) { cut_short = true; break; }
        current.build(out.classified, params.robot_radius_m);
        const PassabilityMap& planned = selector.passability();
        for (std::size_t m = k; m < plan.cells.size(); ++m) {
          const int ci = plan.cells[m].x(), cj = plan.cells[m].y();
          if (!current.open(ci, cj) || (planned.passable(ci, cj) && !current.passable(ci, cj))) {
            cut_short = true;
            ++out.replans;
            break;
          }
        }
      }
    }
    if (cut_short) continue;
    if (since_scan > 0.0) scan_here();
    out.time_s += params.dwell_s;
    // Reached, and its unknown still not seen (behind glass, under furniture,
    // too far for the rays that reach it): never again.
    if (still_frontier(goal.cell)) {
      blacklist.add(goal.position_m);
      ++out.blacklisted;
    }
  }
  out.time_s += out.path_m / params.speed_mps;
  return out;
}

/// explore_scene without a callback.
inline SimExplorationResult explore_scene(const sim::Scene& scene, const sim::Rect& bounds, const Pose2& start,
                                          const ValidArea& area, const SimExplorationParams& params,
                                          std::uint64_t seed) {
  return explore_scene(scene, bounds, start, area, params, seed, [](const ExplorationSnapshot&) {});
}

}  // namespace travkit::exploration
