#include "travkit/sim/ground_truth_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "travkit/sim/furniture.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/scene_info.hpp"

using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;
using travkit::sim::GroundTruthBand;
using travkit::sim::Rect;

namespace {

std::size_t count(const OccupancyGrid& g, CellState s) {
  std::size_t n = 0;
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) n += g.state(i, j) == s;
  return n;
}

}  // namespace

TEST_CASE("centre sampling reproduces free_floor_area; corner sampling blocks any touched cell", "[sim][truth]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  OccupancyGrid grid = travkit::sim::grid_covering(office.area, 0.05, 0.5);
  CHECK(grid.width() == 200);
  CHECK(grid.height() == 180);
  GroundTruthBand band;
  band.z_low_m = 0.01;
  band.z_high_m = 0.40;
  band.samples_per_side = 1;
  travkit::sim::fill_ground_truth(office.scene, office.area, band, grid);
  const double centre_free = double(count(grid, CellState::kFree)) * 0.05 * 0.05;
  // The same lattice of centres, computed from another origin: furniture
  // edges placed exactly on a centre (x.x25, x.x75) may fall either way by
  // rounding, a few dozen cells of 28,000.
  CHECK(centre_free == Approx(travkit::sim::free_floor_area(office.scene, office.area, 0.01, 0.40)).margin(0.15));
  // Cells outside the scored area stay unknown.
  CHECK(grid.state(0, 0) == CellState::kUnknown);

  band.samples_per_side = 3;
  OccupancyGrid strict = travkit::sim::grid_covering(office.area, 0.05, 0.5);
  travkit::sim::fill_ground_truth(office.scene, office.area, band, strict);
  const std::size_t strict_free = count(strict, CellState::kFree);
  CHECK(double(strict_free) * 0.0025 < centre_free);
  CHECK(double(strict_free) * 0.0025 > centre_free - 2.0);  // a half-cell ring around ~50 m of outline
}

TEST_CASE("a 4 cm leg between cell centres is caught by 3 x 3 samples only", "[sim][truth]") {
  travkit::sim::Scene scene;
  scene.add_plane({0.0, {}});
  // A square leg 0.04 m wide centred on the corner (0.05, 0.05) of four 5 cm
  // cells: it covers none of their centres (0.025, 0.075).
  travkit::sim::add_block(scene, "leg", {0.05, 0.05}, {0.04, 0.04, 0.7});
  const Rect area{0.0, 0.1, 0.0, 0.1};
  OccupancyGrid one(2, 2, 0.05), three(2, 2, 0.05);
  GroundTruthBand band;
  band.samples_per_side = 1;
  travkit::sim::fill_ground_truth(scene, area, band, one);
  band.samples_per_side = 3;
  travkit::sim::fill_ground_truth(scene, area, band, three);
  CHECK(count(one, CellState::kOccupied) == 0);
  CHECK(count(three, CellState::kOccupied) == 4);
}

TEST_CASE("stairwells are blocked only when a level floor is required", "[sim][truth]") {
  const travkit::sim::SceneWithInfo stairs = travkit::sim::stairs_scene();
  OccupancyGrid level = travkit::sim::grid_covering(stairs.area, 0.05, 0.0);
  OccupancyGrid lidar = level;
  GroundTruthBand band;
  band.z_low_m = 0.25;
  band.z_high_m = 0.25;
  travkit::sim::fill_ground_truth(stairs.scene, stairs.area, band, level);
  band.require_level_floor = false;
  travkit::sim::fill_ground_truth(stairs.scene, stairs.area, band, lidar);
  const auto in_well = level.world_to_cell(4.4, 0.65);
  CHECK(level.state(in_well->x(), in_well->y()) == CellState::kOccupied);
  CHECK(lidar.state(in_well->x(), in_well->y()) == CellState::kFree);
}

TEST_CASE("lidar_truth_map covers the room and its walls at the LiDAR's height", "[sim][truth]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = travkit::sim::lidar_truth_map(office.scene, office.area, 0.25);
  CHECK(map.resolution() == 0.05);
  CHECK(map.width() == static_cast<int>(std::lround((office.area.width() + 0.2) / 0.05)));
  CHECK(map.height() == static_cast<int>(std::lround((office.area.height() + 0.2) / 0.05)));
  // The walls stand in the 10 cm ring, so the first cell inside the grid is
  // occupied; the robot's start is free; nothing is left unknown.
  CHECK(map.state(0, map.height() / 2) == CellState::kOccupied);
  const auto start = map.world_to_cell(office.robot_start.x, office.robot_start.y);
  REQUIRE(start);
  CHECK(map.state(start->x(), start->y()) == CellState::kFree);
  CHECK(count(map, CellState::kUnknown) == 0);
  // At a height above every piece of furniture only the walls remain.
  const OccupancyGrid high = travkit::sim::lidar_truth_map(office.scene, office.area, 1.9);
  CHECK(count(high, CellState::kOccupied) < count(map, CellState::kOccupied));
}

TEST_CASE("bands and grid sizes are validated", "[sim][truth]") {
  GroundTruthBand band;
  band.z_low_m = 1.0;
  band.z_high_m = 0.5;
  OccupancyGrid g(2, 2, 0.05);
  const travkit::sim::Scene scene;
  CHECK_THROWS_WITH(travkit::sim::fill_ground_truth(scene, Rect{0, 1, 0, 1}, band, g), Catch::Contains("z_low_m"));
  band = {};
  band.samples_per_side = 0;
  CHECK_THROWS_WITH(travkit::sim::fill_ground_truth(scene, Rect{0, 1, 0, 1}, band, g),
                    Catch::Contains("samples_per_side"));
  CHECK_THROWS_WITH(travkit::sim::grid_covering(Rect{0, 1, 0, 1}, 0.0, 0.0), Catch::Contains("resolution_m"));
  CHECK_THROWS_WITH(travkit::sim::grid_covering(Rect{0, 1, 0, 1}, 0.05, -1.0), Catch::Contains("margin_m"));
  CHECK_THROWS_WITH(travkit::sim::grid_covering(Rect{0, 1e9, 0, 1e9}, 0.05, 0.0), Catch::Contains("cells"));
}
