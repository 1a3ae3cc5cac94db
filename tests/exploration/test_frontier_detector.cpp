#include "travkit/exploration/frontier_detector.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "grid_fixtures.hpp"

using fixtures::grid_from;
using travkit::exploration::CellClass;
using travkit::exploration::CellWindow;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::FrontierDetector;
using travkit::exploration::FrontierParams;
using travkit::exploration::FrontierSet;
using travkit::exploration::ValidArea;

namespace {

void check_same(const FrontierSet& a, const FrontierSet& b) {
  CHECK(a.cells == b.cells);
  REQUIRE(a.regions.size() == b.regions.size());
  for (std::size_t k = 0; k < a.regions.size(); ++k) {
    CHECK(a.regions[k].first == b.regions[k].first);
    CHECK(a.regions[k].cell_count == b.regions[k].cell_count);
    CHECK(a.regions[k].goal_cell == b.regions[k].goal_cell);
    CHECK(a.regions[k].centroid_m.isApprox(b.regions[k].centroid_m));
  }
  CHECK(a.frontier_cells == b.frontier_cells);
  CHECK(a.dropped_regions == b.dropped_regions);
  CHECK(a.outside_area_cells == b.outside_area_cells);
}

// Writes random classes into a random window, as a scan would, and returns it.
CellWindow scribble(std::mt19937& rng, ClassifiedGrid& g) {
  std::uniform_int_distribution<int> ci(-4, g.width() + 4), cj(-4, g.height() + 4), size(1, 15);
  const int i0 = ci(rng), j0 = cj(rng);
  const CellWindow w{i0, j0, i0 + size(rng), j0 + size(rng)};
  const CellWindow c = w.clipped(g.width(), g.height());
  std::uniform_int_distribution<int> cls(0, 9);
  for (int j = c.j_begin; j < c.j_end; ++j)
    for (int i = c.i_begin; i < c.i_end; ++i) {
      const int x = cls(rng);
      g.set(i, j, x < 6 ? CellClass::kOpen : x < 8 ? CellClass::kUnknown : CellClass::kOccupied);
    }
  return w;
}

}  // namespace

TEST_CASE("incremental updates equal full detection", "[exploration][frontier_detector]") {
  std::mt19937 rng(2024);
  for (const int median : {1, 3, 5}) {
    for (const bool with_area : {false, true}) {
      FrontierParams params;
      params.median_size = median;
      params.region_size.min_region_cells = 2;
      FrontierDetector incremental(params), full(params);
      if (with_area) {
        // A concave polygon over part of the 6 x 4 m map.
        const ValidArea area({{0.5, 0.5}, {5.0, 0.8}, {4.0, 3.5}, {2.5, 1.8}, {0.8, 3.6}});
        incremental.set_valid_area(area);
        full.set_valid_area(area);
      }
      ClassifiedGrid g = fixtures::blobby_grid(rng, 60, 40);
      incremental.detect(g);
      std::size_t seen_regions = 0, seen_outside = 0;
      for (int step = 0; step < 60; ++step) {
        const CellWindow changed = scribble(rng, g);
        const FrontierSet& a = incremental.update(g, changed);
        const FrontierSet& b = full.detect(g);
        INFO("median " << median << " area " << with_area << " step " << step);
        check_same(a, b);
        CHECK(std::equal(incremental.filtered().data(), incremental.filtered().data() + g.size(), full.filtered().data()));
        seen_regions += b.regions.size();
        seen_outside += b.outside_area_cells;
      }
      CHECK(seen_regions > 100);
      if (with_area) CHECK(seen_outside > 100);
    }
  }
}

TEST_CASE("frontiers outside the valid area are ignored", "[exploration][frontier_detector]") {
  const ClassifiedGrid g = grid_from({
      "??????????",
      "..........",
      "..........",
      "..........",
      "??????????",
  });
  FrontierParams params;
  params.median_size = 1;
  params.region_size.min_region_cells = 1;
  FrontierDetector d(params);
  CHECK(d.detect(g).regions.size() == 2);  // top and bottom rows
  d.set_valid_area(ValidArea::rectangle(0.0, 1.0, 0.0, 0.22));  // rows j = 0 and 1 only
  const FrontierSet& f = d.update(g, {});
  REQUIRE(f.regions.size() == 1);
  CHECK(f.regions[0].cell_count == 10);
  CHECK(f.outside_area_cells == 10);
  CHECK(f.regions[0].centroid_m.y() == Approx(0.15));
}

TEST_CASE("empty, all unknown, all occupied and all open maps have no frontier", "[exploration][frontier_detector]") {
  FrontierDetector d;
  CHECK(d.detect(ClassifiedGrid{}).empty());
  CHECK(d.update(ClassifiedGrid{}, {0, 0, 5, 5}).empty());
  ClassifiedGrid g(20, 10, 0.1);
  CHECK(d.detect(g).empty());
  for (const CellClass c : {CellClass::kOccupied, CellClass::kOpen}) {
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 20; ++i) g.set(i, j, c);
    CHECK(d.detect(g).empty());
    CHECK(d.frontiers().frontier_cells == 0);
  }
}

TEST_CASE("the median removes a speck's frontier", "[exploration][frontier_detector]") {
  const ClassifiedGrid g = grid_from({
      "???????",
      "???.???",
      "???????",
      ".......",
      ".......",
  });
  FrontierParams params;
  params.region_size.min_region_cells = 1;
  params.median_size = 1;
  CHECK(FrontierDetector(params).detect(g).regions.size() == 2);  // the speck is a region
  params.median_size = 3;
  CHECK(FrontierDetector(params).detect(g).regions.size() == 1);
}

TEST_CASE("bad params are refused", "[exploration][frontier_detector]") {
  FrontierParams p;
  p.median_size = 4;
  CHECK_THROWS_WITH(FrontierDetector(p), Catch::Contains("median_size"));
  p = {};
  p.region_size.min_region_cells = 0;
  CHECK_THROWS_WITH(FrontierDetector(p), Catch::Contains("min_region_cells"));
}
