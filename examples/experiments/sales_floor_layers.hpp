#pragma once
// Paper 003 Sec. 4.3-4.4 in the simulator: a robot with a 2D LiDAR and a
// depth camera maps the 17 m x 12 m mock sales floor into a multi-layer map;
// the navigation layer holds the tables and clothes racks the LiDAR layer
// misses, and each obstacle's position in each layer is scored against the
// scene as the paper's Table 3 does.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/multi_layer_map.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/traversable_area.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/depth_camera_sim.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/path.hpp"
#include "travkit/sim/scene_info.hpp"

namespace travkit::experiments {

/// Set-up of the run: a 2D LiDAR low on the robot and a Kinect-class depth
/// camera higher up, pitched down, both at the pose the LiDAR's SLAM would
/// give (here the true one).
struct SalesFloorOptions {
  double resolution_m = 0.05;        ///< [m] map cell side, > 0
  double scan_spacing_m = 0.2;       ///< [m] between scans along the route, > 0
  float lidar_height_m = 0.25f;      ///< [m] 2D LiDAR scan plane
  float camera_height_m = 0.80f;     ///< [m] depth camera above the floor
  float camera_pitch_deg = 15.0f;    ///< [deg] camera pitched down
  float robot_height_m = 1.20f;      ///< [m] h_r of the robot (an RFID inventory robot with its antennas)
  float camera_blind_m = 1.0f;       ///< [m] the depth layer does not clear nearer cells (band below the view)
  /// Depth image decimation: 1 = the Kinect's 640 x 480, 2 = 320 x 240
  /// (the same field of view; tests use it, the picture does not need it).
  std::uint32_t camera_decimation = 1;
  double robot_radius_m = 0.25;      ///< [m] robot radius for the drivable share of a footprint, >= 0
  bool noise = true;                 ///< seeded range noise on both sensors
  std::uint64_t seed = 1;            ///< noise seed

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0))
      throw_error("SalesFloorOptions: resolution_m = ", resolution_m, " must be finite and > 0");
    if (!(std::isfinite(scan_spacing_m) && scan_spacing_m > 0.0))
      throw_error("SalesFloorOptions: scan_spacing_m = ", scan_spacing_m, " must be finite and > 0");
    if (!(std::isfinite(camera_pitch_deg) && std::abs(camera_pitch_deg) < 80.0f))
      throw_error("SalesFloorOptions: camera_pitch_deg = ", camera_pitch_deg, " must be finite and in (-80, 80)");
    if (camera_decimation != 1 && camera_decimation != 2 && camera_decimation != 4)
      throw_error("SalesFloorOptions: camera_decimation = ", camera_decimation, " must be 1, 2 or 4");
    if (!(std::isfinite(robot_radius_m) && robot_radius_m >= 0.0))
      throw_error("SalesFloorOptions: robot_radius_m = ", robot_radius_m, " must be finite and >= 0");
    if (!(std::isfinite(camera_blind_m) && camera_blind_m >= 0.0f))
      throw_error("SalesFloorOptions: camera_blind_m = ", camera_blind_m, " must be finite and >= 0");
  }
};

/// How one named obstacle shows in one layer. Cells are attributed to the
/// obstacle when they are occupied and lie within 0.3 m of its footprint.
struct ObstacleScore {
  bool detected = false;              ///< at least one attributed cell
  double position_error_m = 0.0;      ///< distance between the attributed cells' box centre and the footprint's
  double size_error_pct = 0.0;        ///< |attributed box area - footprint area| / footprint area x 100
  /// Share of the footprint's outline (cells within one cell of its border)
  /// with an occupied cell within one cell: near 1 when the obstacle is
  /// mapped all round, small when only its legs are.
  double outline_fraction = 0.0;
  /// Share of the footprint's cells a robot of SalesFloorOptions::robot_radius_m
  /// can reach on this layer: 0 when the obstacle keeps it out.
  double drivable_fraction = 0.0;
};

/// One obstacle in both layers.
struct ObstacleRow {
  std::string name;
  Eigen::AlignedBox2d footprint;  ///< [m] the union of its parts' boxes, as seen from above
  ObstacleScore lidar;            ///< the LiDAR layer
  ObstacleScore navigation;       ///< the merged navigation layer
};

struct SalesFloorResult {
  std::vector<Pose2> route;
  mapping::MultiLayerMap layers;
  mapping::OccupancyGrid navigation;
  std::vector<ObstacleRow> obstacles;
};

/// The fixed route [m]: a loop through the aisles from the entrance (1, 6).
[[nodiscard]] inline std::vector<Eigen::Vector2d> sales_floor_route() {
  return {{1.0, 6.0},  {1.0, 1.5},  {4.7, 1.5},  {4.7, 4.6}, {10.0, 4.4}, {13.5, 2.6}, {15.8, 2.6},
          {15.8, 8.0}, {13.0, 7.6}, {9.8, 7.9},  {7.5, 9.8}, {1.6, 9.8},  {1.0, 6.0}};
}

/// The obstacles the run scores, named as in sim::sales_floor_scene.
[[nodiscard]] inline std::vector<std::string> sales_floor_obstacles() {
  return {"lingerie_table", "controller_table", "rack_1", "rack_2", "rack_3", "rack_4",
          "rack_5", "rack_6", "island_rack", "wooden_shelf", "shoe_rack", "seating_coffee_table"};
}

namespace detail {

// The 2D pose of a scan whose frame has the base's axes and its origin at
// the base point (x, y) of the sensor.
inline Pose2 scan_pose(const Pose2& robot, const Eigen::Vector2d& sensor_in_base) {
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  return {robot.x + c * sensor_in_base.x() - s * sensor_in_base.y(),
          robot.y + s * sensor_in_base.x() + c * sensor_in_base.y(), robot.yaw};
}

inline ObstacleScore score_obstacle(const mapping::OccupancyGrid& layer, const Eigen::AlignedBox2d& footprint,
                                    const std::vector<std::uint8_t>& reached) {
  ObstacleScore score;
  Eigen::AlignedBox2d found;
  const double margin = 0.3;
  std::size_t inside = 0, drivable = 0, outline = 0, outline_seen = 0;
  const double res = layer.resolution();
  const auto occupied_near = [&](int i, int j) {
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (layer.contains(i + di, j + dj) && layer.state(i + di, j + dj) == mapping::CellState::kOccupied) return true;
    return false;
  };
  for (int j = 0; j < layer.height(); ++j) {
    for (int i = 0; i < layer.width(); ++i) {
      const Eigen::Vector2d c = layer.cell_center(i, j);
      if (footprint.contains(c)) {
        ++inside;
        drivable += reached[std::size_t(j) * std::size_t(layer.width()) + std::size_t(i)];
      }
      // Signed distance to the border: within one cell either side.
      const Eigen::Vector2d to_min = c - footprint.min(), to_max = footprint.max() - c;
      const double inner = std::min({to_min.x(), to_min.y(), to_max.x(), to_max.y()});
      const double border = footprint.contains(c) ? inner : footprint.exteriorDistance(c);
      if (border <= res) {
        ++outline;
        outline_seen += occupied_near(i, j);
      }
      if (layer.state(i, j) != mapping::CellState::kOccupied) continue;
      if (footprint.exteriorDistance(c) > margin) continue;
      const Eigen::Vector2d half = Eigen::Vector2d::Constant(0.5 * layer.resolution());
      found.extend(c - half);
      found.extend(c + half);
    }
  }
  score.detected = !found.isEmpty();
  score.drivable_fraction = inside == 0 ? 0.0 : double(drivable) / double(inside);
  score.outline_fraction = outline == 0 ? 0.0 : double(outline_seen) / double(outline);
  if (score.detected) {
    score.position_error_m = (found.center() - footprint.center()).norm();
    const double area = footprint.volume();
    score.size_error_pct = area > 0.0 ? std::abs(found.volume() - area) / area * 100.0 : 0.0;
  }
  return score;
}

}  // namespace detail

/// Runs the experiment: along sales_floor_route() every scan_spacing_m, a
/// Hokuyo-class 2D LiDAR scan goes into the LiDAR layer and a Kinect depth
/// image, flattened by PFF's DepthImageFilter (h_r = robot_height_m), into
/// the 3D-sensor layer, both at the same pose (MultiLayerMap). The depth
/// layer clears nothing nearer than camera_blind_m and nothing along
/// no-return bins: the camera's view starts a metre out. Obstacles are
/// scored in the LiDAR layer and in the navigation layer.
/// \throw travkit::Error when options fail validate() or the scene lacks a named obstacle.
[[nodiscard]] inline SalesFloorResult run_sales_floor_layers(const sim::SceneWithInfo& scene,
                                                             const SalesFloorOptions& options = {}) {
  options.validate();
  const mapping::OccupancyGrid empty = sim::grid_covering(scene.area, options.resolution_m, 0.5);
  SalesFloorResult result{sim::sample_path(sales_floor_route(), options.scan_spacing_m),
                          mapping::MultiLayerMap(empty, empty), empty, {}};

  sensors::Lidar2dParams lidar = sensors::hokuyo_utm30lx();
  lidar.mount_height_m = options.lidar_height_m;
  sim::NoiseSource lidar_noise(options.noise ? sim::RangeNoise::lidar_default() : sim::RangeNoise::none(),
                               options.seed);

  sensors::PinholeIntrinsics intrinsics = sensors::kinect_preset();
  if (options.camera_decimation > 1) {
    const float d = float(options.camera_decimation);
    intrinsics.fx /= d;
    intrinsics.fy /= d;
    intrinsics.cx = (intrinsics.cx + 0.5f) / d - 0.5f;
    intrinsics.cy = (intrinsics.cy + 0.5f) / d - 0.5f;
    intrinsics.width /= options.camera_decimation;
    intrinsics.height /= options.camera_decimation;
  }
  const double pitch = double(options.camera_pitch_deg) * kPi<double> / 180.0;
  const Pose3d T_base_camera = make_pose<double>(0.0, 0.0, double(options.camera_height_m), 0.0, pitch, 0.0);
  const Pose3d T_base_optical = T_base_camera * sensors::T_body_optical();
  pff::PffParams params;
  params.T_base_sensor = T_base_optical;
  params.robot_height_m = options.robot_height_m;
  pff::DepthImageFilter depth_filter(params, intrinsics);
  sim::DepthCameraSimulator camera(
      intrinsics, options.noise ? sim::RangeNoise::depth_camera_default() : sim::RangeNoise::none(), options.seed + 1);
  const Pose3d T_base_scan = depth_filter.T_base_scan();
  const Eigen::Vector2d scan_in_base(T_base_scan.translation().x(), T_base_scan.translation().y());
  mapping::InsertionParams depth_insertion;
  depth_insertion.no_return_clear_m = 0.0f;
  depth_insertion.clear_from_m = options.camera_blind_m;

  LaserScan scan;
  std::vector<float> depth;
  for (const Pose2& pose : result.route) {
    sim::simulate_scan(scene.scene, pose, lidar, &lidar_noise, scan);
    result.layers.insert_lidar(scan, pose);
    camera.render(scene.scene, pose.to_pose3() * T_base_optical, depth);
    const LaserScan& flat = depth_filter.process(depth.data(), intrinsics.width, intrinsics.height);
    result.layers.insert_depth(flat, detail::scan_pose(pose, scan_in_base), depth_insertion);
  }
  result.layers.write_navigation_layer(result.navigation);

  // Reachability per layer, for the drivable share of each footprint.
  mapping::TraversableAreaSolver solver;
  const Eigen::Vector2d start(scene.robot_start.x, scene.robot_start.y);
  const auto reach = [&](const mapping::OccupancyGrid& layer) {
    std::vector<std::uint8_t> reached(std::size_t(layer.width()) * std::size_t(layer.height()), 0);
    solver.solve(layer, start, options.robot_radius_m);
    for (const std::size_t c : solver.reached_cells()) reached[c] = 1;
    return reached;
  };
  const std::vector<std::uint8_t> lidar_reached = reach(result.layers.lidar_layer());
  const std::vector<std::uint8_t> navigation_reached = reach(result.navigation);

  for (const std::string& name : sales_floor_obstacles()) {
    const std::vector<std::uint32_t> parts = scene.scene.find_prefix(name);
    ObstacleRow row;
    row.name = name;
    for (const std::uint32_t id : parts) {
      const std::optional<Eigen::AlignedBox3d> box = scene.scene.aabb(id);
      if (!box) continue;
      row.footprint.extend(box->min().head<2>());
      row.footprint.extend(box->max().head<2>());
    }
    if (row.footprint.isEmpty()) {
      travkit::detail::throw_error("run_sales_floor_layers: scene '", scene.name, "' has no obstacle '", name, "'");
    }
    row.lidar = detail::score_obstacle(result.layers.lidar_layer(), row.footprint, lidar_reached);
    row.navigation = detail::score_obstacle(result.navigation, row.footprint, navigation_reached);
    result.obstacles.push_back(std::move(row));
  }
  return result;
}

}  // namespace travkit::experiments
