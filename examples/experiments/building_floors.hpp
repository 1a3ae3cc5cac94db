#pragma once
// Paper 001 Sec. V-E and VI in the simulator: a walk through the simulated
// building (sim/building_route.hpp) with a barometer and the 2D LiDAR of the
// auto-mapping loop. The pressure goes through BarometricFloorEstimator,
// its estimates and the planar poses into FloorMapSet, and the scans into
// the current floor's grid by FloorMapSet::insert_scan. The planar pose is
// the route's true pose: the stand-in for odometry or SLAM that carries x, y
// over the stairs, which FloorMapSet assumes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/floors/floor_estimator_params.hpp"
#include "travkit/mapping/floor_map_set.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_plan.hpp"
#include "travkit/sim/building_route.hpp"
#include "travkit/sim/exploration/sim_exploration_config.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"

namespace travkit::experiments {

/// How the building is mapped.
struct BuildingFloorsOptions {
  /// The auto-mapping loop's scanner (360 deg at 0.5 deg, 0.15-8 m, 0.25 m up).
  sensors::Lidar2dParams lidar = exploration::low_cost_lidar();
  sim::RangeNoise noise{true, 0.01, 0.0, 0.005};  ///< the auto-mapping loop's range noise
  double scan_period_s = 0.5;   ///< [s] one scan inserted this often (the scanner runs faster), in [0.01, 10]
  double resolution_m = 0.05;   ///< [m] every floor's cell side, in [0.01, 1]
  double map_margin_m = 1.0;    ///< [m] each floor's grid covers the building plus this, in [0, 10]
  floors::FloorEstimatorParams estimator;  ///< the barometric floor estimator, defaults as documented
  mapping::InsertionParams insertion;      ///< scan insertion rules
  /// Also insert every scan the set takes into one grid for all floors:
  /// the building mapped without telling floors apart, the baseline the
  /// tests show the failure on.
  bool single_grid = true;
  std::uint64_t seed = 1;  ///< range noise seed

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using travkit::detail::throw_error;
    lidar.validate();
    noise.validate();
    insertion.validate();
    if (!(scan_period_s >= 0.01 && scan_period_s <= 10.0)) {
      throw_error("BuildingFloorsOptions: scan_period_s = ", scan_period_s, " must be in [0.01, 10]");
    }
    if (!(resolution_m >= 0.01 && resolution_m <= 1.0)) {
      throw_error("BuildingFloorsOptions: resolution_m = ", resolution_m, " must be in [0.01, 1]");
    }
    if (!(map_margin_m >= 0.0 && map_margin_m <= 10.0)) {
      throw_error("BuildingFloorsOptions: map_margin_m = ", map_margin_m, " must be in [0, 10]");
    }
  }

  /// The geometry every floor's grid gets: the building's interior plus the margin.
  [[nodiscard]] mapping::FloorMapSetParams map_params() const {
    const sim::Rect a = sim::BuildingPlan::interior();
    mapping::FloorMapSetParams p;
    p.resolution_m = resolution_m;
    p.width_cells = static_cast<int>(std::ceil((a.width() + 2.0 * map_margin_m) / resolution_m - 1e-9));
    p.height_cells = static_cast<int>(std::ceil((a.height() + 2.0 * map_margin_m) / resolution_m - 1e-9));
    p.origin = {a.x_min - map_margin_m, a.y_min - map_margin_m, 0.0};
    return p;
  }
};

/// What the run built.
struct BuildingFloorsRun {
  mapping::FloorMapSet maps;
  mapping::OccupancyGrid single_grid;  ///< every scan maps took, in one grid (BuildingFloorsOptions::single_grid)
  std::vector<floors::FloorTransition> reported;  ///< the estimator's transitions, finish()'s included
  std::size_t pressure_samples = 0;
  std::size_t scans = 0;  ///< scans simulated (inserted or refused: maps.stats())
};

/// Walks `route` through `building`: every pressure sample goes to the
/// estimator and, with the pose at its time, to FloorMapSet::update; every
/// scan_period_s a scan is cast into the scene of the level nearest the
/// true height (at the sensor's height above that floor: on the stairs the
/// floor it is closer to) and given to FloorMapSet::insert_scan at the true
/// pose, which refuses it between floors. At the end the estimator's
/// finish() goes to FloorMapSet::finish.
/// \throw travkit::Error when options fail validate().
[[nodiscard]] inline BuildingFloorsRun run_building_floors(const sim::Building& building, const sim::BuildingRoute& route,
                                                           const BuildingFloorsOptions& options = {}) {
  options.validate();
  const mapping::FloorMapSetParams params = options.map_params();
  BuildingFloorsRun run{mapping::FloorMapSet(params),
                        mapping::OccupancyGrid(options.single_grid ? params.width_cells : 1,
                                               options.single_grid ? params.height_cells : 1, params.resolution_m,
                                               params.origin, params.log_odds),
                        {}, 0, 0};
  floors::BarometricFloorEstimator estimator(options.estimator);
  sim::NoiseSource noise(options.noise, options.seed);
  LaserScan scan;
  const auto scan_at = [&](double t_s) {
    const Pose2 pose = route.pose_at(t_s);
    const int level = route.nearest_level(t_s);
    const double above_floor = route.height_at(t_s) - route.level_heights_m[static_cast<std::size_t>(level)];
    const Pose3d T_floor_sensor = pose.to_pose3(above_floor + double(options.lidar.mount_height_m));
    sim::simulate_scan(building.floors[static_cast<std::size_t>(level)].scene, T_floor_sensor, options.lidar, &noise,
                       scan);
    scan.stamp = t_s;
    ++run.scans;
    if (run.maps.insert_scan(scan, pose, options.insertion) && options.single_grid) {
      mapping::insert_scan(run.single_grid, scan, pose, options.insertion);
    }
  };
  double next_scan_s = 0.0;
  for (const sim::TimedValue& sample : route.trace.pressure) {
    for (; next_scan_s <= sample.t_s; next_scan_s += options.scan_period_s) scan_at(next_scan_s);
    const floors::FloorEstimate estimate = estimator.update(sample.t_s, sample.value);
    if (estimate.transition) run.reported.push_back(*estimate.transition);
    run.maps.update(sample.t_s, estimate, route.pose_at(sample.t_s));
    ++run.pressure_samples;
  }
  for (; next_scan_s < route.duration_s(); next_scan_s += options.scan_period_s) scan_at(next_scan_s);
  const std::optional<floors::FloorTransition> last = estimator.finish();
  if (last) run.reported.push_back(*last);
  run.maps.finish(last);
  return run;
}

}  // namespace travkit::experiments
