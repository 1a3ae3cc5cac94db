#include "travkit/exploration/classified_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::Pose2;
using travkit::exploration::CellClass;
using travkit::exploration::CellWindow;
using travkit::exploration::ClassifiedGrid;

TEST_CASE("a new grid is unknown and converts cells like OccupancyGrid", "[exploration][classified_grid]") {
  const ClassifiedGrid g(4, 3, 0.5, Pose2{1.0, 2.0, 0.0});
  CHECK(g.size() == 12);
  CHECK(g.count(CellClass::kUnknown) == 12);
  CHECK(g.index(3, 2) == 11);
  CHECK(g.cell_of(11) == Eigen::Vector2i(3, 2));
  CHECK(g.world_to_cell(1.1, 2.1) == Eigen::Vector2i(0, 0));
  CHECK(g.world_to_cell(2.99, 3.49) == Eigen::Vector2i(3, 2));
  CHECK_FALSE(g.world_to_cell(3.0, 2.1).has_value());
  CHECK_FALSE(g.world_to_cell(std::nan(""), 2.1).has_value());
  CHECK(g.cell_center(1, 1).isApprox(Eigen::Vector2d(1.75, 2.75)));
  // A rotated origin: +90 deg maps grid +x to world +y.
  const ClassifiedGrid r(2, 2, 1.0, Pose2{0.0, 0.0, std::acos(0.0)});
  CHECK(r.cell_center(1, 0).isApprox(Eigen::Vector2d(-0.5, 1.5)));
}

TEST_CASE("class values pack two counts in a byte", "[exploration][classified_grid]") {
  // 15 cells of either class still fit their nibble: the median filter relies on it.
  CHECK(15 * int(CellClass::kOpen) < 16);
  CHECK(15 * int(CellClass::kOccupied) < 256);
  CHECK(int(CellClass::kUnknown) == 0);
}

TEST_CASE("windows grow, clip, unite and count", "[exploration][classified_grid]") {
  const CellWindow w{2, 3, 5, 4};
  CHECK(w.cell_count() == 3);
  CHECK(w.contains(2, 3));
  CHECK_FALSE(w.contains(5, 3));
  const CellWindow big = w.grown(3).clipped(6, 6);
  CHECK(big.i_begin == 0);
  CHECK(big.j_begin == 0);
  CHECK(big.i_end == 6);
  CHECK(big.j_end == 6);
  CHECK(CellWindow{}.empty());
  CHECK(CellWindow{}.united(w).cell_count() == 3);
  const CellWindow u = w.united({0, 0, 1, 1});
  CHECK(u.cell_count() == 5 * 4);
  CHECK(CellWindow{4, 4, 2, 8}.empty());
  CHECK(CellWindow{4, 4, 2, 8}.cell_count() == 0);
}

TEST_CASE("bad geometry is refused", "[exploration][classified_grid]") {
  CHECK_THROWS_WITH(ClassifiedGrid(0, 3, 0.1), Catch::Contains("size"));
  CHECK_THROWS_WITH(ClassifiedGrid(3, -1, 0.1), Catch::Contains("size"));
  CHECK_THROWS_WITH(ClassifiedGrid(1 << 14, 1 << 14, 0.1), Catch::Contains("limit"));
  CHECK_THROWS_WITH(ClassifiedGrid(3, 3, 0.0), Catch::Contains("resolution"));
  CHECK_THROWS_WITH(ClassifiedGrid(3, 3, std::nan("")), Catch::Contains("resolution"));
  CHECK_THROWS_WITH(ClassifiedGrid(3, 3, 0.1, Pose2{HUGE_VAL, 0, 0}), Catch::Contains("origin"));
  const ClassifiedGrid empty;
  CHECK(empty.empty());
  CHECK(empty.size() == 0);
}
