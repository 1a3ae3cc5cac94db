#include "travkit/sim/vlp16_sim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/point_traits.hpp"
#include "travkit/core/pose.hpp"

using travkit::sim::Box;
using travkit::sim::LidarPoint;
using travkit::sim::RangeNoise;
using travkit::sim::Scene;
using travkit::sim::Vlp16Simulator;
using travkit::sensors::Vlp16Geometry;
using travkit::sensors::Vlp16Params;
using Catch::Contains;

namespace {

constexpr double kXMin = -4.0, kXMax = 5.0, kYMin = -3.0, kYMax = 3.5, kCeiling = 3.0;

/// A closed room: floor and ceiling planes and four wall boxes around the interior.
Scene room() {
  Scene s;
  s.add_plane({0.0, {}});
  s.add_plane({kCeiling, {}});
  s.add_box(Box::axis_aligned({kXMin - 0.2, kYMin - 0.2, 0.0}, {kXMin, kYMax + 0.2, kCeiling}));
  s.add_box(Box::axis_aligned({kXMax, kYMin - 0.2, 0.0}, {kXMax + 0.2, kYMax + 0.2, kCeiling}));
  s.add_box(Box::axis_aligned({kXMin, kYMin - 0.2, 0.0}, {kXMax, kYMin, kCeiling}));
  s.add_box(Box::axis_aligned({kXMin, kYMax, 0.0}, {kXMax, kYMax + 0.2, kCeiling}));
  return s;
}

/// Closed form: distance from o along unit d to the inside of the room.
double room_range(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const std::array<double, 3> lo{kXMin, kYMin, 0.0}, hi{kXMax, kYMax, kCeiling};
  double t = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (d[i] > 0.0) t = std::min(t, (hi[std::size_t(i)] - o[i]) / d[i]);
    if (d[i] < 0.0) t = std::min(t, (lo[std::size_t(i)] - o[i]) / d[i]);
  }
  return t;
}

Eigen::Vector3d xyz(const LidarPoint& p) { return {double(p.x), double(p.y), double(p.z)}; }

}  // namespace

TEST_CASE("VLP-16 in a closed room: every ray returns, at the closed-form range", "[sim][vlp16]") {
  STATIC_REQUIRE(travkit::is_point_v<LidarPoint>);
  const Vlp16Geometry geometry = Vlp16Geometry::default_geometry();
  Vlp16Simulator lidar(geometry, Vlp16Params{}, RangeNoise::none(), 1);
  const travkit::Pose3d T_world_sensor = travkit::make_pose<double>(0.3, -0.2, 1.2, 0.0, 0.0, 0.3);
  std::vector<LidarPoint> cloud;
  lidar.simulate(room(), T_world_sensor, cloud);

  REQUIRE(lidar.columns() == 1800);
  REQUIRE(cloud.size() == 16 * 1800);
  REQUIRE(lidar.rays_per_revolution() == travkit::sensors::points_per_revolution(Vlp16Params{}));
  std::array<std::size_t, 16> per_ring{};
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const LidarPoint& p = cloud[i];
    const std::size_t column = i / 16, laser = i % 16;
    // Firing order: column-major, lasers by id, the head turning clockwise.
    REQUIRE(p.ring == geometry.ring_of_laser(laser));
    const double azimuth = travkit::wrap_to_pi(-double(column) * travkit::deg_to_rad(0.2));
    REQUIRE(std::abs(travkit::angle_difference(double(p.azimuth_rad), azimuth)) < 1e-6);
    REQUIRE((p.azimuth_rad >= -travkit::kPi<float> && p.azimuth_rad < travkit::kPi<float>));
    const Eigen::Vector3d v = xyz(p);
    REQUIRE(std::atan2(v.z(), v.head<2>().norm()) == Approx(geometry.ring_elevation_rad(p.ring)).margin(1e-6));
    REQUIRE(std::abs(travkit::angle_difference(std::atan2(v.y(), v.x()), azimuth)) < 1e-6);
    const Eigen::Vector3d d_world = T_world_sensor.linear() * v.normalized();
    REQUIRE(v.norm() == Approx(room_range(T_world_sensor.translation(), d_world)).margin(1e-5));
    ++per_ring[p.ring];
  }
  for (std::size_t n : per_ring) CHECK(n == 1800);
}

TEST_CASE("VLP-16 keeps only returns within range_min..range_max", "[sim][vlp16]") {
  Scene floor_only;
  floor_only.add_plane({0.0, {}});
  const travkit::Pose3d T_world_sensor = travkit::make_pose<double>(0.0, 0.0, 1.0);
  std::vector<LidarPoint> cloud;
  Vlp16Params params;
  // The 8 downward lasers (-15 .. -1 deg) meet the floor at 1 / sin(|elevation|) <= 57.3 m.
  Vlp16Simulator(Vlp16Geometry::default_geometry(), params, RangeNoise::none(), 1)
      .simulate(floor_only, T_world_sensor, cloud);
  CHECK(cloud.size() == 8 * 1800);
  params.range_max_m = 4.f;  // only -15 deg, at 3.86 m
  Vlp16Simulator(Vlp16Geometry::default_geometry(), params, RangeNoise::none(), 1)
      .simulate(floor_only, T_world_sensor, cloud);
  REQUIRE(cloud.size() == 1800);
  for (const LidarPoint& p : cloud) {
    CHECK(p.ring == 0);
    CHECK(xyz(p).norm() == Approx(1.0 / std::sin(travkit::deg_to_rad(15.0))).margin(1e-5));
  }
  params.range_max_m = 100.f;
  params.range_min_m = 4.f;  // -15 deg drops out, -13 deg (4.45 m) stays
  Vlp16Simulator(Vlp16Geometry::default_geometry(), params, RangeNoise::none(), 1)
      .simulate(floor_only, T_world_sensor, cloud);
  CHECK(cloud.size() == 7 * 1800);
  for (const LidarPoint& p : cloud) CHECK(xyz(p).norm() >= 4.0);
}

TEST_CASE("VLP-16 points are in the sensor frame; intensity is the incidence cosine", "[sim][vlp16]") {
  Scene wall;  // the plane x = 2 of the world, seen by a sensor turned left by 90 deg
  wall.add_box(Box::axis_aligned({2.0, -500.0, -500.0}, {2.2, 500.0, 500.0}));
  Vlp16Simulator lidar(Vlp16Geometry::default_geometry(), Vlp16Params{}, RangeNoise::none(), 1);
  std::vector<LidarPoint> cloud;
  lidar.simulate(wall, travkit::make_pose<double>(0.0, 0.0, 0.0, 0.0, 0.0, travkit::kPi<double> / 2), cloud);
  REQUIRE(cloud.size() > 16 * 800);
  const LidarPoint* straight = nullptr;  // ring 8 (+1 deg) facing the wall
  for (const LidarPoint& p : cloud) {
    CHECK(double(p.y) == Approx(-2.0).margin(1e-5));
    CHECK((p.intensity > 0.f && p.intensity <= 1.f));
    if (p.ring == 8 && std::abs(double(p.azimuth_rad) + travkit::kPi<double> / 2) < 1e-6) straight = &p;
  }
  REQUIRE(straight != nullptr);
  CHECK(double(straight->intensity) == Approx(std::cos(travkit::deg_to_rad(1.0))).epsilon(1e-6));
}

TEST_CASE("VLP-16 reuses the output vector", "[sim][vlp16]") {
  Vlp16Simulator lidar(Vlp16Geometry::default_geometry(), Vlp16Params{}, RangeNoise::none(), 1);
  std::vector<LidarPoint> cloud;
  lidar.simulate(room(), travkit::make_pose<double>(0.0, 0.0, 1.0), cloud);
  const LidarPoint* data = cloud.data();
  lidar.simulate(room(), travkit::make_pose<double>(1.0, 0.5, 1.5), cloud);
  CHECK(cloud.data() == data);
  CHECK(cloud.size() == 16 * 1800);
}

TEST_CASE("VLP-16 noise: sigma, dropouts and a fixed seed", "[sim][vlp16]") {
  const travkit::Pose3d T_world_sensor = travkit::make_pose<double>(0.0, 0.0, 1.5);
  const auto run = [&](std::uint64_t seed) {
    Vlp16Simulator lidar(Vlp16Geometry::default_geometry(), Vlp16Params{}, RangeNoise::lidar_default(), seed);
    std::vector<LidarPoint> cloud;
    lidar.simulate(room(), T_world_sensor, cloud);
    return cloud;
  };
  const std::vector<LidarPoint> a = run(5), b = run(5), c = run(6);
  // 0.5 % of 28,800 = 144 dropouts expected, sigma 12.
  CHECK(28800 - a.size() == Approx(144).margin(60));
  double sum_sq = 0.0;
  for (const LidarPoint& p : a) {
    const Eigen::Vector3d v = xyz(p);
    const double e = v.norm() - room_range(T_world_sensor.translation(), v.normalized());
    sum_sq += e * e;
  }
  CHECK(std::sqrt(sum_sq / double(a.size())) == Approx(0.03).epsilon(0.05));
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) REQUIRE((a[i].x == b[i].x && a[i].z == b[i].z));
  CHECK((a.size() != c.size() || a[0].x != c[0].x));
}

TEST_CASE("VLP-16 simulator validates its settings", "[sim][vlp16]") {
  Vlp16Params bad;
  bad.azimuth_resolution_deg = 0.05f;
  REQUIRE_THROWS_WITH(Vlp16Simulator(Vlp16Geometry::default_geometry(), bad, RangeNoise::none(), 1),
                      Contains("azimuth_resolution_deg"));
  RangeNoise noise;
  noise.sigma_m = -1.0;
  REQUIRE_THROWS_WITH(Vlp16Simulator(Vlp16Geometry::default_geometry(), Vlp16Params{}, noise, 1),
                      Contains("RangeNoise: sigma_m"));
}
