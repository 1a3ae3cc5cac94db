#include "travkit/sim/exploration/exploration_scoring.hpp"

#include <catch2/catch.hpp>

#include "travkit/sim/furniture.hpp"

using travkit::exploration::CellClass;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::ValidArea;

namespace {

// A 4 m x 2 m room with one 0.4 m box at (1.0, 1.0), 0.5 m high.
travkit::sim::Scene room() {
  travkit::sim::Scene s;
  travkit::sim::add_walls(s, "wall", {0.0, 4.0, 0.0, 2.0}, 2.0);
  travkit::sim::add_block(s, "box", {1.0, 1.0}, {0.4, 0.4, 0.5});
  return s;
}

}  // namespace

TEST_CASE("ground truth, coverage and obstacle error on a small room", "[exploration][scoring]") {
  const travkit::sim::Scene scene = room();
  const ClassifiedGrid like(40, 20, 0.1);
  const ValidArea area = ValidArea::rectangle(0.0, 4.0, 0.0, 2.0);
  const ClassifiedGrid truth = travkit::exploration::ground_truth_map(scene, like, area, 0.25, 0.25);
  CHECK(truth.count(CellClass::kOccupied) == 16);  // the box: 4 x 4 cells
  CHECK(truth.count(CellClass::kOpen) == 800 - 16);
  // A map that knows the left half only covers about half.
  ClassifiedGrid map = truth;
  for (int j = 0; j < 20; ++j)
    for (int i = 20; i < 40; ++i) map.set(i, j, CellClass::kUnknown);
  const auto half = travkit::exploration::coverage(map, truth, {3.0, 1.0}, 0.0);
  CHECK(half.reachable_cells == 784);
  CHECK(half.covered_cells == 400 - 16);
  CHECK(half.fraction() == Approx(384.0 / 784.0));
  CHECK(half.reachable_m2 == Approx(7.84));
  CHECK(travkit::exploration::coverage(truth, truth, {3.0, 1.0}, 0.0).fraction() == 1.0);
  // With a radius, cells near the walls and the box are not reachable.
  CHECK(travkit::exploration::coverage(truth, truth, {3.0, 1.0}, 0.2).reachable_cells < 784);
  CHECK(travkit::exploration::coverage(truth, truth, {1.0, 1.0}, 0.0).reachable_cells == 0);  // start in the box

  // The box mapped one cell to the right: error 0.1 m.
  ClassifiedGrid shifted(40, 20, 0.1);
  for (int j = 8; j < 12; ++j)
    for (int i = 9; i < 13; ++i) shifted.set(i, j, CellClass::kOccupied);
  const auto e = travkit::exploration::obstacle_error(scene, shifted, "box");
  REQUIRE(e);
  CHECK(e->cells == 16);
  CHECK(e->error_m == Approx(0.1));
  CHECK(e->true_center_m.isApprox(Eigen::Vector2d(1.0, 1.0)));
  CHECK_FALSE(travkit::exploration::obstacle_error(scene, shifted, "sofa"));
  CHECK_FALSE(travkit::exploration::obstacle_error(scene, like, "box"));
}
