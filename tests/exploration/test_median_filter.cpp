#include "travkit/exploration/median_filter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "grid_fixtures.hpp"

using fixtures::grid_from;
using travkit::exploration::CellClass;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::MedianFilter;

namespace {

// Rank of a class in the median's order: open < unknown < occupied.
int rank(CellClass c) { return c == CellClass::kOpen ? 0 : c == CellClass::kUnknown ? 1 : 2; }

// Straight from the definition: sort the size x size window (border
// replicated) and take the middle; input obstacles are kept.
ClassifiedGrid reference_median(const ClassifiedGrid& in, int size) {
  ClassifiedGrid out(in.width(), in.height(), in.resolution(), in.origin());
  const int r = size / 2;
  std::vector<CellClass> window;
  for (int j = 0; j < in.height(); ++j) {
    for (int i = 0; i < in.width(); ++i) {
      window.clear();
      for (int dj = -r; dj <= r; ++dj)
        for (int di = -r; di <= r; ++di)
          window.push_back(in.at(std::clamp(i + di, 0, in.width() - 1), std::clamp(j + dj, 0, in.height() - 1)));
      std::sort(window.begin(), window.end(), [](CellClass a, CellClass b) { return rank(a) < rank(b); });
      const CellClass median = window[window.size() / 2];
      out.set(i, j, in.at(i, j) == CellClass::kOccupied ? CellClass::kOccupied : median);
    }
  }
  return out;
}

bool same_cells(const ClassifiedGrid& a, const ClassifiedGrid& b) {
  return a.same_geometry(b) && std::equal(a.data(), a.data() + a.size(), b.data());
}

}  // namespace

TEST_CASE("removes specks and fills holes, keeps one-cell walls", "[exploration][median]") {
  const ClassifiedGrid in = grid_from({
      "??????.....",
      "???.??.?...",
      "??????.....",
      "######.....",
      "...........",
  });
  ClassifiedGrid out;
  MedianFilter filter(3);
  filter.apply(in, out);
  // The speck at (3, 3) goes, the hole at (7, 3) fills, the wall stays.
  CHECK(out.at(3, 3) == CellClass::kUnknown);
  CHECK(out.at(7, 3) == CellClass::kOpen);
  for (int i = 0; i < 6; ++i) CHECK(out.at(i, 1) == CellClass::kOccupied);
  CHECK(same_cells(out, reference_median(in, 3)));
}

TEST_CASE("equals a sorting reference on random maps for every size", "[exploration][median]") {
  std::mt19937 rng(42);
  std::size_t changed = 0;
  for (const int size : {1, 3, 5, 7, 15}) {
    MedianFilter filter(size);
    for (int trial = 0; trial < 12; ++trial) {
      std::uniform_int_distribution<int> side(1, 40);
      const ClassifiedGrid in = trial % 2 == 0 ? fixtures::random_grid(rng, side(rng), side(rng), 0.5, 0.2)
                                               : fixtures::blobby_grid(rng, side(rng), side(rng));
      ClassifiedGrid out;
      filter.apply(in, out);
      INFO("size " << size << " trial " << trial << " grid " << in.width() << " x " << in.height());
      CHECK(same_cells(out, reference_median(in, size)));
      for (std::size_t k = 0; k < in.size(); ++k) changed += in.data()[k] != out.data()[k] ? 1 : 0;
    }
  }
  CHECK(changed > 1000);  // the filter does something the check can see
}

TEST_CASE("a window update equals the full filter", "[exploration][median]") {
  std::mt19937 rng(5);
  ClassifiedGrid in = fixtures::random_grid(rng, 37, 23, 0.6, 0.1);
  MedianFilter filter(5);
  ClassifiedGrid out;
  filter.apply(in, out);
  // Change a block of input cells, refresh only its grown window.
  for (int j = 5; j < 12; ++j)
    for (int i = 30; i < 37; ++i) in.set(i, j, CellClass::kUnknown);
  filter.apply(in, travkit::exploration::CellWindow{30, 5, 37, 12}.grown(filter.radius()), out);
  ClassifiedGrid full;
  filter.apply(in, full);
  CHECK(same_cells(out, full));
}

TEST_CASE("size must be odd and at most 15", "[exploration][median]") {
  CHECK_THROWS_WITH(MedianFilter(2), Catch::Contains("size"));
  CHECK_THROWS_WITH(MedianFilter(0), Catch::Contains("size"));
  CHECK_THROWS_WITH(MedianFilter(17), Catch::Contains("size"));
  CHECK_NOTHROW(MedianFilter(15));
}

TEST_CASE("filtering in place or into another geometry is refused", "[exploration][median]") {
  ClassifiedGrid grid = grid_from({"...", "...", "..."});
  MedianFilter filter;
  CHECK_THROWS_WITH(filter.apply(grid, grid), Catch::Contains("different grids"));
  ClassifiedGrid small = grid_from({".."});
  CHECK_THROWS_WITH(filter.apply(grid, travkit::exploration::CellWindow::whole(3, 3), small), Catch::Contains("geometry"));
}
