#include "travkit/mapping/multi_layer_map.hpp"

#include <catch2/catch.hpp>

#include "travkit/mapping/traversable_area.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::MultiLayerMap;
using travkit::mapping::OccupancyGrid;

namespace {

LaserScan one_beam(float range_m) {
  LaserScan scan;
  scan.angle_increment = 0.01f;
  scan.range_min = 0.05f;
  scan.range_max = 5.0f;
  scan.ranges = {range_m};
  return scan;
}

}  // namespace

TEST_CASE("both layers updated with the same pose; merge keeps depth-only obstacles", "[mapping][multilayer]") {
  MultiLayerMap map(10, 10, 0.1);
  const Pose2 T_map_sensor{0.05, 0.55, 0.0};  // cell (0, 5), beam along +x in row 5
  // The LiDAR sees the wall at x = 0.95 m (cell 9) over a low box; the
  // 3D sensor sees the box at x = 0.55 m (cell 5). Four scans make misses free.
  for (int k = 0; k < 4; ++k) {
    map.insert_lidar(one_beam(0.9f), T_map_sensor);
    map.insert_depth(one_beam(0.5f), T_map_sensor);
  }
  const auto& lidar = map.lidar_layer();
  const auto& depth = map.depth_layer();
  REQUIRE(lidar.state(5, 5) == CellState::kFree);
  REQUIRE(depth.state(5, 5) == CellState::kOccupied);
  REQUIRE(depth.state(7, 5) == CellState::kUnknown);

  const OccupancyGrid nav = map.navigation_layer();
  CHECK(nav.state(5, 5) == CellState::kOccupied);  // box seen only by the depth layer
  CHECK(nav.state(2, 5) == CellState::kFree);      // free in both
  CHECK(nav.state(7, 5) == CellState::kFree);      // free in lidar, unknown in depth
  CHECK(nav.state(9, 5) == CellState::kOccupied);  // wall seen only by the lidar
  CHECK(nav.state(0, 0) == CellState::kUnknown);   // seen by neither
  CHECK_FALSE(nav.observed(0, 0));
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) CHECK(nav.state(i, j) == map.navigation_state(i, j));

  // Table IV in miniature: the 2D-only map overstates the traversable area.
  const Eigen::Vector2d robot(0.15, 0.55);
  CHECK(travkit::mapping::traversable_area(lidar, robot, 0.0).cells == 9);
  CHECK(travkit::mapping::traversable_area(nav, robot, 0.0).cells == 5);
}

TEST_CASE("merge rule cell by cell", "[mapping][multilayer]") {
  OccupancyGrid lidar(4, 1, 0.1), depth(4, 1, 0.1);
  lidar.set_probability(0, 0, 0.95f);  // occupied in lidar, free in depth
  depth.set_probability(0, 0, 0.05f);
  lidar.set_probability(1, 0, 0.05f);  // free in lidar, occupied in depth
  depth.set_probability(1, 0, 0.95f);
  depth.set_probability(2, 0, 0.05f);  // unknown in lidar, free in depth
  lidar.set_probability(3, 0, 0.5f);   // observed but between thresholds in both
  depth.set_probability(3, 0, 0.5f);
  const MultiLayerMap map(lidar, depth);
  CHECK(map.navigation_state(0, 0) == CellState::kOccupied);
  CHECK(map.navigation_state(1, 0) == CellState::kOccupied);
  CHECK(map.navigation_state(2, 0) == CellState::kFree);
  CHECK(map.navigation_state(3, 0) == CellState::kUnknown);
}

TEST_CASE("write_navigation_layer reuses a caller's grid", "[mapping][multilayer]") {
  OccupancyGrid lidar(3, 1, 0.1), depth(3, 1, 0.1);
  lidar.set_probability(0, 0, 0.05f);
  depth.set_probability(1, 0, 0.95f);
  const MultiLayerMap map(lidar, depth);
  OccupancyGrid out(3, 1, 0.1);
  out.set_probability(2, 0, 0.95f);  // stale obstacle from an earlier merge
  map.write_navigation_layer(out);
  CHECK(out.state(0, 0) == CellState::kFree);
  CHECK(out.state(1, 0) == CellState::kOccupied);
  CHECK(out.state(2, 0) == CellState::kUnknown);  // observed, but set between the thresholds

  OccupancyGrid wrong(4, 1, 0.1);
  CHECK_THROWS_WITH(map.write_navigation_layer(wrong), Catch::Contains("size"));
}

TEST_CASE("layers must share geometry", "[mapping][multilayer]") {
  const OccupancyGrid base(5, 4, 0.1, Pose2{1.0, 2.0, 0.5});
  CHECK_NOTHROW(MultiLayerMap(base, OccupancyGrid(5, 4, 0.1, Pose2{1.0, 2.0, 0.5})));
  CHECK_THROWS_WITH(MultiLayerMap(base, OccupancyGrid(4, 4, 0.1, Pose2{1.0, 2.0, 0.5})),
                    Catch::Contains("same size"));
  CHECK_THROWS_AS(MultiLayerMap(base, OccupancyGrid(5, 5, 0.1, Pose2{1.0, 2.0, 0.5})), travkit::Error);
  CHECK_THROWS_AS(MultiLayerMap(base, OccupancyGrid(5, 4, 0.05, Pose2{1.0, 2.0, 0.5})), travkit::Error);
  CHECK_THROWS_AS(MultiLayerMap(base, OccupancyGrid(5, 4, 0.1, Pose2{1.0, 2.0, 0.0})), travkit::Error);
  CHECK_THROWS_AS(MultiLayerMap(0, 4, 0.1), travkit::Error);

  const MultiLayerMap map(8, 6, 0.05, Pose2{-1.0, 0.5, 0.2});
  CHECK(travkit::mapping::same_geometry(map.lidar_layer(), map.depth_layer()));
  CHECK(map.depth_layer().width() == 8);
  CHECK(map.depth_layer().origin().yaw == 0.2);
}
