// The one grid concept: a nav_msgs/OccupancyGrid-shaped struct of a user's
// (no travkit type, no copy) goes through every map reader and gives the
// answers travkit's own OccupancyGrid gives.
#include "travkit/core/grid.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "travkit/exploration/classify.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/likelihood_field.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/traversable_area.hpp"

namespace {

// Shaped like a nav_msgs/OccupancyGrid as a user's own code holds it.
struct UserMapInfo {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  float resolution = 0.0f;
  double origin_x = 0.0, origin_y = 0.0, origin_yaw = 0.0;
};
struct UserOccupancyGrid {
  UserMapInfo info;
  std::vector<std::int8_t> data;

  int width() const { return int(info.width); }
  int height() const { return int(info.height); }
  double resolution() const { return double(info.resolution); }
  travkit::Pose2 origin() const { return {info.origin_x, info.origin_y, info.origin_yaw}; }
  float occupancy(int i, int j) const {
    const int v = data[std::size_t(j) * info.width + std::size_t(i)];
    return v < 0 ? -1.0f : float(v) / 100.0f;
  }
};

// A 5 m x 3.75 m room at 1/16 m (exact in the float resolution of a
// nav_msgs grid): walls round it and a pillar, unknown outside a margin.
travkit::mapping::OccupancyGrid room() {
  travkit::mapping::OccupancyGrid grid(80, 60, 0.0625, {-1.0, -0.5, 0.0});
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (i < 2 || j < 2 || i >= 78 || j >= 58) continue;  // never observed
      const bool wall = i == 2 || j == 2 || i == 77 || j == 57 || (i >= 40 && i < 44 && j >= 20 && j < 24);
      grid.set_probability(i, j, wall ? 0.97f : 0.12f);
    }
  }
  return grid;
}

UserOccupancyGrid as_user_grid(const travkit::mapping::OccupancyGrid& grid) {
  UserOccupancyGrid user;
  user.info = {std::uint32_t(grid.width()), std::uint32_t(grid.height()), float(grid.resolution()), grid.origin().x,
               grid.origin().y, grid.origin().yaw};
  user.data = grid.to_ros_values(travkit::mapping::RosValues::kTrinary);
  return user;
}

}  // namespace

TEST_CASE("grid concept: travkit's grid and views meet it, others do not", "[core][grid]") {
  STATIC_REQUIRE(travkit::is_grid_v<travkit::mapping::OccupancyGrid>);
  STATIC_REQUIRE(travkit::is_grid_v<travkit::RosGridView>);
  STATIC_REQUIRE(travkit::is_grid_v<UserOccupancyGrid>);
  STATIC_REQUIRE(travkit::is_grid_v<travkit::exploration::PgmGridView>);
  STATIC_REQUIRE_FALSE(travkit::is_grid_v<int>);
  STATIC_REQUIRE_FALSE(travkit::is_grid_v<travkit::LaserScan>);
}

TEST_CASE("grid concept: cell states and thresholds", "[core][grid]") {
  const travkit::mapping::OccupancyGrid grid = room();
  CHECK(std::isnan(grid.occupancy(0, 0)));
  const travkit::GridThresholds own = travkit::grid_thresholds(grid);
  CHECK(own.occupied == grid.params().occupied_threshold);
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) REQUIRE(travkit::cell_state(grid, i, j, own) == grid.state(i, j));
  }
  const UserOccupancyGrid user = as_user_grid(grid);
  const travkit::GridThresholds defaults = travkit::grid_thresholds(user);
  CHECK(defaults.free == Approx(0.196f));
  CHECK(defaults.occupied == Approx(0.65f));
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) REQUIRE(travkit::cell_state(user, i, j, defaults) == grid.state(i, j));
  }
  const auto cell = travkit::world_to_cell(user, 0.01, 0.01);
  REQUIRE(cell);
  CHECK(*cell == Eigen::Vector2i(16, 8));
  CHECK_FALSE(travkit::world_to_cell(user, std::numeric_limits<double>::quiet_NaN(), 0.0));
}

TEST_CASE("grid concept: bad geometry is refused with the reader's name", "[core][grid]") {
  UserOccupancyGrid user = as_user_grid(room());
  user.info.resolution = 0.0f;
  CHECK_THROWS_WITH(travkit::localization::LikelihoodField(user, {}), Catch::Contains("LikelihoodField"));
  user = as_user_grid(room());
  user.info.origin_x = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(travkit::mapping::traversable_area(user, {0.0, 0.0}, 0.1), Catch::Contains("origin"));
  user = as_user_grid(room());
  user.info.width = 0;
  CHECK_THROWS_WITH(travkit::check_grid(user, "reader"), Catch::Contains("reader") && Catch::Contains("size"));
}

TEST_CASE("grid concept: every reader gives a user's grid the answers of travkit's grid", "[core][grid]") {
  const travkit::mapping::OccupancyGrid grid = room();
  const UserOccupancyGrid user = as_user_grid(grid);
  const travkit::RosGridView view{user.width(), user.height(), user.resolution(), user.origin(), user.data.data()};

  // Exploration: the three-argument classify takes travkit's grid too.
  travkit::exploration::ClassifiedGrid from_grid, from_user, from_view;
  travkit::exploration::classify(grid, travkit::exploration::ClassificationParams{}, from_grid);
  travkit::exploration::classify(user, travkit::exploration::ClassificationParams{}, from_user);
  travkit::exploration::classify(view, travkit::exploration::ClassificationParams{}, from_view);
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      REQUIRE(from_user.at(i, j) == from_grid.at(i, j));
      REQUIRE(from_view.at(i, j) == from_grid.at(i, j));
    }
  }

  // Likelihood field: the same log p everywhere.
  const travkit::localization::LikelihoodField field_grid(grid, {}), field_user(user, {});
  for (double x = -0.9; x < 2.9; x += 0.13) {
    for (double y = -0.4; y < 2.4; y += 0.11) REQUIRE(field_user.log_p_at(x, y) == field_grid.log_p_at(x, y));
  }

  // Traversable area: the same region.
  const auto area_grid = travkit::mapping::traversable_area(grid, {0.5, 0.5}, 0.1);
  const auto area_user = travkit::mapping::traversable_area(user, {0.5, 0.5}, 0.1);
  CHECK(area_grid.cells > 100u);
  CHECK(area_user.cells == area_grid.cells);

  // Map files: the same PGM bytes from both.
  const std::string a = "test_grid_a.yaml", b = "test_grid_b.yaml";
  travkit::mapping::write_map(grid, a);
  travkit::mapping::write_map(user, b);
  const travkit::mapping::MapFile read_a = travkit::mapping::read_map(a), read_b = travkit::mapping::read_map(b);
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) REQUIRE(read_a.grid.state(i, j) == read_b.grid.state(i, j));
  }
  for (const std::string& f : {a, b, std::string("test_grid_a.pgm"), std::string("test_grid_b.pgm")}) std::remove(f.c_str());

  // AMCL on either grid: same free cells, same particles for the same seed.
  travkit::localization::AmclParams params;
  params.max_particles = 500;
  params.min_particles = 100;
  travkit::localization::Amcl amcl_grid(grid, params, 7), amcl_user(user, params, 7);
  CHECK(amcl_user.free_cell_count() == amcl_grid.free_cell_count());
  amcl_grid.initialize_global();
  amcl_user.initialize_global();
  REQUIRE(amcl_user.particles().size() == amcl_grid.particles().size());
  CHECK(amcl_user.particles()[17].pose.x == amcl_grid.particles()[17].pose.x);
}

TEST_CASE("AMCL's random engine is injectable", "[core][grid][amcl]") {
  const travkit::mapping::OccupancyGrid grid = room();
  travkit::localization::AmclParams params;
  params.max_particles = 300;
  params.min_particles = 100;
  // A 32-bit engine, called twice per draw.
  travkit::localization::BasicAmcl<std::mt19937> a(grid, params, std::mt19937(3));
  travkit::localization::BasicAmcl<std::mt19937> b(grid, params, std::mt19937(3));
  travkit::localization::BasicAmcl<std::mt19937> c(grid, params, std::mt19937(4));
  a.initialize_global();
  b.initialize_global();
  c.initialize_global();
  CHECK(a.particles()[5].pose.x == b.particles()[5].pose.x);
  CHECK(a.particles()[5].pose.x != c.particles()[5].pose.x);
  // The seeded default is unchanged: seed s means std::mt19937_64(s).
  travkit::localization::Amcl by_seed(grid, params, 11);
  travkit::localization::Amcl by_engine(grid, params, std::mt19937_64(11));
  by_seed.initialize_global();
  by_engine.initialize_global();
  CHECK(by_seed.particles()[9].pose.y == by_engine.particles()[9].pose.y);
}
