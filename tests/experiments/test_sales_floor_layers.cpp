#include "experiments/sales_floor_layers.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "travkit/sim/sales_floor_scene.hpp"

using travkit::experiments::ObstacleRow;
using travkit::experiments::run_sales_floor_layers;
using travkit::experiments::SalesFloorOptions;
using travkit::experiments::SalesFloorResult;

namespace {

// A 320 x 240 camera every 0.4 m keeps the run near a second; the demo
// runs the full 640 x 480 every 0.2 m.
const SalesFloorResult& result() {
  static const SalesFloorResult r = [] {
    SalesFloorOptions options;
    options.camera_decimation = 2;
    options.scan_spacing_m = 0.4;
    return run_sales_floor_layers(travkit::sim::sales_floor_scene(), options);
  }();
  return r;
}

const ObstacleRow& row(const std::string& name) {
  for (const ObstacleRow& r : result().obstacles) {
    if (r.name == name) return r;
  }
  FAIL("no obstacle " << name);
  throw;  // unreachable: FAIL throws
}

}  // namespace

TEST_CASE("sales floor: the navigation layer holds the tables and racks the LiDAR layer misses",
          "[experiments][sales_floor]") {
  REQUIRE(result().obstacles.size() == travkit::experiments::sales_floor_obstacles().size());
  // Obstacles the camera faces along the route (rack_6 lies behind rack_5 from every stop).
  for (const char* name : {"lingerie_table", "controller_table", "rack_1", "rack_2", "rack_3", "rack_4", "rack_5",
                           "island_rack", "seating_coffee_table"}) {
    const ObstacleRow& r = row(name);
    INFO(name << ": outline lidar " << r.lidar.outline_fraction << " navigation " << r.navigation.outline_fraction
              << ", drivable lidar " << r.lidar.drivable_fraction << " navigation " << r.navigation.drivable_fraction
              << ", navigation position error " << r.navigation.position_error_m << " m");
    CHECK(r.lidar.outline_fraction < 0.4);       // legs and feet only
    CHECK(r.navigation.outline_fraction > 0.4);  // the top or the garments, on the sides seen
    CHECK(r.navigation.outline_fraction > r.lidar.outline_fraction + 0.3);
    CHECK(r.navigation.drivable_fraction < r.lidar.drivable_fraction);
    CHECK(r.navigation.detected);
    CHECK(r.navigation.position_error_m < 0.15);
  }
  // A solid shelf is in both layers alike, and keeps the robot out in both.
  const ObstacleRow& shelf = row("wooden_shelf");
  CHECK(shelf.lidar.outline_fraction > 0.9);
  CHECK(shelf.navigation.outline_fraction > 0.9);
  CHECK(shelf.lidar.drivable_fraction == 0.0);
  CHECK(shelf.navigation.position_error_m < 0.1);
}

TEST_CASE("sales floor: the layers share one geometry and the merge is occupied-wins", "[experiments][sales_floor]") {
  const SalesFloorResult& r = result();
  const auto& lidar = r.layers.lidar_layer();
  const auto& depth = r.layers.depth_layer();
  std::size_t only_depth = 0;
  for (int j = 0; j < lidar.height(); ++j) {
    for (int i = 0; i < lidar.width(); ++i) {
      const bool occupied = lidar.state(i, j) == travkit::mapping::CellState::kOccupied ||
                            depth.state(i, j) == travkit::mapping::CellState::kOccupied;
      CHECK((r.navigation.state(i, j) == travkit::mapping::CellState::kOccupied) == occupied);
      only_depth += depth.state(i, j) == travkit::mapping::CellState::kOccupied &&
                    lidar.state(i, j) == travkit::mapping::CellState::kFree;
    }
  }
  CHECK(only_depth > 100);  // obstacles the LiDAR swept as free
}

TEST_CASE("sales floor options are validated", "[experiments][sales_floor]") {
  SalesFloorOptions bad;
  bad.camera_decimation = 3;
  CHECK_THROWS_WITH(run_sales_floor_layers(travkit::sim::sales_floor_scene(), bad),
                    Catch::Contains("camera_decimation"));
  bad = {};
  bad.camera_pitch_deg = 90.0f;
  CHECK_THROWS_WITH(run_sales_floor_layers(travkit::sim::sales_floor_scene(), bad), Catch::Contains("camera_pitch_deg"));
}
