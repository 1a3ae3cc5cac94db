#include "travkit/exploration/distance_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "grid_fixtures.hpp"

using fixtures::grid_from;
using travkit::exploration::DistanceField;
using travkit::exploration::PassabilityMap;

TEST_CASE("open map: octile distances", "[exploration][distance_field]") {
  const auto g = grid_from(std::vector<std::string>(12, std::string(15, '.')), 0.5);
  PassabilityMap map;
  map.build(g, 0.0);
  DistanceField field;
  REQUIRE(field.compute(map, 2, 3));
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 15; ++i) {
      const double dx = std::abs(i - 2), dy = std::abs(j - 3);
      CHECK(field.at(i, j) == Approx(0.5 * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy))));
    }
  CHECK(field.reached_cells() == 180);
}

TEST_CASE("a wall makes the way round longer; closed rooms are unreachable", "[exploration][distance_field]") {
  const auto g = grid_from({
      ".....#..#.",
      ".....#...#",
      ".....#....",
      "..........",
  });
  PassabilityMap map;
  map.build(g, 0.0);
  DistanceField field;
  REQUIRE(field.compute(map, 4, 3));  // row k = 0 is j = 3
  // (6, 3) is 2 cells away in a straight line, but the wall forces the way down and round.
  CHECK(field.reachable(6, 3));
  CHECK(field.at(6, 3) > 0.2 + 1e-9);
  // Down 3, across 2, up 3: the corners of the wall forbid diagonals.
  CHECK(field.at(6, 3) == Approx(0.8));
  CHECK_FALSE(field.reachable(9, 3));  // a pocket closed only by a diagonal wall
  CHECK_FALSE(field.reachable(5, 2));  // a wall cell
}

TEST_CASE("a start outside or not open reaches nothing", "[exploration][distance_field]") {
  const auto g = grid_from({"..#?"});
  PassabilityMap map;
  map.build(g, 0.0);
  DistanceField field;
  CHECK_FALSE(field.compute(map, -1, 0));
  CHECK_FALSE(field.compute(map, 2, 0));
  CHECK_FALSE(field.compute(map, 3, 0));
  CHECK(field.reached_cells() == 0);
  CHECK_FALSE(field.reachable(0, 0));
  REQUIRE(field.compute(map, 0, 0));
  CHECK(field.reached_cells() == 2);
}
