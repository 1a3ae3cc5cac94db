#include "travkit/exploration/classify.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "travkit/mapping/occupancy_grid.hpp"

using travkit::Pose2;
using travkit::exploration::CellClass;
using travkit::exploration::ClassificationParams;
using travkit::exploration::ClassifiedGrid;
using travkit::exploration::classify;
using travkit::exploration::PgmGridView;
using travkit::exploration::RosGridView;
using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;

namespace {

CellClass from_state(CellState s) {
  return s == CellState::kFree ? CellClass::kOpen : s == CellState::kOccupied ? CellClass::kOccupied
                                                                                : CellClass::kUnknown;
}

// A user's grid that only meets the concept: probabilities in a vector, NaN unknown.
struct MyGrid {
  std::vector<float> p;
  int width() const { return 3; }
  int height() const { return 1; }
  double resolution() const { return 0.2; }
  Pose2 origin() const { return {1.0, 2.0, 0.0}; }
  float occupancy(int i, int) const { return p[std::size_t(i)]; }
};

}  // namespace

TEST_CASE("an OccupancyGrid classifies exactly as its state()", "[exploration][classify]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> updates(0, 6);
  OccupancyGrid grid(40, 30, 0.05);
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 40; ++i) {
      const int hits = updates(rng), misses = updates(rng) * 2;
      if (hits + misses == 0) continue;  // stays never observed
      for (int k = 0; k < misses; ++k) grid.update_miss(i, j);
      for (int k = 0; k < hits; ++k) grid.update_hit(i, j);
    }
  }
  ClassifiedGrid out;
  classify(grid, out);
  REQUIRE(out.width() == 40);
  std::size_t per_class[3] = {0, 0, 0};
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 40; ++i) {
      INFO("cell " << i << ", " << j << " p " << grid.probability(i, j));
      CHECK(out.at(i, j) == from_state(grid.state(i, j)));
      ++per_class[int(out.at(i, j)) == 0 ? 0 : int(out.at(i, j)) == 1 ? 1 : 2];
    }
  }
  CHECK(per_class[0] > 50);  // every class is exercised
  CHECK(per_class[1] > 50);
  CHECK(per_class[2] > 50);
}

TEST_CASE("ROS values: -1 unknown, 0..100 percent against the thresholds", "[exploration][classify]") {
  const std::vector<std::int8_t> data = {-1, 0, 19, 20, 65, 66, 100, 101 - 128, 50};
  RosGridView view{9, 1, 0.05, Pose2{}, data.data()};
  ClassifiedGrid out;
  classify(view, ClassificationParams{}, out);
  const CellClass expected[] = {CellClass::kUnknown, CellClass::kOpen,     CellClass::kOpen,
                                CellClass::kUnknown, CellClass::kUnknown,  CellClass::kOccupied,
                                CellClass::kOccupied, CellClass::kUnknown, CellClass::kUnknown};
  for (int i = 0; i < 9; ++i) {
    INFO("value " << int(data[std::size_t(i)]));
    CHECK(out.at(i, 0) == expected[i]);
  }
  CHECK(out.resolution() == 0.05);
}

TEST_CASE("PGM values as map_saver writes them, and negate", "[exploration][classify]") {
  travkit::io::GrayImage image;
  image.width = 3;
  image.height = 2;
  image.maxval = 255;
  image.pixels = {254, 205, 0,   // top row: j = 1
                  255, 128, 10};  // bottom row: j = 0
  ClassifiedGrid out;
  classify(PgmGridView{&image, 0.05, Pose2{}, false}, ClassificationParams{}, out);
  CHECK(out.at(0, 1) == CellClass::kOpen);
  CHECK(out.at(1, 1) == CellClass::kUnknown);  // 205: p = 0.19608, just above free_thresh
  CHECK(out.at(2, 1) == CellClass::kOccupied);
  CHECK(out.at(0, 0) == CellClass::kOpen);
  CHECK(out.at(1, 0) == CellClass::kUnknown);
  CHECK(out.at(2, 0) == CellClass::kOccupied);
  classify(PgmGridView{&image, 0.05, Pose2{}, true}, ClassificationParams{}, out);
  CHECK(out.at(0, 1) == CellClass::kOccupied);
  CHECK(out.at(2, 1) == CellClass::kOpen);
}

TEST_CASE("a user grid through the concept; NaN and out-of-range are unknown", "[exploration][classify]") {
  const MyGrid grid{{0.1f, std::nanf(""), 0.9f}};
  ClassifiedGrid out;
  classify(grid, ClassificationParams{}, out);
  CHECK(out.at(0, 0) == CellClass::kOpen);
  CHECK(out.at(1, 0) == CellClass::kUnknown);
  CHECK(out.at(2, 0) == CellClass::kOccupied);
  CHECK(out.origin().x == 1.0);
  CHECK(travkit::exploration::is_grid<MyGrid>::value);
  CHECK_FALSE(travkit::exploration::is_grid<int>::value);
  ClassificationParams p;
  CHECK(p.classify(-0.5f) == CellClass::kUnknown);
  CHECK(p.classify(1.5f) == CellClass::kUnknown);
  CHECK(p.classify(0.5f) == CellClass::kUnknown);
}

TEST_CASE("classify_window touches only the window", "[exploration][classify]") {
  OccupancyGrid grid(5, 5, 0.1);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) grid.set_probability(i, j, 0.05f);
  ClassifiedGrid out(5, 5, 0.1);
  travkit::exploration::classify_window(grid, ClassificationParams{}, {1, 1, 3, 2}, out);
  CHECK(out.count(CellClass::kOpen) == 2);
  CHECK(out.at(1, 1) == CellClass::kOpen);
  CHECK(out.at(2, 1) == CellClass::kOpen);
}

TEST_CASE("thresholds must straddle the prior", "[exploration][classify]") {
  ClassificationParams p;
  p.free_threshold = 0.6f;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("free_threshold"));
  p = {};
  p.occupied_threshold = 0.4f;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("occupied_threshold"));
  p = {};
  p.free_threshold = p.occupied_threshold = 0.5f;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("free_threshold"));
  p.free_threshold = std::nanf("");
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("free_threshold"));
  CHECK_NOTHROW(ClassificationParams{}.validate());
}
