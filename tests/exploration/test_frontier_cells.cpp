#include "travkit/exploration/frontier_cells.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "grid_fixtures.hpp"

using fixtures::grid_from;
using travkit::exploration::append_marked_cells;
using travkit::exploration::CellWindow;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::is_frontier_cell;
using travkit::exploration::mark_frontier_cells;

namespace {

std::vector<std::uint8_t> mask_of(const ClassifiedGrid& g) {
  std::vector<std::uint8_t> mask(g.size(), 7), buffer;
  mark_frontier_cells(g, CellWindow::whole(g.width(), g.height()), mask.data(), buffer);
  return mask;
}

}  // namespace

TEST_CASE("paper Fig. 4.2: open cells next to unknown, diagonals included", "[exploration][frontier_cells]") {
  const ClassifiedGrid g = grid_from({
      "????????",
      "????????",
      "??.....?",
      "??.#...?",
      "??.....?",
      "????????",
  });
  const auto mask = mask_of(g);
  std::size_t n = 0;
  for (std::size_t k = 0; k < mask.size(); ++k) n += mask[k];
  std::size_t expected = 0;
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) expected += is_frontier_cell(g, i, j) ? 1 : 0;
  CHECK(n == expected);
  CHECK(n == 12);  // 14 open cells; (4, 2) and (5, 2) have no unknown 8-neighbour
  CHECK(mask[g.index(4, 2)] == 0);
  CHECK(mask[g.index(5, 2)] == 0);
  CHECK(mask[g.index(6, 2)] == 1);
  CHECK(mask[g.index(2, 2)] == 1);  // corner cell, unknown on two sides
  CHECK(mask[g.index(3, 2)] == 0);  // the obstacle is not a frontier
}

TEST_CASE("the grid border is not unknown", "[exploration][frontier_cells]") {
  const auto mask = mask_of(grid_from({"...", "...", "..."}));
  for (const auto m : mask) CHECK(m == 0);
  const auto one = mask_of(grid_from({"."}));
  CHECK(one[0] == 0);
  const auto row = mask_of(grid_from({"..?"}));
  CHECK(row[0] == 0);
  CHECK(row[1] == 1);
}

TEST_CASE("equals the definition on random maps, window by window", "[exploration][frontier_cells]") {
  std::mt19937 rng(11);
  std::size_t frontiers = 0;
  for (int trial = 0; trial < 30; ++trial) {
    std::uniform_int_distribution<int> side(1, 50);
    const ClassifiedGrid g = fixtures::random_grid(rng, side(rng), side(rng), 0.6, 0.1);
    std::vector<std::uint8_t> mask(g.size(), 9), buffer;
    // Cover the grid with random windows; each cell is written by the last that holds it.
    const int w = g.width(), h = g.height();
    for (int k = 0; k < 6; ++k) {
      std::uniform_int_distribution<int> ci(-3, w + 3), cj(-3, h + 3);
      const int a = ci(rng), b = ci(rng), c = cj(rng), d = cj(rng);
      mark_frontier_cells(g, {std::min(a, b), std::min(c, d), std::max(a, b), std::max(c, d)}, mask.data(), buffer);
    }
    mark_frontier_cells(g, CellWindow::whole(w, h), mask.data(), buffer);
    std::vector<std::uint32_t> listed;
    append_marked_cells(mask.data(), w, h, CellWindow::whole(w, h), listed);
    std::vector<std::uint32_t> expected;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        INFO("trial " << trial << " cell " << i << ", " << j);
        CHECK(mask[g.index(i, j)] == (is_frontier_cell(g, i, j) ? 1 : 0));
        if (is_frontier_cell(g, i, j)) expected.push_back(static_cast<std::uint32_t>(g.index(i, j)));
      }
    }
    CHECK(listed == expected);
    frontiers += expected.size();
  }
  CHECK(frontiers > 1000);
}

TEST_CASE("marking a window leaves the rest of the mask alone", "[exploration][frontier_cells]") {
  const ClassifiedGrid g = grid_from({"....?", "....?"});
  std::vector<std::uint8_t> mask(g.size(), 5), buffer;
  mark_frontier_cells(g, {3, 0, 4, 1}, mask.data(), buffer);
  CHECK(mask[g.index(3, 0)] == 1);
  CHECK(mask[g.index(2, 0)] == 5);
  CHECK(mask[g.index(3, 1)] == 5);
}
