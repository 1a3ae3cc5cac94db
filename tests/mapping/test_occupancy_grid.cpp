#include "travkit/mapping/occupancy_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::LogOddsParams;
using travkit::mapping::OccupancyGrid;
using travkit::mapping::RosValues;

TEST_CASE("LogOddsParams rejects bad values naming the field", "[mapping][grid]") {
  REQUIRE_NOTHROW(LogOddsParams{}.validate());
  LogOddsParams p;
  p.hit = 0.4f;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("hit"));
  p = {};
  p.miss = 0.6f;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("miss"));
  p = {};
  p.clamp_min = 0.0f;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("clamp_min") && Catch::Contains("(0, 1)"));
  p = {};
  p.free_threshold = 0.7f;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("free_threshold"));
  p = {};
  p.clamp_max = 0.6f;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("clamp_max"));
  REQUIRE_THROWS_WITH(OccupancyGrid(0, 3, 0.1), Catch::Contains("size"));
  REQUIRE_THROWS_WITH(OccupancyGrid(3, 3, -0.1), Catch::Contains("resolution"));
  REQUIRE_THROWS_WITH(OccupancyGrid(3, 3, std::nan("")), Catch::Contains("resolution"));
  REQUIRE_THROWS_WITH(OccupancyGrid(100000, 100000, 0.1), Catch::Contains("exceed"));
}

TEST_CASE("log-odds updates clamp and classify by thresholds", "[mapping][grid]") {
  OccupancyGrid grid(2, 1, 0.1);
  REQUIRE(grid.state(0, 0) == CellState::kUnknown);
  REQUIRE(grid.probability(0, 0) == Approx(0.5f));
  grid.update_hit(0, 0);
  REQUIRE(grid.probability(0, 0) == Approx(0.85f));
  REQUIRE(grid.state(0, 0) == CellState::kOccupied);
  for (int k = 0; k < 50; ++k) grid.update_hit(0, 0);
  REQUIRE(grid.probability(0, 0) == Approx(0.97f));
  grid.update_miss(1, 0);
  REQUIRE(grid.probability(1, 0) == Approx(0.4f));
  REQUIRE(grid.state(1, 0) == CellState::kUnknown);  // observed but between thresholds
  for (int k = 0; k < 50; ++k) grid.update_miss(1, 0);
  REQUIRE(grid.probability(1, 0) == Approx(0.12f));
  REQUIRE(grid.state(1, 0) == CellState::kFree);
  // hit + miss: log-odds 1.7346 - 0.4055 from clamp_max; the cell stays occupied
  grid.update_miss(0, 0);
  REQUIRE(grid.state(0, 0) == CellState::kOccupied);
  REQUIRE_FALSE(grid.update_hit(2, 0));
  REQUIRE_FALSE(grid.update_miss(-1, 0));
  REQUIRE(grid.ignored_updates() == 2);
}

TEST_CASE("world and cell coordinates round trip, with a rotated origin", "[mapping][grid]") {
  const double yaw = GENERATE(0.0, 0.7, -2.5, 3.14159);
  const OccupancyGrid grid(40, 30, 0.25, Pose2{-3.0, 2.0, yaw});
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const Eigen::Vector2d c = grid.cell_center(i, j);
      const auto cell = grid.world_to_cell(c.x(), c.y());
      REQUIRE(cell);
      REQUIRE(*cell == Eigen::Vector2i(i, j));
    }
  }
  // The origin is the lower-left corner of cell (0, 0): a point just inside it.
  const Eigen::Vector2d inside = Pose2{-3.0, 2.0, yaw}.transform(Eigen::Vector2d(0.01, 0.01));
  REQUIRE(*grid.world_to_cell(inside.x(), inside.y()) == Eigen::Vector2i(0, 0));
  for (const Eigen::Vector2d& local : {Eigen::Vector2d(-0.01, 1.0), Eigen::Vector2d(1.0, -0.01),
                                      Eigen::Vector2d(10.01, 1.0), Eigen::Vector2d(1.0, 7.51)}) {
    const Eigen::Vector2d w = Pose2{-3.0, 2.0, yaw}.transform(local);
    REQUIRE_FALSE(grid.world_to_cell(w.x(), w.y()));
  }
  REQUIRE_FALSE(grid.world_to_cell(std::nan(""), 0.0));
}

TEST_CASE("cell centres of an unrotated grid", "[mapping][grid]") {
  const OccupancyGrid grid(4, 3, 0.5, Pose2{1.0, -1.0, 0.0});
  REQUIRE(grid.cell_center(0, 0).isApprox(Eigen::Vector2d(1.25, -0.75)));
  REQUIRE(grid.cell_center(3, 2).isApprox(Eigen::Vector2d(2.75, 0.25)));
  REQUIRE(*grid.world_to_cell(1.0, -1.0) == Eigen::Vector2i(0, 0));  // the corner belongs to cell (0, 0)
  REQUIRE_FALSE(grid.world_to_cell(3.0, 0.0));                      // the far corner does not
}

TEST_CASE("ROS values of a tiny literal grid", "[mapping][grid]") {
  // Row j = 0 (bottom): occupied, free, unknown; row j = 1: unknown, unknown, free.
  OccupancyGrid grid(3, 2, 0.1);
  for (int k = 0; k < 10; ++k) {
    grid.update_hit(0, 0);
    grid.update_miss(1, 0);
    grid.update_miss(2, 1);
  }
  grid.update_miss(1, 1);  // observed but p = 0.4: unknown in trinary, 40 in percent
  const std::vector<std::int8_t> trinary = grid.to_ros_values();
  REQUIRE(trinary == std::vector<std::int8_t>{100, 0, -1, -1, -1, 0});
  const std::vector<std::int8_t> percent = grid.to_ros_values(RosValues::kPercent);
  REQUIRE(percent == std::vector<std::int8_t>{97, 12, -1, -1, 40, 12});
}

TEST_CASE("render_grid draws +y up", "[mapping][grid]") {
  OccupancyGrid grid(2, 2, 0.1);
  for (int k = 0; k < 5; ++k) {
    grid.update_hit(0, 1);   // top-left in the picture
    grid.update_miss(1, 0);  // bottom-right
  }
  const travkit::viz::RgbImage image = travkit::mapping::render_grid(grid);
  REQUIRE(image.width() == 2);
  REQUIRE(image.height() == 2);
  REQUIRE(image.at(0, 0) == travkit::viz::colors::kBlack);
  REQUIRE(image.at(1, 1) == travkit::viz::colors::kWhite);
  REQUIRE(image.at(0, 1) == travkit::viz::colors::kUnknownGrey);
  REQUIRE(image.at(1, 0) == travkit::viz::colors::kUnknownGrey);
}
