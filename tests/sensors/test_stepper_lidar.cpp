#include "travkit/sensors/stepper_lidar.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

namespace {
using namespace travkit::sensors;
using travkit::deg_to_rad;
using Catch::Contains;
}  // namespace

TEST_CASE("stepper LiDAR angles at the corners of the sweep", "[sensors][stepper_lidar]") {
  const StepperLidar lidar{StepperLidarParams{}};
  const auto check = [&](std::uint32_t a, std::uint32_t e, double theta_deg, double phi_deg) {
    const StepperAngles angles = lidar.angles(a, e);
    CHECK(angles.theta_rad == Approx(deg_to_rad(theta_deg)).margin(1e-6));
    CHECK(angles.phi_rad == Approx(deg_to_rad(phi_deg)).margin(1e-6));
  };
  // 180 deg / 800 = 0.225 deg per column, 45 deg / 400 = 0.1125 deg per row.
  check(0, 0, 120.0, -90.0);
  check(799, 0, 120.0, -90.0 + 799 * 0.225);
  check(0, 399, 120.0 - 399 * 0.1125, -90.0);
  check(799, 399, 120.0 - 399 * 0.1125, 89.775);
  check(400, 0, 120.0, 0.0);
  // The default sweep starts below the horizon (the floor) and ends above it.
  CHECK(lidar.angles(0, 0).theta_rad > deg_to_rad(90.f));
  CHECK(lidar.angles(0, 399).theta_rad < deg_to_rad(90.f));
  CHECK(lidar.reading_index(0, 0) == 0);
  CHECK(lidar.reading_index(0, 399) == 399);
  CHECK(lidar.reading_index(1, 0) == 400);
  CHECK(lidar.reading_index(799, 399) == 319999);
}

TEST_CASE("stepper LiDAR readings become points by Eq. 1", "[sensors][stepper_lidar]") {
  const StepperLidar lidar{StepperLidarParams{}};
  // Column 400 looks along +x; row 0 is 30 deg below the horizon.
  const Eigen::Vector3f p = lidar.to_cartesian({400, 0, 2.f});
  CHECK(p.x() == Approx(2.0 * std::sin(deg_to_rad(120.0))).margin(1e-5));
  CHECK(p.y() == Approx(0.0).margin(1e-5));
  CHECK(p.z() == Approx(-1.0).margin(1e-5));
  const StepperAngles a = lidar.angles(123, 321);
  CHECK((lidar.to_cartesian({123, 321, 7.5f}) - to_cartesian_polar(7.5f, a.theta_rad, a.phi_rad)).norm() < 1e-6f);

  const auto is_nan = [](const Eigen::Vector3f& q) { return q.array().isNaN().all(); };
  CHECK(is_nan(lidar.to_cartesian({0, 0, 0.01f})));   // below 0.05 m
  CHECK(is_nan(lidar.to_cartesian({0, 0, 41.f})));    // beyond 40 m
  CHECK(is_nan(lidar.to_cartesian({0, 0, std::numeric_limits<float>::quiet_NaN()})));
  CHECK(is_nan(lidar.to_cartesian({800, 0, 1.f})));   // past the last column
  CHECK(is_nan(lidar.to_cartesian({0, 400, 1.f})));   // past the last row
}

TEST_CASE("scan plan: 800 x 400 = 320,000 readings in about 17 min", "[sensors][stepper_lidar]") {
  const ScanPlan plan = plan_scan(StepperLidarParams{});
  CHECK(plan.readings == 320000);
  CHECK(plan.scan_time_s / 60.0 == Approx(17.0).margin(0.25));
  CHECK(plan.azimuth_resolution_deg == Approx(0.225));
  CHECK(plan.elevation_resolution_deg == Approx(0.1125));

  // Every configuration the paper tried is valid, and time is linear in steps.
  for (const std::uint32_t elevation : {200u, 400u}) {
    for (const std::uint32_t azimuth : {200u, 400u, 800u, 1600u, 3200u}) {
      StepperLidarParams p;
      p.azimuth_steps = azimuth;
      p.elevation_steps = elevation;
      const ScanPlan q = plan_scan(p);
      CHECK(q.readings == std::uint64_t(azimuth) * elevation);
      CHECK(q.scan_time_s == Approx(plan.scan_time_s * azimuth / 800.0 * elevation / 400.0));
      CHECK(q.azimuth_resolution_deg == Approx(180.0 / azimuth));
    }
  }
  StepperLidarParams bad;
  bad.azimuth_steps = 0;
  REQUIRE_THROWS_WITH(plan_scan(bad), Contains("azimuth_steps = 0"));
}

TEST_CASE("StepperLidarParams::validate names the field and its range", "[sensors][stepper_lidar]") {
  const auto with = [](auto change) {
    StepperLidarParams p;
    change(p);
    return p;
  };
  REQUIRE_NOTHROW(StepperLidarParams{}.validate());
  REQUIRE_THROWS_WITH(with([](auto& p) { p.full_step_deg = 0.f; }).validate(),
                      Contains("full_step_deg = 0 must be in (0, 90]"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.microstepping = 3; }).validate(),
                      Contains("microstepping = 3 must be one of 1, 2, 4, 8, 16"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.microstepping = 32; }).validate(), Contains("microstepping = 32"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.azimuth_span_deg = 400.f; }).validate(),
                      Contains("azimuth_span_deg = 400 must be in (0, 360]"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.elevation_span_deg = 0.f; }).validate(),
                      Contains("elevation_span_deg = 0 must be in (0, 180]"));
  // 180 deg / 700 is 4.57 microsteps of 0.05625 deg.
  REQUIRE_THROWS_WITH(with([](auto& p) { p.azimuth_steps = 700; }).validate(),
                      Contains("azimuth_steps = 700 must be >= 1 and make span / steps a whole number of microsteps"));
  // 45 deg / 1600 is half a microstep.
  REQUIRE_THROWS_WITH(with([](auto& p) { p.elevation_steps = 1600; }).validate(),
                      Contains("elevation_steps = 1600 must be >= 1"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.elevation_steps = 0; }).validate(), Contains("elevation_steps = 0"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.azimuth_start_deg = std::numeric_limits<float>::quiet_NaN(); }).validate(),
                      Contains("azimuth_start_deg = nan must be finite"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.elevation_start_deg = 30.f; }).validate(),
                      Contains("elevation_start_deg = 30 must be in [elevation_span_deg = 45, 180]"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.range_min_m = -0.1f; }).validate(),
                      Contains("range_min_m = -0.1 must be in [0, range_max_m = 40)"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.range_max_m = std::numeric_limits<float>::infinity(); }).validate(),
                      Contains("range_max_m = inf must be finite"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.reading_time_s = 0.f; }).validate(),
                      Contains("reading_time_s = 0 must be finite and > 0"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.step_settle_s = -1.f; }).validate(),
                      Contains("step_settle_s = -1 must be finite and >= 0"));
  REQUIRE_THROWS_WITH(StepperLidar(with([](auto& p) { p.microstepping = 5; })), Contains("microstepping = 5"));
}

TEST_CASE("a tiny full step cannot let an absurd step count through", "[sensors][stepper_lidar]") {
  // Found by fuzz_stepper_mapper: with full_step_deg = 1e-30 every span /
  // steps is a "whole number" of microsteps, so 4e9 readings per sweep passed
  // and StepperSliceMapper tried to tabulate 32 GB of sines.
  StepperLidarParams p;
  p.full_step_deg = 1e-30f;
  p.microstepping = 1;
  p.azimuth_steps = 4000000000u;
  REQUIRE_THROWS_WITH(p.validate(), Contains("azimuth_steps = 4000000000 must be <= kMaxSteps = 65536"));
  p.azimuth_steps = StepperLidarParams::kMaxSteps;
  p.elevation_steps = StepperLidarParams::kMaxSteps + 1;
  REQUIRE_THROWS_WITH(p.validate(), Contains("elevation_steps = 65537 must be <= kMaxSteps"));
  p.elevation_steps = 400;
  REQUIRE_NOTHROW(p.validate());
}
