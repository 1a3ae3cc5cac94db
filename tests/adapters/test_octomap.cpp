#include "travkit/adapters/octomap.hpp"

#include <chrono>
#include <cstdio>
#include <limits>
#include <unordered_set>
#include <vector>

#include <octomap/OcTree.h>

#include <catch2/catch.hpp>

#include "travkit/localization/ekf.hpp"
#include "travkit/localization/hybrid_pose.hpp"
#include "travkit/localization/models/attitude_vertical_model.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/vlp16_sim.hpp"

using travkit::adapters::OctomapInserter;
using travkit::adapters::OctomapInsertParams;
using travkit::adapters::detail::PackedKeySet;

namespace {

using KeySet = std::unordered_set<std::uint64_t>;

/// Every finest-level key of a tree's occupied and free leaves (pruned
/// leaves expanded), so trees of different shapes compare cell by cell.
void finest_keys(const octomap::OcTree& tree, KeySet& occupied, KeySet& free) {
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    KeySet& out = tree.isNodeOccupied(*it) ? occupied : free;
    const int side = 1 << (depth - it.getDepth());
    const octomap::OcTreeKey base = it.getIndexKey();
    for (int a = 0; a < side; ++a) {
      for (int b = 0; b < side; ++b) {
        for (int c = 0; c < side; ++c) {
          out.insert(PackedKeySet::pack(octomap::OcTreeKey(static_cast<octomap::key_type>(base[0] + a),
                                                           static_cast<octomap::key_type>(base[1] + b),
                                                           static_cast<octomap::key_type>(base[2] + c))));
        }
      }
    }
  }
}

/// |A xor B| / |A|: the share of the reference's cells the other gets wrong.
double disagreement(const KeySet& reference, const KeySet& other) {
  std::size_t missing = 0, extra = 0;
  for (std::uint64_t k : reference) missing += other.count(k) == 0 ? 1 : 0;
  for (std::uint64_t k : other) extra += reference.count(k) == 0 ? 1 : 0;
  return double(missing + extra) / double(reference.size());
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

struct Frame {
  std::vector<travkit::sim::LidarPoint> points;
  travkit::Pose3d T_map_sensor;
};

Frame office_frame() {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(), travkit::sensors::Vlp16Params{},
                                     travkit::sim::RangeNoise::lidar_default(), 7);
  Frame frame;
  frame.T_map_sensor = travkit::make_pose<double>(office.robot_start.x, office.robot_start.y, 0.45, 0.02, -0.03, 0.3);
  lidar.simulate(office.scene, frame.T_map_sensor, frame.points);
  return frame;
}

octomap::Pointcloud in_map_frame(const Frame& frame) {
  octomap::Pointcloud cloud;
  for (const auto& p : frame.points) {
    const Eigen::Vector3d w = frame.T_map_sensor * Eigen::Vector3d(double(p.x), double(p.y), double(p.z));
    cloud.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
  }
  return cloud;
}

}  // namespace

TEST_CASE("a travkit cloud converts to an octomap::Pointcloud without non-finite points", "[adapters][octomap]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> cloud = {{2.0f, 0.0f, 0.5f}, {nan, 1.0f, 1.0f}, {0.0f, 3.0f, 0.2f}};
  const octomap::Pointcloud converted = travkit::adapters::to_octomap_pointcloud(cloud);
  REQUIRE(converted.size() == 2);
  CHECK(converted[1].y() == 3.0f);

  octomap::OcTree tree(0.05);
  tree.insertPointCloud(converted, octomap::point3d(0, 0, 0.5f));
  const octomap::OcTreeNode* hit = tree.search(2.0, 0.0, 0.5);
  REQUIRE(hit != nullptr);
  CHECK(tree.isNodeOccupied(hit));
  const octomap::OcTreeNode* passed = tree.search(1.0, 0.0, 0.5);
  REQUIRE(passed != nullptr);
  CHECK_FALSE(tree.isNodeOccupied(passed));
}

TEST_CASE("reduced insertion drops non-finite, near and out-of-band returns and truncates long beams",
          "[adapters][octomap]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // Sensor frame; the sensor sits at (0, 0, 0.5) in the map, level.
  const std::vector<Eigen::Vector3f> cloud = {{2.0f, 0.0f, 0.0f},  {2.01f, 0.01f, 0.0f}, {nan, 1.0f, 1.0f},
                                              {inf, 0.0f, 0.0f},   {0.05f, 0.0f, 0.0f},  {0.0f, 3.0f, 1.2f},
                                              {0.0f, -9.0f, 0.0f}};
  OctomapInsertParams params;
  params.min_range_m = 0.2;
  params.max_range_m = 5.0;
  params.use_height_band = true;
  params.band_min_z_m = 0.0;
  params.band_max_z_m = 1.5;  // drops the return at map z = 1.7
  OctomapInserter inserter(params);
  octomap::OcTree tree(0.05);
  const auto& stats = inserter.insert(tree, cloud, travkit::make_pose<double>(0.0, 0.0, 0.5));
  CHECK(stats.input_points == 7);
  CHECK(stats.non_finite == 2);
  CHECK(stats.too_near == 1);
  CHECK(stats.out_of_band == 1);
  CHECK(stats.truncated == 1);
  CHECK(stats.rays == 2);            // the two returns in one voxel share a ray, plus the truncated beam
  CHECK(stats.occupied_cells == 1);  // the truncated beam marks nothing
  const octomap::OcTreeNode* hit = tree.search(2.0, 0.0, 0.5);
  REQUIRE(hit != nullptr);
  CHECK(tree.isNodeOccupied(hit));
  const octomap::OcTreeNode* cleared = tree.search(0.0, -4.5, 0.5);
  REQUIRE(cleared != nullptr);
  CHECK_FALSE(tree.isNodeOccupied(cleared));
  CHECK(tree.search(0.0, -6.0, 0.5) == nullptr);  // beyond max_range_m: untouched
  CHECK(tree.search(0.0, 3.0, 1.7) == nullptr);   // out of band: no ray at all

  params.band_min_z_m = 2.0;
  params.band_max_z_m = 1.0;
  CHECK_THROWS_WITH(OctomapInserter(params), Catch::Contains("band_min_z_m"));
  params = {};
  params.min_range_m = -1.0;
  CHECK_THROWS_WITH(OctomapInserter(params), Catch::Contains("min_range_m"));
}

TEST_CASE("reduced insertion of a VLP-16 frame gives OctoMap's occupied and free cells within 2%",
          "[adapters][octomap]") {
  const Frame frame = office_frame();
  const octomap::Pointcloud cloud = in_map_frame(frame);
  const Eigen::Vector3d o = frame.T_map_sensor.translation();
  octomap::OcTree raw(0.05), reduced(0.05), exact(0.05);
  auto start = std::chrono::steady_clock::now();
  raw.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())));
  const double raw_ms = elapsed_ms(start);
  OctomapInserter inserter;
  start = std::chrono::steady_clock::now();
  const auto stats = inserter.insert(reduced, frame.points, frame.T_map_sensor);
  const double reduced_ms = elapsed_ms(start);
  OctomapInsertParams no_dedup;
  no_dedup.deduplicate = false;
  OctomapInserter(no_dedup).insert(exact, frame.points, frame.T_map_sensor);

  KeySet raw_occupied, raw_free, reduced_occupied, reduced_free, exact_occupied, exact_free;
  finest_keys(raw, raw_occupied, raw_free);
  finest_keys(reduced, reduced_occupied, reduced_free);
  finest_keys(exact, exact_occupied, exact_free);
  const double occupied_off = disagreement(raw_occupied, reduced_occupied);
  const double free_off = disagreement(raw_free, reduced_free);
  std::printf("VLP-16 office frame at 5 cm: %zu points -> %zu rays; raw %zu occupied / %zu free, reduced %zu / %zu; "
              "disagreement occupied %.2f%%, free %.2f%%; raw %.0f ms, reduced %.0f ms (one run, -O level of this build)\n",
              frame.points.size(), stats.rays, raw_occupied.size(), raw_free.size(), reduced_occupied.size(),
              reduced_free.size(), 100.0 * occupied_off, 100.0 * free_off, raw_ms, reduced_ms);
  CHECK(stats.rays < frame.points.size() * 6 / 10);
  CHECK(occupied_off <= 0.02);
  CHECK(free_off <= 0.02);
  // Without de-duplication the cells are exactly OctoMap's.
  CHECK(exact_occupied == raw_occupied);
  CHECK(exact_free == raw_free);
}

TEST_CASE("stairs scene mapped in 3D from HybridPose poses matches the scene's ground truth",
          "[adapters][octomap][localization]") {
  namespace loc = travkit::localization;
  namespace models = travkit::localization::models;
  const travkit::sim::SceneWithInfo stairs = travkit::sim::stairs_scene();
  const travkit::sim::Scene& scene = stairs.scene;
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), 3);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise::none(), 99);
  const travkit::Pose3d T_base_sensor = travkit::make_pose<double>(0.0, 0.0, 0.5);

  // The robot drives along y = 2.9 at 0.9 m/s over an uneven floor: it rolls,
  // pitches and bobs. Truth as functions of time.
  struct Truth {
    double x, y, yaw, z, roll, pitch, z_acc, roll_rate, pitch_rate;
  };
  const auto truth_at = [](double t) {
    return Truth{1.0 + 0.9 * t,
                 2.9,
                 0.0,
                 0.02 * std::sin(1.3 * t),
                 0.06 * std::sin(2.1 * t),
                 0.05 * std::sin(1.7 * t + 0.5),
                 -0.02 * 1.69 * std::sin(1.3 * t),
                 0.126 * std::cos(2.1 * t),
                 0.085 * std::cos(1.7 * t + 0.5)};
  };

  // Attitude/vertical EKF on a 100 Hz IMU, roll/pitch and height fixes at 10 Hz.
  models::AttitudeVerticalModel imu_model;
  const double imu_dt = 0.01;
  const double gyro_sigma = imu_model.gyro_noise_density / std::sqrt(imu_dt);
  const double accel_sigma = imu_model.accel_noise_density / std::sqrt(imu_dt);
  loc::Ekf<6> ekf(models::AttitudeVerticalModel::State::Zero(),
                  Eigen::Matrix<double, 6, 1>(0.05, 0.05, 0.02, 0.02, 0.05, 0.05).cwiseAbs2().asDiagonal());
  const auto roll_pitch = models::make_roll_pitch_observation();
  const models::HeightObservation height;
  loc::HybridPoseParams hybrid_params;
  hybrid_params.buffer_size = 512;  // all 4 s of 100 Hz attitude, queried at the end
  loc::HybridPose hybrid(hybrid_params);
  const double duration = 4.0;
  for (int k = 1; k <= int(duration / imu_dt); ++k) {
    const double t = k * imu_dt;
    const Truth s = truth_at(t);
    const Eigen::Matrix3d R = travkit::make_pose<double>(0, 0, 0, s.roll, s.pitch, s.yaw).linear();
    models::AttitudeVerticalModel::Input u;
    u.head<3>() = Eigen::Vector3d(s.roll_rate, std::cos(s.roll) * s.pitch_rate, -std::sin(s.roll) * s.pitch_rate) +
                  gyro_sigma * Eigen::Vector3d(noise.standard_normal(), noise.standard_normal(), noise.standard_normal());
    u.tail<3>() = R.transpose() * Eigen::Vector3d(0.0, 0.0, s.z_acc + imu_model.gravity) +
                  accel_sigma * Eigen::Vector3d(noise.standard_normal(), noise.standard_normal(), noise.standard_normal());
    REQUIRE(ekf.predict(imu_model, imu_dt, u) == loc::EkfStatus::kOk);
    if (k % 10 == 0) {
      const Eigen::Vector2d z_rp(s.roll + 0.01 * noise.standard_normal(), s.pitch + 0.01 * noise.standard_normal());
      REQUIRE(ekf.update(roll_pitch, z_rp, 1e-4 * Eigen::Matrix2d::Identity()).accepted());
      const Eigen::Matrix<double, 1, 1> z_h(s.z + 0.01 * noise.standard_normal());
      REQUIRE(ekf.update(height, z_h, Eigen::Matrix<double, 1, 1>(1e-4)).accepted());
      // The planar localiser's estimate, noisy, at the same 10 Hz.
      loc::Pose2Estimate planar{t,
                                travkit::Pose2{s.x + 0.02 * noise.standard_normal(), s.y + 0.02 * noise.standard_normal(),
                                               s.yaw + 0.005 * noise.standard_normal()},
                                Eigen::Vector3d(0.02, 0.02, 0.005).cwiseAbs2().asDiagonal()};
      REQUIRE(hybrid.add(planar) == loc::BufferResult::kAppended);
    }
    REQUIRE(hybrid.add(models::attitude_height_estimate(t, ekf.state(), ekf.covariance())) ==
            loc::BufferResult::kAppended);
  }

  // Clouds half-way between planar estimates, so every pose is interpolated.
  const double resolution = 0.1;
  octomap::OcTree estimated(resolution), reference(resolution);
  OctomapInserter inserter;
  std::vector<travkit::sim::LidarPoint> points;
  double worst_position = 0.0, worst_tilt = 0.0;
  for (double stamp = 0.25; stamp < duration - 0.1; stamp += 0.4) {
    const Truth s = truth_at(stamp);
    const travkit::Pose3d T_map_base_true = travkit::make_pose<double>(s.x, s.y, s.z, s.roll, s.pitch, s.yaw);
    loc::LookupStatus why = loc::LookupStatus::kOk;
    const std::optional<loc::Pose3Estimate> pose = hybrid.pose_at(stamp, &why);
    REQUIRE(pose);
    const Eigen::Vector3d rpy = travkit::roll_pitch_yaw(pose->pose.linear());
    worst_position = std::max(worst_position, (pose->pose.translation() - T_map_base_true.translation()).norm());
    worst_tilt = std::max({worst_tilt, std::abs(rpy.x() - s.roll), std::abs(rpy.y() - s.pitch)});
    lidar.simulate(scene, T_map_base_true * T_base_sensor, points);
    inserter.insert(estimated, points, pose->pose * T_base_sensor);
    inserter.insert(reference, points, T_map_base_true * T_base_sensor);
  }

  // Ground truth of a voxel: a solid, or the floor / a tread top, within the
  // voxel grown by half a voxel (range noise and pose error).
  const double reach = resolution;
  const auto surface_near = [&](const octomap::point3d& c) {
    for (double dx : {-reach, 0.0, reach}) {
      for (double dy : {-reach, 0.0, reach}) {
        const double x = double(c.x()) + dx, y = double(c.y()) + dy;
        const std::optional<double> floor = scene.floor_height(x, y);
        if (floor && std::abs(*floor - double(c.z())) <= reach) return true;
        for (double dz : {-reach, 0.0, reach}) {
          if (scene.is_occupied(Eigen::Vector3d(x, y, double(c.z()) + dz))) return true;
        }
      }
    }
    return false;
  };
  std::size_t occupied = 0, correct = 0, in_stairwell = 0, free = 0, free_in_solid = 0;
  double lowest = 0.0;
  for (auto it = estimated.begin_leafs(); it != estimated.end_leafs(); ++it) {
    const octomap::point3d c = it.getCoordinate();
    if (estimated.isNodeOccupied(*it)) {
      ++occupied;
      correct += surface_near(c) ? 1 : 0;
      // Below the floor in the stairwell: the descending flight, which no 2D
      // scan sees (the VLP-16's -15 deg lowest beam sees only its top treads from this path).
      if (c.x() > 3.0f && c.x() < 5.8f && c.y() > 0.15f && c.y() < 1.15f && c.z() < -0.15f) ++in_stairwell;
      if (c.x() > 3.0f && c.x() < 5.8f && c.y() > 0.15f && c.y() < 1.15f) lowest = std::min(lowest, double(c.z()));
    } else if (it.getDepth() == estimated.getTreeDepth()) {
      ++free;
      free_in_solid += scene.is_occupied(Eigen::Vector3d(double(c.x()), double(c.y()), double(c.z()))) ? 1 : 0;
    }
  }
  KeySet est_occupied, est_free, ref_occupied, ref_free;
  finest_keys(estimated, est_occupied, est_free);
  finest_keys(reference, ref_occupied, ref_free);
  std::size_t recalled = 0;
  for (std::uint64_t k : ref_occupied) recalled += est_occupied.count(k);
  const double precision = double(correct) / double(occupied);
  const double recall = double(recalled) / double(ref_occupied.size());
  std::printf("stairs 3D map at %.2f m: worst pose error %.3f m, %.4f rad tilt; %zu occupied voxels, %.1f%% on a true "
              "surface, %zu in the stairwell below -0.15 m (lowest %.2f m), %.1f%% of the true-pose map's occupied voxels; "
              "%.2f%% of %zu free leaf voxels inside solids\n",
              resolution, worst_position, worst_tilt, occupied, 100.0 * precision, in_stairwell, lowest, 100.0 * recall,
              100.0 * double(free_in_solid) / double(free), free);
  CHECK(worst_position < 0.06);
  CHECK(worst_tilt < 0.02);
  CHECK(precision >= 0.95);
  CHECK(recall >= 0.8);
  CHECK(in_stairwell >= 3);
  CHECK(double(free_in_solid) / double(free) < 0.01);
}
