#include "travkit/sim/lidar2d_sim.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::sim::Box;
using travkit::sim::NoiseSource;
using travkit::sim::RangeNoise;
using travkit::sim::Scene;
using travkit::sim::simulate_scan;
using travkit::sensors::Lidar2dParams;
using Catch::Contains;

namespace {

/// A wall 2 m high whose front face is the plane x = distance.
Scene wall_at(double distance) {
  Scene s;
  s.add_plane({0.0, {}});
  s.add_box(Box::axis_aligned({distance, -100.0, 0.0}, {distance + 0.2, 100.0, 2.0}));
  return s;
}

const travkit::Pose3d kLevel = travkit::make_pose<double>(0.0, 0.0, 0.25);

}  // namespace

TEST_CASE("2D LiDAR: beam count and header fields of make_empty_scan", "[sim][lidar2d]") {
  const Lidar2dParams params = travkit::sensors::hokuyo_utm30lx();
  LaserScan scan;
  simulate_scan(wall_at(3.0), kLevel, params, nullptr, scan);
  const LaserScan empty = travkit::sensors::make_empty_scan(params);
  CHECK(scan.size() == 1081);
  CHECK(scan.angle_min == empty.angle_min);
  CHECK(scan.angle_max == empty.angle_max);
  CHECK(scan.angle_increment == empty.angle_increment);
  CHECK(scan.time_increment == empty.time_increment);
  CHECK(scan.range_max == empty.range_max);
  CHECK(scan.intensities.empty());
}

TEST_CASE("2D LiDAR: a wall at d reads d / cos(angle), +inf where no wall is", "[sim][lidar2d]") {
  const Lidar2dParams params;  // 360 beams of 1 deg, 30 m
  LaserScan scan;
  simulate_scan(wall_at(3.0), kLevel, params, nullptr, scan);
  REQUIRE(scan.size() == 360);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double angle = double(params.angle_min_rad) + double(i) * double(params.angle_increment_rad);
    const double expected = std::cos(angle) > 0.0 ? 3.0 / std::cos(angle) : std::numeric_limits<double>::infinity();
    if (expected <= 30.0) {
      ++hits;
      CHECK(double(scan.ranges[i]) == Approx(expected).epsilon(1e-6));
      CHECK(scan.is_hit(scan.ranges[i]));
    } else {
      CHECK(scan.ranges[i] == std::numeric_limits<float>::infinity());
    }
  }
  CHECK(hits == 2 * 84 + 1);  // cos(angle) >= 0.1 up to 84.26 deg each side

  simulate_scan(Scene{}, kLevel, params, nullptr, scan);
  for (float r : scan.ranges) CHECK(r == std::numeric_limits<float>::infinity());
}

TEST_CASE("2D LiDAR: the mount height decides whether a low box is seen", "[sim][lidar2d]") {
  Scene scene;
  scene.add_plane({0.0, {}});
  scene.add_box(Box::axis_aligned({2.0, -0.2, 0.0}, {2.4, 0.2, 0.20}));  // 20 cm high
  Lidar2dParams params;
  LaserScan scan;
  const std::size_t ahead = 180;  // angle_min = -pi, 1 deg beams: beam 180 points along +x
  params.mount_height_m = 0.25f;
  simulate_scan(scene, Pose2{}, params, nullptr, scan);
  CHECK(scan.ranges[ahead] == std::numeric_limits<float>::infinity());
  params.mount_height_m = 0.15f;
  simulate_scan(scene, Pose2{}, params, nullptr, scan);
  CHECK(double(scan.ranges[ahead]) == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("2D LiDAR: a Pose2 places and turns the scan", "[sim][lidar2d]") {
  Scene scene;
  scene.add_box(Box::axis_aligned({-100.0, 4.0, 0.0}, {100.0, 4.2, 2.0}));  // wall y = 4
  Lidar2dParams params;
  params.mount_height_m = 0.3f;
  LaserScan scan;
  // Facing +y from (1, 1): beam 180 (straight ahead) meets the wall after 3 m.
  simulate_scan(scene, Pose2{1.0, 1.0, travkit::kPi<double> / 2}, params, nullptr, scan);
  CHECK(double(scan.ranges[180]) == Approx(3.0).epsilon(1e-6));
  CHECK(double(scan.ranges[180 + 30]) == Approx(3.0 / std::cos(travkit::deg_to_rad(30.0))).epsilon(1e-6));
  CHECK(scan.ranges[0] == std::numeric_limits<float>::infinity());  // facing away
}

TEST_CASE("2D LiDAR noise: nullable, seeded, dropouts read NaN", "[sim][lidar2d]") {
  const Lidar2dParams params = travkit::sensors::rplidar_a3();  // 1600 beams
  LaserScan exact, noisy, again;
  simulate_scan(wall_at(3.0), kLevel, params, nullptr, exact);
  NoiseSource noise({true, 0.02, 0.0, 0.0}, 77), same({true, 0.02, 0.0, 0.0}, 77);
  simulate_scan(wall_at(3.0), kLevel, params, &noise, noisy);
  simulate_scan(wall_at(3.0), kLevel, params, &same, again);
  CHECK(noisy.ranges == again.ranges);
  double sum_sq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    if (!std::isfinite(exact.ranges[i])) continue;
    const double e = double(noisy.ranges[i]) - double(exact.ranges[i]);
    sum_sq += e * e;
    ++n;
  }
  CHECK(std::sqrt(sum_sq / double(n)) == Approx(0.02).epsilon(0.1));  // about 700 beams

  NoiseSource lossy({true, 0.0, 0.0, 0.5}, 3);
  simulate_scan(wall_at(3.0), kLevel, params, &lossy, noisy);
  std::size_t lost = 0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    if (std::isnan(noisy.ranges[i])) ++lost;
    else CHECK(noisy.ranges[i] == exact.ranges[i]);
  }
  CHECK(double(lost) / double(n) == Approx(0.5).margin(0.1));
}

TEST_CASE("2D LiDAR simulation validates the params", "[sim][lidar2d]") {
  Lidar2dParams bad;
  bad.range_max_m = 0.05f;
  LaserScan scan;
  REQUIRE_THROWS_WITH(simulate_scan(Scene{}, kLevel, bad, nullptr, scan), Contains("Lidar2dParams: range_min_m"));
}
