#pragma once
// The frames of the PFF benchmarks: paper 000's Table II rows, simulated.
// Each is generated once per process, with seeded sensor noise.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "travkit/pff/params.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sim/sim.hpp"

namespace bench {

enum class Sensor { kCamera, kVlp16 };

/// One row of Table II: a sensor, a field of view, h_r = 40 cm, and an
/// environment without stairs (the office of Fig. 7) or with them (Fig. 8).
struct Row {
  Sensor sensor;
  float fov_deg;
  bool stairs;
};

struct Frame {
  travkit::pff::PffParams params;
  std::vector<travkit::sim::LidarPoint> lidar;  ///< VLP-16 rows: ~28,800 points in the sensor frame
  std::vector<Eigen::Vector3f> camera;          ///< camera rows: 640 x 480 organized, optical frame, NaN kept
  std::vector<std::uint16_t> depth_mm;          ///< camera rows: the same frame as a depth image
};

inline travkit::sensors::PinholeIntrinsics camera_intrinsics() { return travkit::sensors::astra_preset(); }

/// The robot looks along +x: in the office from its start pose, in the
/// stairs room from 1.4 m before the stair edge, so the stairwell fills
/// part of the view.
inline Frame make_frame(const Row& row) {
  using travkit::Pose3d;
  const travkit::sim::SceneWithInfo info = row.stairs ? travkit::sim::stairs_scene() : travkit::sim::office_scene();
  const travkit::Pose2 robot = row.stairs ? travkit::Pose2{1.6, 0.65, 0.0} : info.robot_start;
  const Pose3d T_world_base = robot.to_pose3();
  Frame frame;
  frame.params.robot_height_m = 0.40f;
  frame.params.fov_deg = row.fov_deg;
  frame.params.resolution_deg = 0.4f;  // the paper's R for every row
  if (row.sensor == Sensor::kVlp16) {
    const Pose3d T_base_lidar = travkit::make_pose<double>(0.0, 0.0, 0.45);
    frame.params.T_base_sensor = T_base_lidar;
    travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                       travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), 11);
    lidar.simulate(info.scene, T_world_base * T_base_lidar, frame.lidar);
  } else {
    // An Astra 0.35 m up, pitched 15 deg down so the floor ahead is in view.
    const Pose3d T_base_camera = travkit::make_pose<double>(0.1, 0.0, 0.35, 0.0, 0.26, 0.0);
    const Pose3d T_base_optical = T_base_camera * travkit::sensors::T_body_optical();
    frame.params.T_base_sensor = T_base_optical;
    travkit::sim::DepthCameraSimulator camera(camera_intrinsics(), travkit::sim::RangeNoise::depth_camera_default(), 12);
    const Pose3d T_world_optical = T_world_base * T_base_optical;
    camera.render_mm(info.scene, T_world_optical, frame.depth_mm);
    travkit::sensors::back_project(travkit::sensors::DepthRays(camera_intrinsics()), frame.depth_mm.data(), 640, 480,
                                   frame.camera);
  }
  return frame;
}

/// make_frame(row), made once per process and row and kept.
inline const Frame& cached_frame(const Row& row) {
  static std::map<int, Frame> cache;
  const int key = (row.sensor == Sensor::kCamera ? 1000 : 0) + int(row.fov_deg) * 2 + (row.stairs ? 1 : 0);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, make_frame(row)).first;
  return it->second;
}

}  // namespace bench
