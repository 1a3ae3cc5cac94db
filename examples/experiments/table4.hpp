#pragma once
// Paper 000 Table IV in the simulator: a robot drives a fixed route through
// the office (Fig. 7) and the stairs room (Fig. 8); maps are built from a
// 2D LiDAR and from a VLP-16 through PFF at three robot heights, and each
// map's traversable area is compared with the 2D map's and with the truth.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/core/angles.hpp"
#include "travkit/mapping/multi_layer_map.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/traversable_area.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sensors/vlp16.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/path.hpp"
#include "travkit/sim/scene_info.hpp"
#include "travkit/sim/vlp16_sim.hpp"

namespace travkit::experiments {

/// How the Table IV run is set up. Heights in metres, as the paper's
/// centimetres divided by 100.
struct Table4Options {
  double resolution_m = 0.05;         ///< [m] map cell side, > 0
  double scan_spacing_m = 0.25;       ///< [m] distance driven between scans, > 0
  double robot_radius_m = 0.0;        ///< [m] inflation for the traversable area, >= 0 (0: free area as in the paper)
  /// [m] radius of the robot whose reachable region is reported (reached
  /// cells, wrongly traversable area), >= 0. A real robot: with radius 0 a
  /// region can run along a 0.2 m strip no robot fits through.
  double region_radius_m = 0.2;
  float vlp16_height_m = 0.25f;       ///< [m] VLP-16 above the floor, PFF's h_f (the paper: 25 cm)
  float vlp16_resolution_deg = 0.2f;  ///< [deg] VLP-16 azimuth resolution, in [0.1, 0.4]
  float lidar2d_height_m = 0.25f;     ///< [m] 2D LiDAR scan plane, the paper's 25 cm
  std::vector<float> robot_heights_m{0.25f, 0.40f, 1.00f};  ///< h_r of the PFF maps, each > 0
  /// Keep PFF's virtual walls in a hazard layer merged into each PFF map
  /// (see mapping::mark_hits): near a stairwell the VLP-16 cannot see it.
  bool keep_stair_walls = true;
  /// PFF's stair rule as paper 000 has it: every point below the floor band
  /// votes (ground_slope_deg 0, blind_hole_depth_m = hole_depth_m, blind-zone
  /// rays vote). The default rule's 5 deg ground slope allowance cannot tell
  /// a stairwell's first steps from falling ground along the grazing rays of
  /// a VLP-16 25 cm up (docs/pff.md, "The stair rule", limits): with it the
  /// robot's map runs 1.3 m^2 into the stairwell of this route.
  bool paper_stair_rule = true;
  /// [m] only walls nearer than this, and not at PFF's fixed distance, are
  /// kept: PFF puts a wall on the last
  /// floor return before the hole, which from farther away can lie a whole
  /// ring spacing (0.3 m at 2 m, 0.5 m at 2.5 m for h_f 0.45 m) before the edge.
  float stair_wall_keep_range_m = 2.0f;
  /// [m] each kept wall is marked from PFF's wall out to this far along the
  /// beam, over the stretch between the last floor return and the edge.
  double stair_wall_depth_m = 0.15;
  /// Do not clear cells inside the VLP-16's blind zone for the band's top
  /// (see InsertionParams::clear_from_m): (h_f - h_r) / tan(15 deg) for
  /// h_r < h_f, min(h_r - h_f, blind_zone_above_m) / tan(15 deg) above.
  bool respect_blind_zone = true;
  /// [m] how far above the sensor the blind zone protects obstacles (0.3:
  /// desk and table tops for a sensor at 0.45 m, 1.1 m zone). The whole
  /// band of a 1 m robot would need 2 m, which leaves a small room unmapped.
  double blind_zone_above_m = 0.3;
  /// [m] at every stop the cells within this distance of the robot are set
  /// free: where it stands is free (mapping::clear_footprint); 0 disables.
  double footprint_radius_m = 0.2;
  bool noise = true;                  ///< seeded range noise on both sensors
  std::uint64_t seed = 1;             ///< noise seed

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0))
      throw_error("Table4Options: resolution_m = ", resolution_m, " must be finite and > 0");
    if (!(std::isfinite(scan_spacing_m) && scan_spacing_m > 0.0))
      throw_error("Table4Options: scan_spacing_m = ", scan_spacing_m, " must be finite and > 0");
    if (!(std::isfinite(robot_radius_m) && robot_radius_m >= 0.0))
      throw_error("Table4Options: robot_radius_m = ", robot_radius_m, " must be finite and >= 0");
    if (!(std::isfinite(region_radius_m) && region_radius_m >= 0.0))
      throw_error("Table4Options: region_radius_m = ", region_radius_m, " must be finite and >= 0");
    if (!(std::isfinite(blind_zone_above_m) && blind_zone_above_m >= 0.0))
      throw_error("Table4Options: blind_zone_above_m = ", blind_zone_above_m, " must be finite and >= 0");
    if (!(std::isfinite(footprint_radius_m) && footprint_radius_m >= 0.0))
      throw_error("Table4Options: footprint_radius_m = ", footprint_radius_m, " must be finite and >= 0");
    if (!(std::isfinite(lidar2d_height_m) && lidar2d_height_m >= 0.0f))
      throw_error("Table4Options: lidar2d_height_m = ", lidar2d_height_m, " must be finite and >= 0");
    if (robot_heights_m.empty()) throw_error("Table4Options: robot_heights_m is empty");
    for (const float h : robot_heights_m) {
      if (!(std::isfinite(h) && h > 0.0f)) throw_error("Table4Options: robot height ", h, " m must be finite and > 0");
    }
  }
};

/// One map of the table.
struct Table4Map {
  std::string sensor;           ///< "2d" or "pff"
  std::optional<int> h_r_cm;    ///< robot height [cm]; none for the 2D LiDAR map
  mapping::OccupancyGrid map;   ///< as built from the scans
  mapping::OccupancyGrid truth;  ///< ground truth for this robot (for "2d": a robot as tall as the LiDAR)
  double traversable_m2 = 0.0;   ///< [m^2] reachable free area of `map` from the robot start
  double ground_truth_m2 = 0.0;  ///< [m^2] the same on `truth`
  /// (2D area - this area) / 2D area x 100, the paper's "difference w.r.t.
  /// 2D map"; 0 for the 2D map itself.
  double diff_vs_2d_pct = 0.0;
  /// Row-major cells of the region of `map` a robot of radius
  /// region_radius_m reaches from the start (for pictures and hazards).
  std::vector<std::size_t> reached_cells;
  /// [m^2] the part of that region the truth calls blocked: where the map
  /// would let the robot collide or fall.
  double wrongly_traversable_m2 = 0.0;
};

/// All maps of one scene, 2D first, then PFF by robot height.
struct Table4Result {
  std::string scene;
  std::vector<Pose2> route;  ///< where the scans were taken
  std::vector<Table4Map> maps;
};

/// The fixed route of each Table IV scene [m], starting at the scene's
/// robot_start: a loop around the office's meeting table passing the low
/// tables, desks and counter; in the stairs room a loop that passes 0.5 m
/// from the stairwell's edge.
/// \throw travkit::Error for scenes other than "office" and "stairs".
[[nodiscard]] inline std::vector<Eigen::Vector2d> table4_route(const sim::SceneWithInfo& scene) {
  if (scene.name == "office") {
    return {{6.0, 3.2}, {6.0, 1.4}, {4.4, 1.4}, {3.0, 2.3}, {1.5, 3.3}, {1.5, 5.3}, {3.5, 5.3},
            {5.8, 6.0}, {7.0, 5.6}, {7.0, 3.8}, {6.0, 3.2}};
  }
  if (scene.name == "stairs") {
    return {{1.0, 2.2}, {1.0, 2.9}, {3.2, 2.9}, {4.4, 2.75}, {5.0, 1.8}, {3.3, 1.8}, {3.3, 2.9}, {1.0, 2.9}};
  }
  travkit::detail::throw_error("table4_route: no Table IV route for scene '", scene.name,
                               "' (only office and stairs)");
}

/// Table IV's measures of one map against its truth (same geometry): the
/// traversable area of each from `start` with options.robot_radius_m, the
/// cells a robot of options.region_radius_m reaches on the map, and the
/// part of those the truth calls blocked. Used by run_table4 and by the
/// other experiments scored the same way (building_floors.hpp).
[[nodiscard]] inline Table4Map score_table4_map(std::string sensor, std::optional<int> h_r_cm, mapping::OccupancyGrid map,
                                                mapping::OccupancyGrid truth, const Eigen::Vector2d& start,
                                                const Table4Options& options, mapping::TraversableAreaSolver& solver) {
  Table4Map m{std::move(sensor), h_r_cm, std::move(map), std::move(truth), 0.0, 0.0, 0.0, {}, 0.0};
  m.ground_truth_m2 = solver.solve(m.truth, start, options.robot_radius_m).area_m2;
  m.traversable_m2 = solver.solve(m.map, start, options.robot_radius_m).area_m2;
  solver.solve(m.map, start, options.region_radius_m);
  m.reached_cells = solver.reached_cells();
  const auto w = static_cast<std::size_t>(m.map.width());
  std::size_t wrong = 0;
  for (const std::size_t c : m.reached_cells) {
    if (m.truth.state(static_cast<int>(c % w), static_cast<int>(c / w)) != mapping::CellState::kFree) ++wrong;
  }
  m.wrongly_traversable_m2 = double(wrong) * m.map.resolution() * m.map.resolution();
  return m;
}

/// Runs the experiment on `scene` (office or stairs):
/// - the robot drives table4_route(scene), scanning every scan_spacing_m;
/// - 2D map: a Hokuyo UTM-30LX model at lidar2d_height_m, its scans
///   inserted at the true pose (no-return beams clear 3 m);
/// - PFF maps: one VLP-16 revolution per stop at vlp16_height_m, filtered by
///   PFF for each robot height (360 deg, stair walls on) and inserted at the
///   true pose with no clearing by no-return bins (an empty bin means "no
///   obstacle seen in the band", not "free out to 3 m"), no clearing in the
///   blind zone (respect_blind_zone) and the virtual walls kept in a hazard
///   layer (keep_stair_walls): the VLP-16's lowest ring, -15 deg, meets the
///   floor only 1.7 m out, so close to a stairwell it passes over the hole
///   and its rays would clear the wall an earlier frame put there;
/// - truth: sim::fill_ground_truth for [min_obstacle_height_m, h_r] with a
///   level floor, a cell blocked when any part of it is (3 x 3 samples); the 2D row is scored against the truth of a robot as tall
///   as the LiDAR plane, which is what a user of that map assumes;
/// - traversable area: TraversableAreaSolver from scene.robot_start with
///   robot_radius_m.
/// \throw travkit::Error when options fail validate() or for another scene.
[[nodiscard]] inline Table4Result run_table4(const sim::SceneWithInfo& scene, const Table4Options& options = {}) {
  options.validate();
  Table4Result result;
  result.scene = scene.name;
  result.route = sim::sample_path(table4_route(scene), options.scan_spacing_m);
  const mapping::OccupancyGrid empty = sim::grid_covering(scene.area, options.resolution_m, 0.5);

  // 2D LiDAR.
  sensors::Lidar2dParams lidar = sensors::hokuyo_utm30lx();
  lidar.mount_height_m = options.lidar2d_height_m;
  sim::NoiseSource lidar_noise(options.noise ? sim::RangeNoise::lidar_default() : sim::RangeNoise::none(),
                               options.seed);
  mapping::OccupancyGrid map_2d = empty;
  LaserScan scan;
  for (const Pose2& pose : result.route) {
    sim::simulate_scan(scene.scene, pose, lidar, &lidar_noise, scan);
    mapping::insert_scan(map_2d, scan, pose);
    if (options.footprint_radius_m > 0.0) mapping::clear_footprint(map_2d, pose.x, pose.y, options.footprint_radius_m);
  }

  // VLP-16 through PFF, one filter per robot height over the same clouds.
  std::vector<pff::Filter> filters;
  std::vector<mapping::OccupancyGrid> pff_maps(options.robot_heights_m.size(), empty);
  for (const float h_r : options.robot_heights_m) {
    pff::PffParams params = pff::PffParams::with_sensor_height(options.vlp16_height_m);
    params.robot_height_m = h_r;
    if (options.paper_stair_rule) {
      params.ground_slope_deg = 0.0f;
      params.blind_hole_depth_m = params.hole_depth_m;
      params.skip_blind_zone_rays = false;
    }
    filters.emplace_back(params);
  }
  sensors::Vlp16Params vlp16;
  vlp16.azimuth_resolution_deg = options.vlp16_resolution_deg;
  sim::Vlp16Simulator vlp(sensors::Vlp16Geometry::default_geometry(), vlp16,
                          options.noise ? sim::RangeNoise::lidar_default() : sim::RangeNoise::none(),
                          options.seed + 1);
  std::vector<sim::LidarPoint> cloud;
  std::vector<mapping::InsertionParams> insertion(filters.size());
  constexpr double kVlp16HalfFov = 15.0 * kPi<double> / 180.0;  // lowest and highest ring [rad]
  for (std::size_t k = 0; k < filters.size(); ++k) {
    insertion[k].no_return_clear_m = 0.0f;
    if (options.respect_blind_zone) {
      // Below the sensor the lowest ring reaches the band's top, min(h_r,
      // h_f), at (h_f - top) / tan 15; above it the highest ring reaches a
      // height h_f + a at a / tan 15, with a capped at blind_zone_above_m.
      const double h_f = double(options.vlp16_height_m), h_r = double(options.robot_heights_m[k]);
      const double below = h_f - std::min(h_r, h_f);
      const double above = std::min(std::max(h_r - h_f, 0.0), options.blind_zone_above_m);
      insertion[k].clear_from_m = static_cast<float>(std::max(below, above) / std::tan(kVlp16HalfFov));
    }
  }
  std::vector<mapping::OccupancyGrid> hazards(filters.size(), empty);
  // Walls at PFF's fixed distance say "a hole somewhere ahead, no floor seen
  // before it", not where its edge is: they are not kept.
  const float fixed_wall_m = filters.front().params().fixed_wall_distance_m;
  for (const Pose2& pose : result.route) {
    vlp.simulate(scene.scene, pose.to_pose3(double(options.vlp16_height_m)), cloud);
    for (std::size_t k = 0; k < filters.size(); ++k) {
      // The scan frame is the floor under the sensor, here the robot pose.
      const LaserScan& pff_scan = filters[k].process(cloud);
      mapping::insert_scan(pff_maps[k], pff_scan, pose, insertion[k]);
      if (options.footprint_radius_m > 0.0) mapping::clear_footprint(pff_maps[k], pose.x, pose.y, options.footprint_radius_m);
      if (options.keep_stair_walls) {
        const std::vector<std::uint32_t>& winners = filters[k].winners();
        mapping::mark_hits(hazards[k], pff_scan, pose,
                           [&](std::size_t beam) {
                             return winners[beam] == pff::BinAccumulator::kVirtualWall &&
                                    pff_scan.ranges[beam] <= options.stair_wall_keep_range_m &&
                                    std::abs(pff_scan.ranges[beam] - fixed_wall_m) > 1e-3f;
                           },
                           options.stair_wall_depth_m);
      }
    }
  }
  if (options.keep_stair_walls) {
    for (std::size_t k = 0; k < filters.size(); ++k) {
      pff_maps[k] = mapping::MultiLayerMap(std::move(pff_maps[k]), std::move(hazards[k])).navigation_layer();
    }
  }

  // Scores.
  mapping::TraversableAreaSolver solver;
  const Eigen::Vector2d start(scene.robot_start.x, scene.robot_start.y);
  const float clearance = filters.front().params().min_obstacle_height_m;
  const auto truth_for = [&](double h_r) {
    mapping::OccupancyGrid truth = empty;
    sim::GroundTruthBand band;
    band.z_low_m = double(clearance);
    band.z_high_m = h_r;
    sim::fill_ground_truth(scene.scene, scene.area, band, truth);
    return truth;
  };
  result.maps.push_back(score_table4_map("2d", std::nullopt, std::move(map_2d),
                                          truth_for(double(options.lidar2d_height_m)), start, options, solver));
  const double area_2d = result.maps.front().traversable_m2;
  for (std::size_t k = 0; k < filters.size(); ++k) {
    const double h_r = double(options.robot_heights_m[k]);
    Table4Map m = score_table4_map("pff", static_cast<int>(std::lround(h_r * 100.0)), std::move(pff_maps[k]),
                                   truth_for(h_r), start, options, solver);
    m.diff_vs_2d_pct = area_2d > 0.0 ? (area_2d - m.traversable_m2) / area_2d * 100.0 : 0.0;
    result.maps.push_back(std::move(m));
  }
  return result;
}

}  // namespace travkit::experiments
