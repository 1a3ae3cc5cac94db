// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 4: where to explore next on a ROS map_server map. Frontiers are
// the free cells next to unknown space; the goal is the frontier a round
// robot reaches by the shortest drive, and the planner gives the path there.
//
//   tutorial_04_frontiers_on_map_file tests/data/willow-2010-02-18-0.10.yaml [x y]
//
// (x, y) [m] is the robot's position in the map frame; the default lies in
// a corridor of the bundled Willow Garage map.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/goal_selection.hpp"
#include "travkit/exploration/grid_planner.hpp"
#include "travkit/mapping/map_file.hpp"

constexpr double kRobotRadiusM = 0.2;  // obstacles are inflated by this: the goal must fit the robot

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::fprintf(stderr, "usage: %s map.yaml [x y]\n", argv[0]);
    return 2;
  }
  try {
    namespace exploration = travkit::exploration;
    // The map's pixels become free, occupied or unknown cells by the YAML's
    // thresholds, exactly as map_server reads them.
    const travkit::mapping::MapFile map = travkit::mapping::read_map(argv[1]);
    exploration::ClassifiedGrid cells;
    exploration::classify(map.grid, cells);

    // A 3 x 3 median filter removes specks first (a speck of free space in
    // the unknown would be a frontier), then 8-connected frontier cells
    // form regions; regions under 3 cells are dropped as noise.
    exploration::FrontierDetector detector;
    const exploration::FrontierSet& frontiers = detector.detect(cells);

    const Eigen::Vector2d robot_m =
        argc == 4 ? Eigen::Vector2d(std::atof(argv[2]), std::atof(argv[3])) : Eigen::Vector2d(9.0, 30.0);
    exploration::GoalSelector selector;
    const exploration::GoalChoice choice = selector.choose(cells, frontiers, robot_m, kRobotRadiusM);
    std::printf("%d x %d cells: %zu open, %zu occupied; %zu frontier cells in %zu regions\n", cells.width(),
                cells.height(), cells.count(exploration::CellClass::kOpen),
                cells.count(exploration::CellClass::kOccupied), frontiers.frontier_cells, frontiers.regions.size());
    std::printf("goal: %s\n", choice.explanation.c_str());
    if (!choice.goal) return 1;  // the robot is outside or in an obstacle, or nothing is reachable

    // The selector and the planner share one passability map, so the path
    // A* finds is exactly as long as the distance the goal was chosen by.
    const exploration::Goal& goal = *choice.goal;
    const Eigen::Vector2i robot_cell = *cells.world_to_cell(robot_m.x(), robot_m.y());
    exploration::GridPlanner planner;
    const exploration::Plan path = planner.plan(selector.passability(), robot_cell, goal.cell);
    std::printf("path: %zu cells, %.2f m to (%.2f, %.2f)\n", path.cells.size(), path.length_m, goal.position_m.x(),
                goal.position_m.y());
    if (!path.found() || std::abs(path.length_m - goal.path_distance_m) > 1e-6 ||
        cells.at(goal.cell.x(), goal.cell.y()) != exploration::CellClass::kOpen) {
      std::fprintf(stderr, "the goal and its path disagree\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
