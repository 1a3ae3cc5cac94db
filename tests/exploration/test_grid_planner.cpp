#include "travkit/exploration/grid_planner.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <random>

#include "grid_fixtures.hpp"
#include "travkit/exploration/distance_field.hpp"

using fixtures::grid_from;
using travkit::exploration::DistanceField;
using travkit::exploration::GridPlanner;
using travkit::exploration::PassabilityMap;
using travkit::exploration::Plan;
using travkit::exploration::PlanStatus;

TEST_CASE("A* is shortest: its length equals the wavefront's, and every step is allowed", "[exploration][planner]") {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> side(3, 40);
  GridPlanner planner;
  PassabilityMap map;
  DistanceField field;
  std::size_t found = 0, unreachable = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto g = fixtures::random_grid(rng, side(rng), side(rng), 0.8, 0.08);
    map.build(g, trial % 3 == 0 ? 0.1 : 0.0);
    std::uniform_int_distribution<int> ci(0, g.width() - 1), cj(0, g.height() - 1);
    const Eigen::Vector2i start(ci(rng), cj(rng)), goal(ci(rng), cj(rng));
    const Plan plan = planner.plan(map, start, goal);
    if (!field.compute(map, start.x(), start.y())) {
      CHECK(plan.status == PlanStatus::kStartNotOpen);
      continue;
    }
    INFO("trial " << trial);
    if (!map.passable(goal.x(), goal.y()) && start != goal) {
      CHECK(plan.status == PlanStatus::kGoalNotPassable);
      continue;
    }
    if (!field.reachable(goal.x(), goal.y())) {
      CHECK(plan.status == PlanStatus::kUnreachable);
      CHECK(plan.cells.empty());
      ++unreachable;
      continue;
    }
    REQUIRE(plan.found());
    CHECK(plan.length_m == Approx(field.at(goal.x(), goal.y())));
    CHECK(plan.cells.front() == start);
    CHECK(plan.cells.back() == goal);
    double length = 0.0;
    for (std::size_t k = 1; k < plan.cells.size(); ++k) {
      const Eigen::Vector2i d = plan.cells[k] - plan.cells[k - 1];
      REQUIRE(std::abs(d.x()) <= 1);
      REQUIRE(std::abs(d.y()) <= 1);
      CHECK(map.can_move(plan.cells[k - 1].x(), plan.cells[k - 1].y(), d.x(), d.y()));
      length += d.cast<double>().norm() * g.resolution();
    }
    CHECK(length == Approx(plan.length_m));
    ++found;
  }
  CHECK(found > 40);
  CHECK(unreachable > 2);
}

TEST_CASE("clear reasons when there is no path", "[exploration][planner]") {
  const auto g = grid_from({
      "...#..",
      "...#.?",
      "...#..",
  });
  PassabilityMap map;
  map.build(g, 0.0);
  GridPlanner planner;
  CHECK(planner.plan(map, {-1, 0}, {1, 1}).status == PlanStatus::kStartOutside);
  CHECK(planner.plan(map, {3, 0}, {1, 1}).status == PlanStatus::kStartNotOpen);
  CHECK(planner.plan(map, {0, 0}, {9, 1}).status == PlanStatus::kGoalOutside);
  CHECK(planner.plan(map, {0, 0}, {5, 1}).status == PlanStatus::kGoalNotPassable);
  const Plan cut = planner.plan(map, {0, 0}, {4, 1});
  CHECK(cut.status == PlanStatus::kUnreachable);
  CHECK(std::string(travkit::exploration::to_string(cut.status)) == "unreachable");
  const Plan same = planner.plan(map, {1, 1}, {1, 1});
  REQUIRE(same.found());
  CHECK(same.cells.size() == 1);
  CHECK(same.length_m == 0.0);
}
