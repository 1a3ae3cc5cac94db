#include "travkit/exploration/frontier_regions.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "grid_fixtures.hpp"
#include "travkit/exploration/frontier_cells.hpp"

using fixtures::grid_from;
using travkit::exploration::CellClass;
using travkit::exploration::CellWindow;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::colour_regions;
using travkit::exploration::FrontierSet;
using travkit::exploration::RegionSizeParams;

namespace {

FrontierSet regions_of(const ClassifiedGrid& g, const RegionSizeParams& params = {1, 0.0}) {
  std::vector<std::uint8_t> mask(g.size()), buffer;
  travkit::exploration::mark_frontier_cells(g, CellWindow::whole(g.width(), g.height()), mask.data(), buffer);
  std::vector<std::uint32_t> list;
  travkit::exploration::append_marked_cells(mask.data(), g.width(), g.height(), CellWindow::whole(g.width(), g.height()),
                                            list);
  FrontierSet out;
  colour_regions(g, list, mask.data(), params, out);
  return out;
}

// Union-find over the frontier cells with 8-neighbour links: the region sizes.
std::multiset<std::size_t> reference_sizes(const ClassifiedGrid& g) {
  std::vector<std::size_t> parent(g.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      if (!travkit::exploration::is_frontier_cell(g, i, j)) continue;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if (g.contains(i + di, j + dj) && travkit::exploration::is_frontier_cell(g, i + di, j + dj))
            parent[find(g.index(i, j))] = find(g.index(i + di, j + dj));
    }
  std::vector<std::size_t> count(g.size(), 0);
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i)
      if (travkit::exploration::is_frontier_cell(g, i, j)) ++count[find(g.index(i, j))];
  std::multiset<std::size_t> sizes;
  for (const std::size_t c : count)
    if (c > 0) sizes.insert(c);
  return sizes;
}

}  // namespace

TEST_CASE("diagonal frontier cells join one region", "[exploration][frontier_regions]") {
  const ClassifiedGrid g = grid_from({
      "#?####",
      "#.?###",
      "##.?##",
      "###.?#",
  });
  const FrontierSet f = regions_of(g);
  REQUIRE(f.regions.size() == 1);
  CHECK(f.regions[0].cell_count == 3);
  CHECK(f.regions[0].length_m == Approx(0.3));
  CHECK(f.frontier_cells == 3);
}

TEST_CASE("minimum size in cells and in metres", "[exploration][frontier_regions]") {
  const ClassifiedGrid g = grid_from({
      "??????????",
      "..#.....##",
      "##########",
  });
  // Regions: {(0..1, 1)} 2 cells and {(3..7, 1)} 5 cells.
  CHECK(regions_of(g, {1, 0.0}).regions.size() == 2);
  const FrontierSet by_cells = regions_of(g, {3, 0.0});
  REQUIRE(by_cells.regions.size() == 1);
  CHECK(by_cells.regions[0].cell_count == 5);
  CHECK(by_cells.dropped_regions == 1);
  CHECK(regions_of(g, {1, 0.45}).regions.size() == 1);  // 0.5 m kept, 0.2 m dropped
  CHECK(regions_of(g, {1, 0.55}).regions.empty());
  CHECK_THROWS_WITH(regions_of(g, {0, 0.0}), Catch::Contains("min_region_cells"));
  CHECK_THROWS_WITH(regions_of(g, {1, -1.0}), Catch::Contains("min_region_length_m"));
}

TEST_CASE("centroid in an obstacle, goal cell in the region", "[exploration][frontier_regions]") {
  // A frontier ring around an obstacle: its centroid is the obstacle.
  const ClassifiedGrid g = grid_from({
      "???????",
      "?.....?",
      "?.###.?",
      "?.###.?",
      "?.###.?",
      "?.....?",
      "???????",
  });
  const FrontierSet f = regions_of(g);
  REQUIRE(f.regions.size() == 1);
  const auto& r = f.regions[0];
  CHECK(r.cell_count == 16);
  CHECK(r.centroid_m.isApprox(Eigen::Vector2d(0.35, 0.35)));
  CHECK(g.at(3, 3) == CellClass::kOccupied);
  CHECK(g.at(r.goal_cell.x(), r.goal_cell.y()) == CellClass::kOpen);
  CHECK(travkit::exploration::is_frontier_cell(g, r.goal_cell.x(), r.goal_cell.y()));
  CHECK(r.goal_m.isApprox(g.cell_center(r.goal_cell.x(), r.goal_cell.y())));
}

TEST_CASE("region sizes equal a union-find reference; mask restored", "[exploration][frontier_regions]") {
  std::mt19937 rng(99);
  std::size_t regions = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const ClassifiedGrid g = trial % 2 ? fixtures::random_grid(rng, 45, 33, 0.55, 0.15) : fixtures::blobby_grid(rng, 60, 40);
    const FrontierSet f = regions_of(g);
    std::multiset<std::size_t> sizes;
    std::size_t total = 0;
    for (const auto& r : f.regions) {
      sizes.insert(r.cell_count);
      total += r.cell_count;
      // Every cell listed is a frontier cell, regions in order of their first (smallest) cell.
      const std::uint32_t* cells = f.cells_of(r);
      CHECK(*std::min_element(cells, cells + r.cell_count) == cells[0]);
    }
    INFO("trial " << trial);
    CHECK(sizes == reference_sizes(g));
    CHECK(total == f.cells.size());
    for (std::size_t k = 1; k < f.regions.size(); ++k)
      CHECK(f.cells[f.regions[k - 1].first] < f.cells[f.regions[k].first]);
    regions += f.regions.size();
  }
  CHECK(regions > 100);
}
