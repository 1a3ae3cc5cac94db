#include "travkit/mapping/cloud_insertion.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "travkit/core/pose.hpp"

using travkit::Pose2;
using travkit::Pose3d;
using travkit::mapping::CellState;
using travkit::mapping::CloudBandInserter;
using travkit::mapping::CloudBandParams;
using travkit::mapping::OccupancyGrid;

namespace {

// A wall 2 m ahead of the sensor (x = 2), from the floor to 1 m, seen from
// z = 0.5, sampled densely; plus floor points and a ceiling point.
std::vector<Eigen::Vector3f> wall_cloud() {
  std::vector<Eigen::Vector3f> cloud;
  for (float y = -0.5f; y <= 0.5f; y += 0.01f) {
    for (float z = 0.0f; z <= 1.0f; z += 0.02f) cloud.emplace_back(2.0f, y, z - 0.5f);
  }
  for (float x = 0.3f; x < 1.9f; x += 0.1f) cloud.emplace_back(x, 0.0f, -0.5f);  // floor
  cloud.emplace_back(1.0f, 0.0f, 1.5f);                                          // ceiling
  return cloud;
}

}  // namespace

TEST_CASE("band points become one hit per cell, rays clear up to them", "[mapping][cloud_insertion]") {
  OccupancyGrid grid(100, 100, 0.05, Pose2{-2.5, -2.5, 0.0});
  CloudBandParams params;
  params.z_min_m = 0.05f;
  params.z_max_m = 0.40f;
  CloudBandInserter inserter(params);
  const Pose3d T_map_sensor = travkit::make_pose<double>(0.01, 0.01, 0.5, 0.0, 0.0, 0.0);
  const auto stats = inserter.insert(grid, wall_cloud(), T_map_sensor);
  // The wall's cells: x = 2.01 in one column, y from -0.49 to 0.51 over 21 cells.
  CHECK(stats.obstacle_cells >= 20);
  CHECK(stats.obstacle_cells <= 22);
  CHECK(stats.points_in_band > stats.obstacle_cells * 10);
  const auto wall = grid.world_to_cell(2.01, 0.01);
  CHECK(grid.state(wall->x(), wall->y()) == CellState::kOccupied);
  // One hit per frame, however many points: exactly the hit log-odds.
  CHECK(grid.log_odds_at(wall->x(), wall->y()) == Approx(travkit::mapping::log_odds(0.85f)));
  const auto between = grid.world_to_cell(1.0, 0.01);
  CHECK(grid.observed(between->x(), between->y()));
  CHECK(grid.log_odds_at(between->x(), between->y()) == Approx(travkit::mapping::log_odds(0.4f)));
  const auto behind = grid.world_to_cell(2.2, 0.01);
  CHECK_FALSE(grid.observed(behind->x(), behind->y()));
}

TEST_CASE("a tilted sensor is levelled by its 6-DOF pose", "[mapping][cloud_insertion]") {
  // The sensor pitched down 20 deg: in its own frame the floor is tilted,
  // and without the pose's pitch, floor points 3 m ahead would rise into the band.
  const double pitch = 20.0 * travkit::kPi<double> / 180.0;
  const Pose3d T_map_sensor = travkit::make_pose<double>(0.0, 0.0, 0.5, 0.0, pitch, 0.0);
  std::vector<Eigen::Vector3f> cloud;
  for (double x = 0.5; x < 3.0; x += 0.05) {
    const Eigen::Vector3d floor_point(x, 0.0, 0.0);
    cloud.push_back((T_map_sensor.inverse() * floor_point).cast<float>());
  }
  const Eigen::Vector3d obstacle(2.0, 0.5, 0.2);
  cloud.push_back((T_map_sensor.inverse() * obstacle).cast<float>());
  OccupancyGrid grid(120, 120, 0.05, Pose2{-3.0, -3.0, 0.0});
  CloudBandInserter inserter;
  const auto stats = inserter.insert(grid, cloud, T_map_sensor);
  CHECK(stats.obstacle_cells == 1);
  CHECK(stats.points_in_band == 1);
  const auto cell = grid.world_to_cell(2.0, 0.5);
  CHECK(grid.state(cell->x(), cell->y()) == CellState::kOccupied);
}

TEST_CASE("bad points are counted, bad params and poses are refused", "[mapping][cloud_insertion]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<Eigen::Vector3f> cloud = {{nan, 0.f, 0.f}, {inf, 0.f, 0.f}, {1.f, 1.f, -inf}, {100.f, 0.f, 0.f},
                                        {0.5f, 0.f, 0.f}};
  OccupancyGrid grid(40, 40, 0.05, Pose2{-1.0, -1.0, 0.0});
  CloudBandParams params;
  params.range_max_m = 10.0f;
  CloudBandInserter inserter(params);
  const Pose3d T = travkit::make_pose<double>(0.0, 0.0, 0.2, 0.0, 0.0, 0.0);
  const auto stats = inserter.insert(grid, cloud, T);
  CHECK(stats.points_ignored == 4);  // NaN, inf, -inf z, too far
  CHECK(stats.points_in_band == 1);
  // Empty cloud: nothing happens.
  CHECK(inserter.insert(grid, std::vector<Eigen::Vector3f>{}, T).obstacle_cells == 0);
  // A point in the band but off the grid is ignored too.
  CHECK(inserter.insert(grid, std::vector<Eigen::Vector3f>{{5.f, 0.f, 0.f}}, T).points_ignored == 1);

  Pose3d broken = T;
  broken.translation().x() = std::nan("");
  CHECK_THROWS_WITH(inserter.insert(grid, cloud, broken), Catch::Contains("non-finite"));
  params.z_min_m = 0.5f;
  params.z_max_m = 0.4f;
  CHECK_THROWS_WITH(CloudBandInserter(params), Catch::Contains("z_min_m"));
  params = {};
  params.range_max_m = 0.0f;
  CHECK_THROWS_WITH(CloudBandInserter(params), Catch::Contains("range_max_m"));
}

TEST_CASE("frames do not interfere and the inserter adapts to a new grid size", "[mapping][cloud_insertion]") {
  CloudBandInserter inserter;
  const Pose3d T = travkit::make_pose<double>(0.01, 0.01, 0.2, 0.0, 0.0, 0.0);
  std::vector<Eigen::Vector3f> cloud = {{1.0f, 0.0f, 0.0f}};
  OccupancyGrid small(40, 40, 0.05, Pose2{-1.0, -1.0, 0.0});
  for (int k = 0; k < 3; ++k) CHECK(inserter.insert(small, cloud, T).points_ignored == 1);  // x = 1.01 is off [-1, 1)
  OccupancyGrid big(100, 100, 0.05, Pose2{-2.5, -2.5, 0.0});
  for (int k = 0; k < 2; ++k) inserter.insert(big, cloud, T);
  const auto big_cell = big.world_to_cell(1.01, 0.01);
  // Two frames, two hits (below clamp_max): each frame's stamp is its own.
  CHECK(big.log_odds_at(big_cell->x(), big_cell->y()) == Approx(2.0f * travkit::mapping::log_odds(0.85f)));
}
