#include <catch2/catch.hpp>

#include "travkit/pff/filter.hpp"
#include "travkit/pff/params.hpp"

using Catch::Contains;
using travkit::pff::PffParams;

TEST_CASE("default PffParams are valid and match the paper's setup", "[pff][params]") {
  const PffParams p;
  REQUIRE_NOTHROW(p.validate());
  CHECK(p.resolution_deg == 0.4f);
  CHECK(p.robot_height_m == 0.40f);
  CHECK(PffParams::with_sensor_height(0.25f).sensor_height_m() == 0.25f);
}

TEST_CASE("PffParams::validate names the field and its range", "[pff][params]") {
  PffParams p;
  auto fails_with = [&](const char* text) {
    REQUIRE_THROWS_WITH(p.validate(), Contains(text));
    REQUIRE_THROWS_AS(travkit::pff::Filter(p), travkit::Error);
    p = PffParams{};
  };
  p.robot_height_m = 0.0f;
  fails_with("robot_height_m = 0 must be finite and > 0");
  p.T_base_sensor.translation().x() = std::numeric_limits<double>::quiet_NaN();
  fails_with("T_base_sensor has a non-finite entry");
  p.T_base_sensor.linear() *= 2.0;
  fails_with("rotation is not orthonormal");
  p.floor_tolerance_m = -0.01f;
  fails_with("floor_tolerance_m = -0.01 must be finite and >= 0");
  p.min_obstacle_height_m = 0.01f;
  fails_with("min_obstacle_height_m = 0.01 must be in [floor_tolerance_m = 0.03");
  p.min_obstacle_height_m = 0.5f;
  fails_with("robot_height_m = 0.4]");
  p.hole_depth_m = 0.01f;
  fails_with("hole_depth_m = 0.01 must be finite and >= floor_tolerance_m");
  p.fov_deg = 0.0f;
  fails_with("fov_deg = 0 must be in (0, 360]");
  p.fov_deg = 361.0f;
  fails_with("fov_deg = 361 must be in (0, 360]");
  p.resolution_deg = 0.0f;
  fails_with("resolution_deg = 0 must be in (0, fov_deg = 360]");
  p.resolution_deg = -1.0f;
  fails_with("resolution_deg = -1");
  p.resolution_deg = 1e-6f;
  fails_with("gives more than 262144 bins");
  p.resolution_deg = 0.0013f;  // just under 360 / 2^18: bins narrower than the angle's error margin
  fails_with("gives more than 262144 bins");
  p.resolution_deg = 0.0014f;
  REQUIRE_NOTHROW(p.validate());
  p.range_min_m = 0.0f;
  fails_with("must satisfy 0.0001 <= range_min_m < range_max_m < inf");
  p.range_min_m = 1e-20f;  // positive, but its square is 0 in float: a point above the sensor would pass
  fails_with("range_min_m = 1e-20");
  p.range_min_m = travkit::pff::PffParams::kMinRangeM;
  REQUIRE_NOTHROW(p.validate());
  p.range_min_m = 0.05f;
  p.range_max_m = 0.01f;
  fails_with("range_max_m = 0.01");
  p.min_hole_points = 0;
  fails_with("min_hole_points = 0 must be >= 1");
  p.wall_policy = travkit::pff::StairWallPolicy::kFixedDistance;
  p.fixed_wall_distance_m = 100.0f;
  fails_with("fixed_wall_distance_m = 100 must be in [range_min_m, range_max_m)");
}

TEST_CASE("PffParams::validate refuses a bin finer than 360 / 2^18 deg even in a tiny field of view",
          "[pff][params][fuzz]") {
  // Found by fuzz_pff_params: fov_deg = resolution_deg = 1.4e-16 is one bin,
  // so the bin-count check passed, but a point's bin position (angle / R,
  // ~1e16) overflowed the int conversion in the angle kernel (undefined).
  PffParams p;
  p.fov_deg = 1.4324054e-16f;
  p.resolution_deg = 1.4324054e-16f;
  CHECK_THROWS_WITH(p.validate(), Contains("it must be >= 0.00137"));
  CHECK_THROWS_AS(travkit::pff::Filter(p), travkit::Error);
  p.fov_deg = 0.002f;  // the smallest R is still allowed in a small field of view
  p.resolution_deg = 0.0014f;
  REQUIRE_NOTHROW(p.validate());
}

TEST_CASE("validate_against_sensor warns when R is finer than the sensor", "[pff][params]") {
  PffParams p;
  p.resolution_deg = 0.1f;
  CHECK(p.validate_against_sensor(0.2f) == PffParams::SensorCheck::kFinerThanSensor);
  CHECK(p.validate_against_sensor(0.09375f) == PffParams::SensorCheck::kOk);  // Astra
  p.resolution_deg = 0.4f;
  CHECK(p.validate_against_sensor(0.4f) == PffParams::SensorCheck::kOk);
}
