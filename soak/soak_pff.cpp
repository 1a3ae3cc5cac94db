// Long run of PFF: one million VLP-16 frames read through a PointCloud2View
// of driver-layout bytes, and 100,000 depth-camera frames, each with an IMU
// gravity reading, as a robot would feed them for days. Checks that after
// warm-up nothing is allocated, resident memory stays where it was, and
// every frame's scan is the same, bit for bit, as the first time that frame
// was seen (so no state builds up from frame to frame).
//
//   soak_pff                      the full run (about 1e6 + 1e5 frames)
//   soak_pff --quick              a short run (what ctest runs)
//   soak_pff --lidar-frames N --camera-frames M
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "soak_report.hpp"
#include "travkit/pff/pff.hpp"
#include "travkit/sim/sim.hpp"

namespace {

using travkit::Pose3d;

constexpr double kGravity = 9.80665;

/// A VLP-16 frame as velodyne_pointcloud publishes it: x, y, z, intensity
/// (FLOAT32), ring (UINT16) and time (FLOAT32) in a 32-byte point.
struct DriverFrame {
  travkit::PointCloud2Layout layout;
  std::vector<std::uint8_t> bytes;
  Eigen::Vector3f gravity_in_sensor;
};

DriverFrame to_driver_layout(const std::vector<travkit::sim::LidarPoint>& points, const Eigen::Vector3f& gravity) {
  DriverFrame frame;
  frame.layout.width = static_cast<std::uint32_t>(points.size());
  frame.layout.point_step = 32;
  frame.layout.row_step = 32 * frame.layout.width;
  frame.layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1},
                         {"intensity", 16, 7, 1}, {"ring", 20, 4, 1}, {"time", 24, 7, 1}};
  frame.bytes.assign(frame.layout.row_step, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint8_t* point = frame.bytes.data() + 32 * i;
    const float time = 0.1f * static_cast<float>(i) / static_cast<float>(points.size());
    std::memcpy(point + 0, &points[i].x, 4);
    std::memcpy(point + 4, &points[i].y, 4);
    std::memcpy(point + 8, &points[i].z, 4);
    std::memcpy(point + 16, &points[i].intensity, 4);
    std::memcpy(point + 20, &points[i].ring, 2);
    std::memcpy(point + 24, &time, 4);
  }
  frame.gravity_in_sensor = gravity;
  return frame;
}

/// What an accelerometer at rest reads in the sensor frame, tipped by a
/// small deterministic error so every frame's levelling differs.
Eigen::Vector3f gravity_reading(const Pose3d& T_world_sensor, int k) {
  const Eigen::Vector3d up_in_sensor = T_world_sensor.linear().transpose() * Eigen::Vector3d(0.0, 0.0, kGravity);
  const double wobble = 0.05 * std::sin(0.7 * k);  // [m/s^2], about 0.3 deg
  return (up_in_sensor + Eigen::Vector3d(wobble, -0.5 * wobble, 0.0)).cast<float>();
}

/// FNV-1a over the ranges' bytes: a per-frame fingerprint with no allocation.
std::uint64_t fingerprint(const travkit::LaserScan& scan) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(scan.ranges.data());
  for (std::size_t i = 0; i < scan.ranges.size() * sizeof(float); ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

bool has_nan(const travkit::LaserScan& scan) {
  for (float r : scan.ranges)
    if (std::isnan(r)) return true;
  return false;
}

/// Robot poses in the two rooms of paper 000, turning on the spot: in the
/// office at its start pose, all round; in the stairs room 1.4 m before the
/// stair edge, from facing the stairs (+x) through `stairs_span_rad` to the
/// left (turned right, to the wall 0.65 m away, a camera would see nothing
/// beyond its minimum depth).
std::vector<std::pair<const travkit::sim::Scene*, travkit::Pose2>> poses(const travkit::sim::SceneWithInfo& office,
                                                                          const travkit::sim::SceneWithInfo& stairs,
                                                                          int per_room, double stairs_span_rad) {
  std::vector<std::pair<const travkit::sim::Scene*, travkit::Pose2>> out;
  for (int k = 0; k < per_room; ++k) {
    const double turn = static_cast<double>(k) / per_room;
    out.push_back({&office.scene, {office.robot_start.x, office.robot_start.y, 2.0 * travkit::kPi<double> * turn}});
    out.push_back({&stairs.scene, {1.6, 0.65, stairs_span_rad * turn}});
  }
  return out;
}

struct StreamResult {
  long long frames = 0, allocations = 0, changed_scans = 0, nan_scans = 0, empty_scans = 0;
  double ns_per_frame = 0.0;
  soak::ResidentTracker memory;
};

/// Runs `frames` frames cycling over `distinct` inputs. The first cycle is
/// the warm-up: it records each input's fingerprint; every later frame must
/// reproduce it without allocating.
template <class ProcessFrame>
StreamResult run_stream(long long frames, std::size_t distinct, ProcessFrame&& process) {
  StreamResult result;
  std::vector<std::uint64_t> expected(distinct);
  for (std::size_t k = 0; k < distinct; ++k) expected[k] = fingerprint(process(k, static_cast<double>(k) * 0.1));
  result.memory.mark_warm();
  const travkit_testing::AllocationWindow allocations;
  const soak::CpuTimer timer;
  for (long long i = static_cast<long long>(distinct); i < frames; ++i) {
    const std::size_t k = static_cast<std::size_t>(i) % distinct;
    const travkit::LaserScan& scan = process(k, static_cast<double>(i) * 0.1);
    result.changed_scans += fingerprint(scan) != expected[k] ? 1 : 0;
    result.nan_scans += has_nan(scan) ? 1 : 0;
    if ((i & 0x3FFF) == 0) result.memory.sample();
  }
  result.ns_per_frame = timer.elapsed_ns() / static_cast<double>(std::max<long long>(1, frames - static_cast<long long>(distinct)));
  result.allocations = allocations.count();
  result.memory.sample();
  result.frames = frames;
  return result;
}

void report(soak::Verdict& verdict, const char* name, const StreamResult& r, long long filled_bins_min) {
  verdict.figure(std::string(name) + " frames", r.frames);
  verdict.figure(std::string(name) + " cpu ns per frame", static_cast<long long>(r.ns_per_frame));
  verdict.figure(std::string(name) + " RSS after warm-up kiB", r.memory.warm_kib());
  verdict.figure(std::string(name) + " RSS max kiB", r.memory.max_kib());
  verdict.check(r.allocations == 0,
                std::string(name) + ": no allocation after warm-up (" + std::to_string(r.allocations) + ")");
  verdict.check_resident(r.memory.growth_kib() <= 256, std::string(name) + ": resident memory growth " +
                                                           std::to_string(r.memory.growth_kib()) + " kiB <= 256 kiB");
  verdict.check(r.changed_scans == 0, std::string(name) + ": every scan equals its warm-up scan (" +
                                          std::to_string(r.changed_scans) + " differ)");
  verdict.check(r.nan_scans == 0, std::string(name) + ": no NaN range (" + std::to_string(r.nan_scans) + " scans)");
  verdict.check(filled_bins_min > 0, std::string(name) + ": every input fills beams (least " +
                                         std::to_string(filled_bins_min) + ")");
}

}  // namespace

int main(int argc, char** argv) {
  soak::Options options(argc, argv, "soak_pff");
  const long long lidar_frames = options.count("lidar-frames", 1000000, 5000);
  const long long camera_frames = options.count("camera-frames", 100000, 300);
  options.finish();
  soak::Verdict verdict("soak_pff");

  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene(), stairs = travkit::sim::stairs_scene();

  // VLP-16: 24 distinct frames (12 headings in each room), 0.45 m up.
  const Pose3d T_base_lidar = travkit::make_pose<double>(0.0, 0.0, 0.45);
  travkit::pff::PffParams lidar_params;
  lidar_params.robot_height_m = 0.40f;
  lidar_params.T_base_sensor = T_base_lidar;
  std::vector<DriverFrame> lidar;
  {
    travkit::sim::Vlp16Simulator simulator(travkit::sensors::Vlp16Geometry::default_geometry(),
                                           travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), 21);
    std::vector<travkit::sim::LidarPoint> points;
    int k = 0;
    for (const auto& [scene, robot] : poses(office, stairs, 12, 2.0 * travkit::kPi<double>)) {
      const Pose3d T_world_lidar = robot.to_pose3() * T_base_lidar;
      simulator.simulate(*scene, T_world_lidar, points);
      lidar.push_back(to_driver_layout(points, gravity_reading(T_world_lidar, k++)));
    }
  }
  long long lidar_filled_min = 1 << 30;
  travkit::pff::Filter lidar_filter(lidar_params);
  const StreamResult lidar_result =
      run_stream(lidar_frames, lidar.size(), [&](std::size_t k, double stamp) -> const travkit::LaserScan& {
        // A new view per frame, as a subscriber gets a new message: its
        // layout check runs every time.
        const travkit::PointCloud2View view(lidar[k].layout, lidar[k].bytes.data(), lidar[k].bytes.size());
        const travkit::LaserScan& scan = lidar_filter.process(view, stamp, lidar[k].gravity_in_sensor);
        lidar_filled_min = std::min<long long>(lidar_filled_min, lidar_filter.stats().filled_bins);
        return scan;
      });
  verdict.figure("lidar points per frame", lidar.front().layout.width);
  report(verdict, "VLP-16", lidar_result, lidar_filled_min);

  // Depth camera: 8 distinct Astra frames (4 headings in each room), 0.35 m
  // up and pitched 15 deg down, read straight from the depth image.
  const travkit::sensors::PinholeIntrinsics intrinsics = travkit::sensors::astra_preset();
  const Pose3d T_base_optical = travkit::make_pose<double>(0.1, 0.0, 0.35, 0.0, 0.26, 0.0) *
                                travkit::sensors::T_body_optical();
  travkit::pff::PffParams camera_params;
  camera_params.robot_height_m = 0.40f;
  camera_params.fov_deg = 60.0f;
  camera_params.T_base_sensor = T_base_optical;
  std::vector<std::vector<std::uint16_t>> depth;
  std::vector<Eigen::Vector3f> camera_gravity;
  {
    travkit::sim::DepthCameraSimulator simulator(intrinsics, travkit::sim::RangeNoise::depth_camera_default(), 22);
    int k = 0;
    for (const auto& [scene, robot] : poses(office, stairs, 4, travkit::deg_to_rad(120.0))) {
      const Pose3d T_world_optical = robot.to_pose3() * T_base_optical;
      depth.emplace_back();
      simulator.render_mm(*scene, T_world_optical, depth.back());
      camera_gravity.push_back(gravity_reading(T_world_optical, k++));
    }
  }
  long long camera_filled_min = 1 << 30;
  travkit::pff::DepthImageFilter camera_filter(camera_params, intrinsics);
  const auto width = static_cast<std::size_t>(intrinsics.width), height = static_cast<std::size_t>(intrinsics.height);
  const StreamResult camera_result =
      run_stream(camera_frames, depth.size(), [&](std::size_t k, double stamp) -> const travkit::LaserScan& {
        const travkit::LaserScan& scan = camera_filter.process(depth[k].data(), width, height, stamp, camera_gravity[k]);
        camera_filled_min = std::min<long long>(camera_filled_min, camera_filter.stats().filled_bins);
        return scan;
      });
  verdict.figure("camera pixels per frame", static_cast<long long>(width * height));
  report(verdict, "camera", camera_result, camera_filled_min);
  verdict.figure("peak RSS kiB", soak::peak_resident_kib());
  return verdict.exit_code();
}
