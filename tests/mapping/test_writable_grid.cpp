#include "travkit/mapping/writable_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "count_grid.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"

using test_grids::CountGrid;
using travkit::LaserScan;
using travkit::Pose2;
using travkit::mapping::OccupancyGrid;

namespace {

// 12 m x 10 m of 1/8 m cells, turned by 0.3 rad: a float resolution that
// is exact, so both grid types have one geometry.
constexpr int kWidth = 96, kHeight = 80;
constexpr float kResolution = 0.125f;
const Pose2 kOrigin{-5.0, -4.0, 0.3};

CountGrid count_grid() { return CountGrid(kWidth, kHeight, kResolution, kOrigin); }
OccupancyGrid occupancy_grid() { return OccupancyGrid(kWidth, kHeight, double(kResolution), kOrigin); }

// A full turn of beams: walls at 1-9 m, every seventh beam without a
// return, every eleventh NaN, so hits, clears and ignored beams all occur
// and rays leave the grid.
LaserScan ring_scan() {
  LaserScan scan;
  scan.range_min = 0.1f;
  scan.range_max = 12.0f;
  scan.angle_min = -3.1f;
  scan.angle_increment = 0.0125f;
  for (int k = 0; k < 496; ++k) {
    float r = 1.0f + 8.0f * float(k % 37) / 36.0f;
    if (k % 7 == 0) r = std::numeric_limits<float>::infinity();
    if (k % 11 == 0) r = std::numeric_limits<float>::quiet_NaN();
    scan.ranges.push_back(r);
  }
  return scan;
}

// The log-odds a fresh OccupancyGrid reaches by the user's grid's updates,
// in their order.
std::vector<float> replayed(const CountGrid& counts) {
  OccupancyGrid replay = occupancy_grid();
  for (const test_grids::CellUpdate& u : counts.updates()) {
    if (u.hit) {
      replay.update_hit(u.i, u.j);
    } else {
      replay.update_miss(u.i, u.j);
    }
  }
  return {replay.log_odds_data(), replay.log_odds_data() + std::size_t(kWidth) * kHeight};
}

std::vector<float> cells_of(const OccupancyGrid& grid) {
  return {grid.log_odds_data(), grid.log_odds_data() + std::size_t(kWidth) * kHeight};
}

}  // namespace

TEST_CASE("the WritableGrid concept: Grid plus update_hit and update_miss", "[mapping][writable_grid]") {
  STATIC_REQUIRE(travkit::mapping::is_writable_grid_v<OccupancyGrid>);
  STATIC_REQUIRE(travkit::mapping::is_writable_grid_v<CountGrid>);
  STATIC_REQUIRE_FALSE(travkit::mapping::is_writable_grid_v<travkit::RosGridView>);  // read-only
  STATIC_REQUIRE_FALSE(travkit::mapping::is_writable_grid_v<const CountGrid>);
  STATIC_REQUIRE_FALSE(travkit::mapping::is_writable_grid_v<int>);
}

TEST_CASE("GridGeometry converts as OccupancyGrid::world_to_grid does", "[mapping][writable_grid]") {
  const OccupancyGrid grid = occupancy_grid();
  const travkit::mapping::GridGeometry geometry(count_grid());
  for (double x = -7.0; x < 8.0; x += 0.37) {
    for (double y = -6.0; y < 7.0; y += 0.41) {
      CHECK(geometry.to_grid(x, y) == grid.world_to_grid(x, y));
    }
  }
  CHECK(geometry.contains(0, 0));
  CHECK(geometry.contains(kWidth - 1, kHeight - 1));
  CHECK_FALSE(geometry.contains(kWidth, 0));
  CHECK_FALSE(geometry.contains(0, -1));
}

TEST_CASE("insert_scan into a user's grid makes the updates it makes in an OccupancyGrid", "[mapping][writable_grid]") {
  const LaserScan scan = ring_scan();
  CountGrid counts = count_grid();
  OccupancyGrid grid = occupancy_grid();
  travkit::mapping::InsertionParams params;
  params.clear_from_m = 0.3f;
  for (const Pose2& pose : {Pose2{0.2, 0.1, 0.0}, Pose2{3.0, -2.0, 1.2}, Pose2{-9.0, 0.5, -0.4}}) {
    const auto a = travkit::mapping::insert_scan(counts, scan, pose, params);
    const auto b = travkit::mapping::insert_scan(grid, scan, pose, params);
    CHECK(a.beams_hit == b.beams_hit);
    CHECK(a.beams_cleared == b.beams_cleared);
    CHECK(a.beams_ignored == b.beams_ignored);
    CHECK(a.beams_outside == b.beams_outside);
    CHECK(a.cells_updated == b.cells_updated);
  }
  REQUIRE(counts.updates().size() > 1000);
  CHECK(counts.outside_updates() == 0);
  CHECK(replayed(counts) == cells_of(grid));  // the same cells, in an order with the same clamped result

  // Every cell the OccupancyGrid observed, and only those, holds counts;
  // its occupied cells hold hits.
  std::size_t observed = 0, occupied = 0;
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      const std::uint32_t n = counts.hits(i, j) + counts.misses(i, j);
      CHECK(grid.observed(i, j) == (n > 0));
      observed += n > 0 ? 1 : 0;
      if (grid.state(i, j) == travkit::CellState::kOccupied) {
        ++occupied;
        CHECK(counts.hits(i, j) > 0);
      }
    }
  }
  CHECK(observed > 1000);
  CHECK(occupied > 50);
}

TEST_CASE("mark_hits and CloudBandInserter take a user's grid too", "[mapping][writable_grid]") {
  const LaserScan scan = ring_scan();
  CountGrid counts = count_grid();
  OccupancyGrid grid = occupancy_grid();
  const auto even = [](std::size_t k) { return k % 2 == 0; };
  const Pose2 pose{1.0, 1.0, 0.7};
  const std::size_t marked = travkit::mapping::mark_hits(counts, scan, pose, even, 0.4);
  CHECK(marked == travkit::mapping::mark_hits(grid, scan, pose, even, 0.4));
  CHECK(marked == counts.updates().size());
  CHECK(counts.outside_updates() == 0);

  std::vector<Eigen::Vector3f> cloud;
  for (float y = -1.0f; y <= 1.0f; y += 0.02f) {
    for (float z = -0.5f; z <= 0.5f; z += 0.05f) cloud.emplace_back(2.5f, y, z);
  }
  cloud.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
  const travkit::Pose3d T_map_sensor = travkit::make_pose<double>(0.3, -0.2, 0.3, 0.0, 0.05, 0.4);
  CountGrid band_counts = count_grid();
  OccupancyGrid band_grid = occupancy_grid();
  travkit::mapping::CloudBandInserter inserter;
  const auto a = inserter.insert(band_counts, cloud, T_map_sensor);
  const auto b = inserter.insert(band_grid, cloud, T_map_sensor);
  CHECK(a.obstacle_cells > 5);
  CHECK(a.obstacle_cells == b.obstacle_cells);
  CHECK(a.free_cells == b.free_cells);
  CHECK(a.points_in_band == b.points_in_band);
  CHECK(a.points_ignored == b.points_ignored);
  CHECK(band_counts.outside_updates() == 0);
  CHECK(replayed(band_counts) == cells_of(band_grid));
}

TEST_CASE("insertion checks a user's grid geometry", "[mapping][writable_grid]") {
  CountGrid flat(kWidth, kHeight, 0.0f, kOrigin);
  CHECK_THROWS_WITH(travkit::mapping::insert_scan(flat, ring_scan(), Pose2{}), Catch::Contains("resolution"));
  CountGrid far(kWidth, kHeight, kResolution, Pose2{std::numeric_limits<double>::infinity(), 0.0, 0.0});
  travkit::mapping::CloudBandInserter inserter;
  const std::vector<Eigen::Vector3f> cloud = {Eigen::Vector3f(1.0f, 0.0f, 0.2f)};
  CHECK_THROWS_WITH(inserter.insert(far, cloud, travkit::Pose3d::Identity()), Catch::Contains("origin"));
  CHECK(flat.updates().empty());
  CHECK(far.updates().empty());
}
