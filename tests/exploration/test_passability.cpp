#include "travkit/exploration/passability.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "grid_fixtures.hpp"
#include "travkit/exploration/distance_field.hpp"
#include "travkit/mapping/traversable_area.hpp"

using fixtures::grid_from;
using travkit::exploration::CellClass;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::DistanceField;
using travkit::exploration::PassabilityMap;

TEST_CASE("reachable set equals traversable_area on random maps", "[exploration][passability]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  travkit::mapping::TraversableAreaSolver solver;
  PassabilityMap map;
  DistanceField field;
  std::size_t nonzero = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 5 + int(u(rng) * 30), h = 5 + int(u(rng) * 30);
    travkit::mapping::OccupancyGrid grid(w, h, 0.1);
    ClassifiedGrid classes(w, h, 0.1);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double x = u(rng);
        if (x < 0.8) {
          grid.set_probability(i, j, 0.05f);
          classes.set(i, j, CellClass::kOpen);
        } else if (x < 0.88) {
          grid.set_probability(i, j, 0.95f);
          classes.set(i, j, CellClass::kOccupied);
        }
      }
    const int si = int(u(rng) * w), sj = int(u(rng) * h);
    for (const double radius : {0.0, 0.07, 0.15, 0.25}) {
      map.build(classes, radius);
      const auto expected = solver.solve(grid, grid.cell_center(si, sj), radius);
      INFO("trial " << trial << " radius " << radius);
      if (!expected.robot_cell_free) continue;  // a blocked start may escape here, by design
      REQUIRE(field.compute(map, si, sj));
      CHECK(field.reached_cells() == expected.cells);
      nonzero += expected.cells > 1 ? 1 : 0;
    }
  }
  CHECK(nonzero > 60);
}

TEST_CASE("no corner cutting through a diagonal wall", "[exploration][passability]") {
  const ClassifiedGrid g = grid_from({
      "..#",
      ".#.",
      "#..",
  });
  PassabilityMap map;
  map.build(g, 0.0);
  CHECK_FALSE(map.can_move(0, 1, 1, 1));  // (0,1) to (1,2) cuts past (1,1)
  CHECK(map.can_move(0, 2, 1, 0));
  CHECK_FALSE(map.can_move(1, 0, -1, 1));  // wall cells are never entered
  CHECK(map.can_move(1, 0, 1, 1) == false);  // (2,1) fine but (1,1) is the wall
  CHECK(map.can_move(2, 0, 0, 1));
  CHECK_FALSE(map.can_move(2, 2, 1, 0));  // outside the grid
}

TEST_CASE("inflation blocks open cells near obstacles, not near unknown", "[exploration][passability]") {
  const ClassifiedGrid g = grid_from({".....?....", "....#....."});
  PassabilityMap map;
  map.build(g, 0.1);
  CHECK_FALSE(map.passable(3, 0));
  CHECK(map.open(3, 0));
  CHECK_FALSE(map.passable(4, 1));  // above the obstacle
  CHECK(map.passable(6, 1));        // next to unknown only
  CHECK(map.passable(2, 0));
  // A blocked open start may leave the band.
  CHECK(map.can_move(3, 0, -1, 0));
  CHECK_THROWS_WITH(map.build(g, -0.1), Catch::Contains("robot_radius_m"));
  CHECK_THROWS_WITH(map.build(g, std::nan("")), Catch::Contains("robot_radius_m"));
}

TEST_CASE("a radius far beyond the grid blocks every open cell without a huge disc", "[exploration][passability]") {
  // Offsets longer than the grid reach no cell; before the disc was capped a
  // 1e6 m radius meant ~3e14 offsets (and int overflow in their squares).
  const ClassifiedGrid g = grid_from({"..........", "....#.....", ".........."});
  PassabilityMap map;
  map.build(g, 1e6);
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) CHECK_FALSE(map.passable(i, j));
  travkit::mapping::ObstacleInflation inflation;
  std::size_t blocked = 0;
  inflation.apply(
      10, 3, 1e7, [](int i, int j) { return i == 4 && j == 1; }, [&](int, int) { ++blocked; });
  CHECK(blocked == 30);
  CHECK(inflation.disc().size() == std::size_t(19 * 5));
  // The exact-multiple rule: radius 2 cells includes (2, 0) and (0, 2), not (2, 1).
  inflation.apply(
      10, 10, 2.0, [](int, int) { return false; }, [](int, int) {});
  CHECK(inflation.disc().size() == 13);
}
