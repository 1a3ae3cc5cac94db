#include "travkit/localization/distance_transform.hpp"

#include <catch2/catch.hpp>

#include "travkit/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

using travkit::localization::DistanceTransform;

namespace {

// min over features of the squared centre distance, capped: the definition.
std::vector<std::uint32_t> brute_force(int w, int h, const std::vector<std::uint8_t>& feature, int cap) {
  const auto cap2 = std::uint32_t(cap) * std::uint32_t(cap);
  std::vector<std::uint32_t> out(std::size_t(w) * std::size_t(h), cap2);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      std::uint32_t& best = out[std::size_t(j) * std::size_t(w) + std::size_t(i)];
      for (int fj = 0; fj < h; ++fj) {
        for (int fi = 0; fi < w; ++fi) {
          if (!feature[std::size_t(fj) * std::size_t(w) + std::size_t(fi)]) continue;
          const auto d2 = std::uint32_t((fi - i) * (fi - i) + (fj - j) * (fj - j));
          best = std::min(best, d2);
        }
      }
    }
  }
  return out;
}

std::vector<std::uint32_t> transform(int w, int h, const std::vector<std::uint8_t>& feature, int cap,
                                     DistanceTransform& dt) {
  dt.compute(w, h, cap, [&](int i, int j) { return feature[std::size_t(j) * std::size_t(w) + std::size_t(i)] != 0; });
  return dt.squared_distances();
}

}  // namespace

TEST_CASE("distance transform equals brute force on random grids", "[localization][distance_transform]") {
  std::mt19937 rng(7);
  DistanceTransform dt;  // reused: buffers kept between sizes
  const int sizes[][2] = {{1, 1}, {1, 17}, {23, 1}, {5, 5}, {31, 19}, {40, 47}};
  const double densities[] = {0.0, 0.002, 0.02, 0.2, 0.7, 1.0};
  const int caps[] = {1, 3, 10, 200};
  for (const auto& size : sizes) {
    for (const double density : densities) {
      for (const int cap : caps) {
        const int w = size[0], h = size[1];
        std::vector<std::uint8_t> feature(std::size_t(w) * std::size_t(h));
        std::bernoulli_distribution draw(density);
        for (auto& f : feature) f = draw(rng) ? 1 : 0;
        INFO("size " << w << " x " << h << ", density " << density << ", cap " << cap);
        REQUIRE(transform(w, h, feature, cap, dt) == brute_force(w, h, feature, cap));
      }
    }
  }
}

TEST_CASE("distance transform on a tiny literal grid", "[localization][distance_transform]") {
  // One feature at (1, 0) of a 4 x 3 grid.
  const std::vector<std::uint8_t> feature = {0, 1, 0, 0,  //
                                             0, 0, 0, 0,  //
                                             0, 0, 0, 0};
  DistanceTransform dt;
  const std::vector<std::uint32_t> expected = {1, 0, 1, 4,  //
                                               2, 1, 2, 5,  //
                                               5, 4, 5, 8};
  REQUIRE(transform(4, 3, feature, 100, dt) == expected);
  REQUIRE(dt.squared(3, 2) == 8u);
  // A cap of 2 cells: everything at 2 or more reads 4.
  const std::vector<std::uint32_t> capped = {1, 0, 1, 4, 2, 1, 2, 4, 4, 4, 4, 4};
  REQUIRE(transform(4, 3, feature, 2, dt) == capped);
}

TEST_CASE("distance transform of an occupancy grid uses its occupied cells", "[localization][distance_transform]") {
  travkit::mapping::OccupancyGrid grid(6, 4, 0.1);
  grid.set_probability(2, 1, 1.0f);   // occupied
  grid.set_probability(5, 3, 0.5f);   // unknown: not a feature
  grid.set_probability(0, 0, 0.0f);   // free
  DistanceTransform dt;
  dt.compute(grid, 50);
  REQUIRE(dt.squared(2, 1) == 0u);
  REQUIRE(dt.squared(5, 3) == 13u);
  REQUIRE(dt.squared(0, 0) == 5u);
}

TEST_CASE("distance transform refuses bad sizes and caps", "[localization][distance_transform]") {
  DistanceTransform dt;
  const auto none = [](int, int) { return false; };
  REQUIRE_THROWS_AS(dt.compute(0, 4, 3, none), travkit::Error);
  REQUIRE_THROWS_AS(dt.compute(4, 4, 0, none), travkit::Error);
  REQUIRE_THROWS_AS(dt.compute(4, 4, DistanceTransform::kMaxCapCells + 1, none), travkit::Error);
  dt.compute(3, 2, 5, none);
  REQUIRE(std::all_of(dt.squared_distances().begin(), dt.squared_distances().end(),
                      [](std::uint32_t d) { return d == 25u; }));
}
