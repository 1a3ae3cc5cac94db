#include "travkit/mapping/stepper_slice_map.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/stepper_lidar_sim.hpp"

using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;
using travkit::mapping::SliceParams;
using travkit::mapping::StepperSliceMapper;
using travkit::sensors::StepperLidar;
using travkit::sensors::StepperLidarParams;
using travkit::sensors::StepperReading;

namespace {

StepperLidarParams small_scanner() {
  StepperLidarParams p;
  p.azimuth_steps = 200;  // 0.9 deg columns over 180 deg
  p.elevation_steps = 100;
  return p;
}

}  // namespace

TEST_CASE("tabulated conversion equals StepperLidar::to_cartesian bit for bit", "[mapping][stepper]") {
  const StepperLidar lidar(small_scanner());
  StepperSliceMapper mapper(lidar);
  std::vector<StepperReading> readings;
  for (std::uint32_t a = 0; a < 200; a += 7) {
    for (std::uint32_t e = 0; e < 100; e += 3) readings.push_back({a, e, 0.5f + 0.01f * float(a + e)});
  }
  // Error readings and steps outside the sweep are dropped.
  readings.push_back({0, 0, 0.0f});
  readings.push_back({0, 0, std::numeric_limits<float>::quiet_NaN()});
  readings.push_back({200, 0, 2.0f});
  readings.push_back({0, 100, 2.0f});
  const std::size_t n = mapper.to_points(readings.data(), readings.size());
  REQUIRE(n == readings.size() - 4);
  const std::vector<Eigen::Vector3f>& points = mapper.converted();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f expected = lidar.to_cartesian(readings[k]);
    CHECK(points[k] == expected);
  }
}

TEST_CASE("the paper's room scan gives a 0.9 m slice map that matches the scene", "[mapping][stepper]") {
  // The office at 800 x 400 steps: 320,000 readings from 0.95 m, as paper
  // 004, from the west side looking east over the 180 deg sweep.
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const StepperLidar lidar(StepperLidarParams{});
  const travkit::Pose3d T_map_sensor = travkit::make_pose<double>(1.0, 4.0, 0.95, 0.0, 0.0, 0.0);
  std::vector<StepperReading> readings;
  travkit::sim::simulate_stepper_scan(office.scene, T_map_sensor, lidar, nullptr, readings);
  REQUIRE(readings.size() == 320000u);

  StepperSliceMapper mapper(lidar);
  // One scan makes the map, so one miss must make a cell free.
  travkit::mapping::LogOddsParams one_shot;
  one_shot.miss = 0.15f;
  OccupancyGrid map = travkit::sim::grid_covering(office.area, 0.05, 0.5, one_shot);
  const auto stats = mapper.build(readings, T_map_sensor, map);
  CHECK(stats.readings == 320000u);
  CHECK(stats.valid_readings > 250000u);
  CHECK(stats.points > 1000u);
  CHECK(stats.points + stats.duplicates < stats.valid_readings / 10);  // the slice is a few percent of the scan
  CHECK(stats.insertion.obstacle_cells > 100u);

  // Quantising only the slice candidates gives the map of quantising all first.
  travkit::mapping::PointQuantiser all;
  all.quantise(mapper.converted());
  travkit::mapping::CloudBandInserter inserter(SliceParams{}.band());
  OccupancyGrid reference = travkit::sim::grid_covering(office.area, 0.05, 0.5, one_shot);
  inserter.insert(reference, all.positions(), T_map_sensor);
  std::size_t differ = 0;
  for (int j = 0; j < map.height(); ++j)
    for (int i = 0; i < map.width(); ++i) differ += map.log_odds_at(i, j) != reference.log_odds_at(i, j);
  CHECK(differ == 0);

  // Ground truth: the slice 0.875-0.925 m of the scene itself.
  OccupancyGrid truth = travkit::sim::grid_covering(office.area, 0.05, 0.5);
  travkit::sim::GroundTruthBand band;
  band.z_low_m = 0.875;
  band.z_high_m = 0.925;
  band.require_level_floor = false;
  band.samples_per_side = 1;
  travkit::sim::fill_ground_truth(office.scene, office.area, band, truth);
  // A slice cell holding any part of a solid is occupied (3 x 3 samples),
  // walls included: the room's walls stand just outside its area.
  OccupancyGrid touched = travkit::sim::grid_covering(office.area, 0.05, 0.5);
  band.samples_per_side = 3;
  const travkit::sim::Rect with_walls{office.area.x_min - 0.1, office.area.x_max + 0.1, office.area.y_min - 0.1,
                                      office.area.y_max + 0.1};
  travkit::sim::fill_ground_truth(office.scene, with_walls, band, touched);
  std::size_t known = 0, agree = 0, occupied = 0, occupied_near_truth = 0;
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      const CellState s = map.state(i, j);
      if (s == CellState::kUnknown || truth.state(i, j) == CellState::kUnknown) continue;
      ++known;
      agree += s == truth.state(i, j);
      if (s != CellState::kOccupied) continue;
      ++occupied;
      bool near = false;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          near = near || (touched.contains(i + di, j + dj) && touched.state(i + di, j + dj) == CellState::kOccupied);
      occupied_near_truth += near;
    }
  }
  INFO("known " << known << " agree " << agree << " occupied " << occupied << " near " << occupied_near_truth);
  CHECK(known > 5000u);
  CHECK(double(agree) / double(known) > 0.95);
  CHECK(double(occupied_near_truth) / double(occupied) > 0.97);
}

TEST_CASE("slice params are validated", "[mapping][stepper]") {
  const StepperLidar lidar(small_scanner());
  SliceParams p;
  p.thickness_m = 0.0f;
  CHECK_THROWS_WITH(StepperSliceMapper(lidar, p), Catch::Contains("thickness_m"));
  p = {};
  p.height_m = std::numeric_limits<float>::infinity();
  CHECK_THROWS_WITH(StepperSliceMapper(lidar, p), Catch::Contains("height_m"));
  p = {};
  p.scale = 0.5;
  CHECK_THROWS_WITH(StepperSliceMapper(lidar, p), Catch::Contains("scale"));
  p = {};
  p.range_max_m = -1.0f;
  CHECK_THROWS_WITH(StepperSliceMapper(lidar, p), Catch::Contains("range_max_m"));
}
