// Floor calibration on simulated frames with a known mounting: a VLP-16 and
// a depth camera in the paper's office, at several heights, rolls and
// pitches, with the simulators' default noise. The real frames are in
// test_floor_calibration_real.cpp.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/pff/floor_calibration.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sim/sim.hpp"

using travkit::deg_to_rad;
using travkit::make_pose;
using travkit::pff::FloorCalibrationParams;
using travkit::pff::FloorCalibrator;
using travkit::pff::FloorPlane;
using travkit::pff::FloorTracker;
using travkit::pff::FloorTrackerParams;

namespace {

struct Mount {
  double height_m, roll_deg, pitch_deg;
};

std::vector<travkit::sim::LidarPoint> vlp16_frame(const travkit::sim::SceneWithInfo& s, const Mount& m,
                                                  std::uint64_t seed, double x_offset = 0.0) {
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), seed);
  const travkit::Pose2 start = s.robot_start;
  const travkit::Pose3d T_world_sensor =
      make_pose<double>(start.x + x_offset, start.y, m.height_m, deg_to_rad(m.roll_deg), deg_to_rad(m.pitch_deg),
                        start.yaw);
  std::vector<travkit::sim::LidarPoint> points;
  lidar.simulate(s.scene, T_world_sensor, points);
  return points;
}

void check_mount(const FloorPlane& floor, const Mount& m) {
  INFO("found h = " << floor.height_m << " roll = " << floor.roll_deg << " pitch = " << floor.pitch_deg
                    << " inliers " << floor.inliers << " of " << floor.candidates << " rms " << floor.rms_m);
  REQUIRE(floor.found);
  CHECK(std::abs(double(floor.height_m) - m.height_m) <= 0.02);
  CHECK(std::abs(double(floor.roll_deg) - m.roll_deg) <= 0.5);
  CHECK(std::abs(double(floor.pitch_deg) - m.pitch_deg) <= 0.5);
  CHECK(floor.inlier_share > 0.05f);
  CHECK(floor.rms_m < 0.03f);
}

}  // namespace

TEST_CASE("floor calibration: simulated VLP-16 at known heights and tilts", "[pff][floor_calibration]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const Mount mounts[] = {{0.30, 0.0, 0.0}, {0.60, 3.0, -2.0}, {1.00, -5.0, 4.0}, {0.45, 1.5, 8.0}, {0.75, -2.0, -3.0}};
  FloorCalibrator calibrator;  // reused, as a robot would
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const Mount& m : mounts) {
      CAPTURE(seed, m.height_m, m.roll_deg, m.pitch_deg);
      check_mount(calibrator.fit(vlp16_frame(office, m, seed)), m);
    }
  }
  // A tall mount in an open hall (in the office, desks hide the floor from 1.8 m).
  travkit::sim::Scene hall;
  hall.add_plane(travkit::sim::HorizontalPlane{0.0, {}});
  travkit::sim::add_walls(hall, "walls", travkit::sim::Rect{-8.0, 8.0, -6.0, 6.0}, 2.5, 0.2);
  travkit::sim::add_block(hall, "crate", {3.0, 1.0}, {1.0, 1.0, 1.0});
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), 7);
  const Mount tall{1.8, -2.0, 6.0};
  std::vector<travkit::sim::LidarPoint> cloud;
  lidar.simulate(hall, make_pose<double>(0.5, -0.5, tall.height_m, deg_to_rad(tall.roll_deg), deg_to_rad(tall.pitch_deg), 0.3),
                 cloud);
  check_mount(calibrator.fit(cloud), tall);
}

TEST_CASE("floor calibration: the levelled pose puts the floor at z = 0", "[pff][floor_calibration]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const Mount m{0.6, 4.0, -3.0};
  const auto cloud = vlp16_frame(office, m, 5);
  const FloorPlane floor = travkit::pff::calibrate_floor(cloud);
  REQUIRE(floor.found);
  const travkit::Pose3d T = floor.T_base_sensor(Eigen::Vector3f::UnitX());
  const travkit::Pose3d truth = make_pose<double>(0.0, 0.0, m.height_m, deg_to_rad(m.roll_deg), deg_to_rad(m.pitch_deg), 0.0);
  // The same pose up to the small yaw a levelled x axis may differ by.
  CHECK((T.linear().col(2) - truth.linear().col(2)).norm() < deg_to_rad(0.5));
  CHECK(std::abs(T.translation().z() - m.height_m) < 0.02);
  // Heading: the sensor's x projected on the floor is the base's x.
  const Eigen::Vector3d x_in_base = T.linear() * Eigen::Vector3d::UnitX();
  CHECK(std::abs(x_in_base.y()) < 1e-6);
  CHECK(x_in_base.x() > 0.9);
  // with_floor copies it into PffParams.
  const travkit::pff::PffParams params = travkit::pff::with_floor({}, floor, Eigen::Vector3f::UnitX());
  CHECK(params.sensor_height_m() == Approx(floor.height_m));
}

TEST_CASE("floor calibration: simulated depth camera in its optical frame", "[pff][floor_calibration]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const travkit::sensors::PinholeIntrinsics k = travkit::sensors::kinect_preset();
  FloorCalibrationParams params;
  params.up_in_sensor = {0.0f, -1.0f, 0.0f};
  params.forward_in_sensor = {0.0f, 0.0f, 1.0f};
  params.max_tilt_deg = 45.0f;  // cameras look down steeply
  const Mount mounts[] = {{0.6, 0.0, 20.0}, {0.35, 2.0, 30.0}, {1.2, -3.0, 35.0}};
  std::uint64_t seed = 21;
  for (const Mount& m : mounts) {
    CAPTURE(m.height_m, m.roll_deg, m.pitch_deg);
    travkit::sim::DepthCameraSimulator camera(k, travkit::sim::RangeNoise::depth_camera_default(), seed++);
    const travkit::Pose2 start = office.robot_start;
    const travkit::Pose3d T_world_body = make_pose<double>(start.x, start.y, m.height_m, deg_to_rad(m.roll_deg),
                                                           deg_to_rad(m.pitch_deg), start.yaw);
    std::vector<std::uint16_t> mm;
    camera.render_mm(office.scene, travkit::sim::world_optical_from_body(T_world_body), mm);
    FloorCalibrator calibrator(params);
    check_mount(calibrator.fit_depth(mm.data(), k.width, k.height, k), m);
    // The same frame as a cloud.
    std::vector<Eigen::Vector3f> cloud;
    travkit::sensors::back_project(travkit::sensors::DepthRays(k), mm.data(), k.width, k.height, cloud);
    check_mount(calibrator.fit(cloud), m);
  }
}

TEST_CASE("floor calibration: a gravity vector narrows the search", "[pff][floor_calibration]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const Mount m{0.5, 25.0, -30.0};  // 38 deg off +z: outside the default 30 deg cone, so only gravity finds it
  const auto cloud = vlp16_frame(office, m, 9);
  const travkit::Pose3d truth = make_pose<double>(0.0, 0.0, m.height_m, deg_to_rad(m.roll_deg), deg_to_rad(m.pitch_deg), 0.0);
  const Eigen::Vector3f up_in_sensor = (truth.linear().transpose() * Eigen::Vector3d::UnitZ()).cast<float>();
  FloorCalibrator calibrator;
  const FloorPlane blind = calibrator.fit(cloud);
  CHECK((!blind.found || std::abs(blind.roll_deg - float(m.roll_deg)) > 5.0f));
  // An accelerometer reading 1 deg off the true up.
  const Eigen::Vector3f gravity =
      (Eigen::AngleAxisf(float(deg_to_rad(1.0)), Eigen::Vector3f::UnitX()) * up_in_sensor) * 9.81f;
  check_mount(calibrator.fit(cloud, gravity), m);
  CHECK_THROWS_WITH(calibrator.fit(cloud, Eigen::Vector3f::Zero()), Catch::Contains("gravity"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(calibrator.fit(cloud, Eigen::Vector3f(nan, 0.0f, 1.0f)), Catch::Contains("gravity"));
}

TEST_CASE("floor calibration: the floor, not the larger table top above it", "[pff][floor_calibration]") {
  // A 4 x 4 m table 0.75 m high, below a sensor at 1.2 m: the table top
  // holds more points than the floor around it.
  travkit::sim::Scene scene;
  scene.add_plane(travkit::sim::HorizontalPlane{0.0, {}});
  travkit::sim::add_block(scene, "table", {0.0, 0.0}, {4.0, 4.0, 0.05}, 0.0, 0.70);
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), 4);
  std::vector<travkit::sim::LidarPoint> cloud;
  lidar.simulate(scene, make_pose<double>(0.0, 0.0, 1.2, 0.0, deg_to_rad(10.0), 0.0), cloud);
  const FloorPlane floor = travkit::pff::calibrate_floor(cloud);
  REQUIRE(floor.found);
  CHECK(floor.height_m == Approx(1.2).margin(0.02));
  // With the lowest-plane rule off (only the best-supported plane counts),
  // the table wins: the rule is what finds the floor.
  FloorCalibrationParams best_only;
  best_only.lowest_plane_share = 1.0f;
  const FloorPlane table = travkit::pff::calibrate_floor(cloud, best_only);
  REQUIRE(table.found);
  CHECK(table.height_m == Approx(0.45).margin(0.03));
}

TEST_CASE("floor calibration: no floor, bad points, bad parameters", "[pff][floor_calibration]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  FloorCalibrator calibrator;
  SECTION("an empty cloud and an all-NaN cloud find nothing") {
    CHECK_FALSE(calibrator.fit(std::vector<Eigen::Vector3f>{}).found);
    const std::vector<Eigen::Vector3f> bad(500, Eigen::Vector3f(nan, inf, -inf));
    const FloorPlane floor = calibrator.fit(bad);
    CHECK_FALSE(floor.found);
    CHECK(floor.candidates == 0);
  }
  SECTION("a wall only is no floor") {
    std::vector<Eigen::Vector3f> wall;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) wall.emplace_back(2.0f, -1.0f + 0.05f * float(i), -1.0f + 0.05f * float(j));
    CHECK_FALSE(calibrator.fit(wall).found);
  }
  SECTION("NaN points among floor points are skipped") {
    std::vector<Eigen::Vector3f> cloud;
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 40; ++j) {
        cloud.emplace_back(0.5f + 0.1f * float(i), -2.0f + 0.1f * float(j), -0.8f);
        cloud.emplace_back(nan, 0.0f, 0.0f);
      }
    }
    const FloorPlane floor = calibrator.fit(cloud);
    REQUIRE(floor.found);
    CHECK(floor.height_m == Approx(0.8f).margin(1e-4));
    CHECK(floor.tilt_deg == Approx(0.0f).margin(0.01));
    CHECK(floor.inlier_share == Approx(1.0f));
  }
  SECTION("the same cloud and seed give the same plane") {
    const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
    const auto cloud = vlp16_frame(office, {0.7, 1.0, 2.0}, 8);
    const FloorPlane a = FloorCalibrator().fit(cloud), b = FloorCalibrator().fit(cloud);
    CHECK(a.height_m == b.height_m);
    CHECK(a.normal == b.normal);
  }
  SECTION("parameters") {
    const auto rejects = [](auto&& edit, const char* name) {
      FloorCalibrationParams p;
      edit(p);
      CHECK_THROWS_WITH(p.validate(), Catch::Contains(name));
      CHECK_THROWS_WITH(FloorCalibrator(p), Catch::Contains(name));
    };
    rejects([](FloorCalibrationParams& p) { p.up_in_sensor.setZero(); }, "up_in_sensor");
    rejects([](FloorCalibrationParams& p) { p.forward_in_sensor = {0.0f, 0.0f, 2.0f}; }, "parallel");
    rejects([&](FloorCalibrationParams& p) { p.max_tilt_deg = nan; }, "max_tilt_deg");
    rejects([](FloorCalibrationParams& p) { p.min_height_m = 5.0f; }, "min_height_m");
    rejects([&](FloorCalibrationParams& p) { p.max_range_m = inf; }, "max_range_m");
    rejects([](FloorCalibrationParams& p) { p.inlier_distance_m = 0.0f; }, "inlier_distance_m");
    rejects([](FloorCalibrationParams& p) { p.iterations = 0; }, "iterations");
    rejects([](FloorCalibrationParams& p) { p.max_samples = 3; }, "max_samples");
    rejects([](FloorCalibrationParams& p) { p.lowest_plane_share = 0.0f; }, "lowest_plane_share");
    rejects([](FloorCalibrationParams& p) { p.min_inliers = 2; }, "min_inliers");
    FloorTrackerParams t;
    t.smoothing = 0.0f;
    CHECK_THROWS_WITH(FloorTracker(t), Catch::Contains("smoothing"));
    t = {};
    t.lost_frames = 0;
    CHECK_THROWS_WITH(FloorTracker(t), Catch::Contains("lost_frames"));
  }
}

TEST_CASE("floor tracker: follows a slowly changing mount, refits after a jump", "[pff][floor_calibration]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  FloorTracker tracker;
  std::uint64_t seed = 40;
  // The robot drives 1 m while its suspension sinks 3 cm and pitches 2 deg.
  for (int frame = 0; frame <= 20; ++frame) {
    const double s = double(frame) / 20.0;
    const Mount m{0.60 - 0.03 * s, 0.0, 2.0 * s};
    const FloorPlane& floor = tracker.update(vlp16_frame(office, m, seed++, 0.05 * double(frame)));
    REQUIRE(floor.found);
    if (frame >= 6) {  // the smoothing's lag has settled to a fraction of the motion per frame
      CHECK(std::abs(double(floor.height_m) - m.height_m) < 0.01);
      CHECK(std::abs(double(floor.pitch_deg) - m.pitch_deg) < 0.5);
    }
  }
  CHECK(tracker.full_fits() == 1);
  // A new mount 25 cm higher: the band loses the floor, and after
  // lost_frames frames a full fit finds it again.
  const Mount raised{0.85, 0.0, 0.0};
  for (int frame = 0; frame < 5; ++frame) tracker.update(vlp16_frame(office, raised, seed++));
  CHECK(tracker.full_fits() == 2);
  check_mount(tracker.plane(), raised);
}
