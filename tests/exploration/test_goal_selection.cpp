#include "travkit/exploration/goal_selection.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "grid_fixtures.hpp"
#include "travkit/exploration/frontier_detector.hpp"

using fixtures::grid_from;
using travkit::exploration::Blacklist;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::FrontierDetector;
using travkit::exploration::FrontierParams;
using travkit::exploration::FrontierSet;
using travkit::exploration::GoalChoice;
using travkit::exploration::GoalSelector;
using travkit::exploration::GoalStatus;

namespace {

FrontierSet frontiers_of(const ClassifiedGrid& g) {
  FrontierParams p;
  p.median_size = 1;
  p.region_size.min_region_cells = 1;
  return FrontierDetector(p).detect(g);
}

// The robot stands at cell (5, 4), just left of a wall (column 6) with a
// gap at the bottom. The frontier right behind the wall is nearer in a
// straight line (0.2 m) than the one along the left edge (0.4 m), but the
// way round the wall makes it the farther drive.
const ClassifiedGrid kWall = grid_from({
    "?.....#.????",
    "?.....#.????",
    "?.....#.????",
    "?.....#.????",
    "?.....#.????",
    "?.....#.....",
    "?...........",
});

}  // namespace

TEST_CASE("nearest by path, not by straight line", "[exploration][goal_selection]") {
  const FrontierSet f = frontiers_of(kWall);
  REQUIRE(f.regions.size() == 2);
  GoalSelector selector;
  const Eigen::Vector2d robot = kWall.cell_center(5, 4);
  const GoalChoice c = selector.choose(kWall, f, robot, 0.0);
  REQUIRE(c.status == GoalStatus::kChosen);
  REQUIRE(c.goal);
  CHECK(c.goal->cell.x() == 1);  // the left region
  CHECK(c.goal->cell.y() == 3);  // its cell nearest the centroid
  CHECK(c.goal->path_distance_m == Approx(0.3 + 0.1 * std::sqrt(2.0)));
  CHECK(c.goal->region_cells == 7);
  const Eigen::Vector2d behind_wall = kWall.cell_center(7, 4);
  CHECK((behind_wall - robot).norm() < c.goal->straight_distance_m);
  CHECK(selector.distances().at(7, 4) > c.goal->path_distance_m);
  CHECK_THAT(c.explanation, Catch::Contains("path 0.441") && Catch::Contains("7 cells"));
}

TEST_CASE("unreachable frontiers are never chosen; done when none is left", "[exploration][goal_selection]") {
  // The only frontier is in a closed room.
  const ClassifiedGrid g = grid_from({
      "#######",
      "#.#..?#",
      "#.#####",
      "#.....#",
      "#######",
  });
  GoalSelector selector;
  const GoalChoice c = selector.choose(g, frontiers_of(g), g.cell_center(1, 1), 0.0);
  CHECK(c.status == GoalStatus::kNoneReachable);
  CHECK(c.done());
  CHECK_FALSE(c.goal);
  CHECK(c.unreachable == 1);
  // Inflation alone can make a region unreachable: a corridor 1 cell wide.
  const ClassifiedGrid corridor = grid_from({
      "#########",
      "......#.?",
      "#########",
  });
  CHECK(selector.choose(corridor, frontiers_of(corridor), corridor.cell_center(0, 1), 0.0).status == GoalStatus::kNoneReachable);
  const ClassifiedGrid open = grid_from({"....", "...."});
  const GoalChoice none = selector.choose(open, frontiers_of(open), open.cell_center(0, 0), 0.0);
  CHECK(none.status == GoalStatus::kNoFrontier);
  CHECK(none.done());
}

TEST_CASE("blacklisted goals are skipped", "[exploration][goal_selection]") {
  const FrontierSet f = frontiers_of(kWall);
  GoalSelector selector;
  const Eigen::Vector2d robot = kWall.cell_center(5, 4);
  const GoalChoice first = selector.choose(kWall, f, robot, 0.0);
  REQUIRE(first.goal);
  Blacklist blacklist;
  blacklist.radius_m = 0.25;
  blacklist.add(first.goal->position_m);
  const GoalChoice second = selector.choose(kWall, f, robot, 0.0, blacklist);
  REQUIRE(second.goal);
  CHECK((second.goal->position_m - first.goal->position_m).norm() > 0.25);
  blacklist.radius_m = 100.0;
  const GoalChoice none = selector.choose(kWall, f, robot, 0.0, blacklist);
  CHECK(none.status == GoalStatus::kNoneReachable);
  CHECK(none.blacklisted == f.regions.size());
  blacklist.radius_m = -1.0;
  CHECK_THROWS_WITH(selector.choose(kWall, f, robot, 0.0, blacklist), Catch::Contains("radius_m"));
}

TEST_CASE("robot outside the grid, in an obstacle, or on an empty map", "[exploration][goal_selection]") {
  const FrontierSet f = frontiers_of(kWall);
  GoalSelector selector;
  CHECK(selector.choose(kWall, f, {-5.0, 0.0}, 0.0).status == GoalStatus::kRobotOutside);
  CHECK(selector.choose(kWall, f, {std::nan(""), 0.0}, 0.0).status == GoalStatus::kRobotOutside);
  CHECK(selector.choose(kWall, f, kWall.cell_center(6, 3), 0.0).status == GoalStatus::kRobotNotFree);
  CHECK(selector.choose(kWall, f, kWall.cell_center(0, 6), 0.0).status == GoalStatus::kRobotNotFree);
  CHECK(selector.choose(ClassifiedGrid{}, FrontierSet{}, {0.0, 0.0}, 0.0).status == GoalStatus::kRobotOutside);
  CHECK_THROWS_WITH(selector.choose(kWall, f, {0.0, 0.0}, -1.0), Catch::Contains("robot_radius_m"));
}
