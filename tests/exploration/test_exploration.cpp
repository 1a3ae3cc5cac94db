#include "travkit/exploration/exploration.hpp"

#include <catch2/catch.hpp>

#include "travkit/mapping/occupancy_grid.hpp"

namespace ex = travkit::exploration;

TEST_CASE("the umbrella header gives the whole pipeline", "[exploration]") {
  // A 3 m x 2 m map, the left half seen free: one frontier along x = 1.5 m.
  travkit::mapping::OccupancyGrid grid(30, 20, 0.1);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 15; ++i) grid.set_probability(i, j, 0.05f);
  ex::ClassifiedGrid raw;
  ex::classify(grid, raw);
  ex::FrontierDetector detector;
  const ex::FrontierSet& f = detector.detect(raw);
  REQUIRE(f.regions.size() == 1);
  CHECK(f.regions[0].cell_count == 20);
  ex::GoalSelector selector;
  const ex::GoalChoice choice = selector.choose(raw, f, {0.5, 1.0}, 0.15);
  REQUIRE(choice.goal);
  CHECK(choice.goal->cell.x() == 14);
  ex::GridPlanner planner;
  const ex::Plan plan = planner.plan(selector.passability(), {5, 10}, choice.goal->cell);
  REQUIRE(plan.found());
  CHECK(plan.length_m == Approx(choice.goal->path_distance_m));
}
