#include "travkit/sim/stepper_lidar_sim.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"

using travkit::sensors::StepperLidar;
using travkit::sensors::StepperLidarParams;
using travkit::sensors::StepperReading;
using travkit::sim::Box;
using travkit::sim::NoiseSource;
using travkit::sim::Scene;
using travkit::sim::StepperErrorReading;
using travkit::sim::simulate_stepper_points;
using travkit::sim::simulate_stepper_scan;
using Catch::Contains;

namespace {

/// The floor and a wall whose face is x = 3 m, seen from 0.5 m above the floor.
Scene wall_and_floor() {
  Scene s;
  s.add_plane({0.0, {}});
  s.add_box(Box::axis_aligned({3.0, -100.0, 0.0}, {3.2, 100.0, 100.0}));
  return s;
}
const travkit::Pose3d kScanner = travkit::make_pose<double>(0.0, 0.0, 0.5);

}  // namespace

TEST_CASE("stepper LiDAR: 800 x 400 readings in acquisition order", "[sim][stepper]") {
  const StepperLidar lidar{StepperLidarParams{}};
  std::vector<StepperReading> readings;
  simulate_stepper_scan(wall_and_floor(), kScanner, lidar, nullptr, readings);
  REQUIRE(readings.size() == 320000);
  for (std::uint32_t a = 0; a < 800; a += 37) {
    for (std::uint32_t e = 0; e < 400; e += 11) {
      const StepperReading& r = readings[lidar.reading_index(a, e)];
      REQUIRE(r.azimuth_step == a);
      REQUIRE(r.elevation_step == e);
    }
  }
  // Column 400 looks along +x (phi = 0). Step 0 points 30 deg down: the floor
  // 0.5 m below is 1 m away; the last step is 14.9 deg up, onto the wall.
  CHECK(double(readings[lidar.reading_index(400, 0)].range_m) == Approx(1.0).epsilon(1e-6));
  const double theta_last = travkit::deg_to_rad(120.0 - 399.0 * 45.0 / 400.0);
  CHECK(double(readings[lidar.reading_index(400, 399)].range_m) == Approx(3.0 / std::sin(theta_last)).epsilon(1e-6));
}

TEST_CASE("stepper LiDAR: the points rebuild the wall and the floor", "[sim][stepper]") {
  const StepperLidar lidar{StepperLidarParams{}};
  std::vector<StepperReading> readings;
  simulate_stepper_scan(wall_and_floor(), kScanner, lidar, nullptr, readings);
  std::size_t errors = 0;
  for (const StepperReading& r : readings) {
    if (r.range_m == 0.f) ++errors;
    else CHECK((r.range_m >= 0.05f && r.range_m <= 40.f));
  }
  // Column 0 (phi = -90 deg) runs parallel to the wall: its upward beams find nothing.
  CHECK(readings[lidar.reading_index(0, 399)].range_m == 0.f);
  CHECK(errors > 0);

  const std::vector<Eigen::Vector3f> points = simulate_stepper_points(wall_and_floor(), kScanner, lidar, nullptr);
  CHECK(points.size() == readings.size() - errors);
  std::size_t on_wall = 0, on_floor = 0;
  for (const Eigen::Vector3f& p : points) {
    const bool wall = std::abs(double(p.x()) - 3.0) < 1e-4 && p.z() >= -0.5f;
    const bool floor = std::abs(double(p.z()) + 0.5) < 1e-4 && p.x() <= 3.f;
    REQUIRE((wall || floor));
    on_wall += wall;
    on_floor += floor;
  }
  CHECK(on_wall > 10000);
  CHECK(on_floor > 10000);
}

TEST_CASE("stepper LiDAR: the error reading is configurable", "[sim][stepper]") {
  StepperLidarParams params;
  params.azimuth_steps = 200;  // 0.9 deg: a full step
  params.elevation_steps = 50;
  const StepperLidar lidar{params};
  std::vector<StepperReading> readings;
  simulate_stepper_scan(Scene{}, kScanner, lidar, nullptr, readings, StepperErrorReading{-1.f});
  REQUIRE(readings.size() == 10000);
  for (const StepperReading& r : readings) CHECK(r.range_m == -1.f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  simulate_stepper_scan(Scene{}, kScanner, lidar, nullptr, readings, StepperErrorReading{nan});
  for (const StepperReading& r : readings) CHECK(std::isnan(r.range_m));
  REQUIRE_THROWS_WITH(simulate_stepper_scan(Scene{}, kScanner, lidar, nullptr, readings, StepperErrorReading{1.f}),
                      Contains("StepperErrorReading: range_m = 1 must lie outside [range_min_m = 0.05"));
}

TEST_CASE("stepper LiDAR noise: dropouts become error readings, seeded", "[sim][stepper]") {
  StepperLidarParams params;
  params.azimuth_steps = 200;
  params.elevation_steps = 50;
  const StepperLidar lidar{params};
  std::vector<StepperReading> exact, noisy, again;
  simulate_stepper_scan(wall_and_floor(), kScanner, lidar, nullptr, exact);
  NoiseSource noise({true, 0.025, 0.0, 0.2}, 21), same({true, 0.025, 0.0, 0.2}, 21);
  simulate_stepper_scan(wall_and_floor(), kScanner, lidar, &noise, noisy);
  simulate_stepper_scan(wall_and_floor(), kScanner, lidar, &same, again);
  std::size_t valid = 0, lost = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    REQUIRE(noisy[i].range_m == again[i].range_m);
    if (exact[i].range_m == 0.f) continue;
    ++valid;
    if (noisy[i].range_m == 0.f) ++lost;
    else CHECK(std::abs(double(noisy[i].range_m - exact[i].range_m)) < 6.0 * 0.025);
  }
  CHECK(double(lost) / double(valid) == Approx(0.2).margin(0.04));
}
