#include "travkit/sensors/lidar2d.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

namespace {
using namespace travkit::sensors;
using travkit::deg_to_rad;
using travkit::kPi;
using Catch::Contains;
}  // namespace

TEST_CASE("2D LiDAR presets have the documented beam counts", "[sensors][lidar2d]") {
  const Lidar2dParams a3 = rplidar_a3();
  REQUIRE_NOTHROW(a3.validate());
  CHECK(beam_count(a3) == 1600);
  CHECK(a3.range_max_m == 25.f);
  // 360 deg: the beam after the last one would be the first one again.
  CHECK(a3.angle_max_rad + a3.angle_increment_rad - a3.angle_min_rad == Approx(2 * kPi<float>));

  const Lidar2dParams hokuyo = hokuyo_utm30lx();
  REQUIRE_NOTHROW(hokuyo.validate());
  CHECK(beam_count(hokuyo) == 1081);
  CHECK(hokuyo.angle_max_rad - hokuyo.angle_min_rad == Approx(deg_to_rad(270.f)));
  CHECK(hokuyo.range_max_m == 30.f);

  const Lidar2dParams sick = sick_lms_180();
  REQUIRE_NOTHROW(sick.validate());
  CHECK(beam_count(sick) == 361);
  CHECK(sick.range_max_m == 81.91f);

  REQUIRE_NOTHROW(Lidar2dParams{}.validate());
  CHECK(beam_count(Lidar2dParams{}) == 360);
}

TEST_CASE("make_empty_scan copies the sensor into a LaserScan", "[sensors][lidar2d]") {
  const Lidar2dParams hokuyo = hokuyo_utm30lx();
  const travkit::LaserScan scan = make_empty_scan(hokuyo);
  REQUIRE(scan.size() == 1081);
  CHECK(scan.angle_min == hokuyo.angle_min_rad);
  CHECK(scan.angle_max == hokuyo.angle_max_rad);
  CHECK(scan.angle_increment == hokuyo.angle_increment_rad);
  CHECK(scan.range_min == 0.1f);
  CHECK(scan.range_max == 30.f);
  CHECK(scan.scan_time == 0.025f);
  CHECK(scan.intensities.empty());
  CHECK(scan.angle(scan.size() - 1) == Approx(scan.angle_max).margin(1e-5));
  for (const float r : scan.ranges) REQUIRE(r == std::numeric_limits<float>::infinity());
  CHECK(scan.beam_index(0.f) == std::size_t(540));
  // RPLIDAR A3: 16,000 samples per second.
  CHECK(make_empty_scan(rplidar_a3()).time_increment == Approx(1.0 / 16000.0));

  Lidar2dParams bad = hokuyo;
  bad.scan_time_s = 0.f;
  REQUIRE_THROWS_WITH(make_empty_scan(bad), Contains("scan_time_s = 0"));
}

TEST_CASE("Lidar2dParams::validate names the field and its range", "[sensors][lidar2d]") {
  const auto with = [](auto change) {
    Lidar2dParams p = hokuyo_utm30lx();
    change(p);
    return p;
  };
  REQUIRE_THROWS_WITH(with([](auto& p) { p.angle_min_rad = -7.f; }).validate(),
                      Contains("angle_min_rad = -7 must be >= -2 pi"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.angle_max_rad = p.angle_min_rad; }).validate(),
                      Contains("must be in (angle_min_rad, angle_min_rad + 2 pi]"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.angle_max_rad = 5.f; }).validate(), Contains("angle_max_rad = 5 must be"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.angle_increment_rad = 0.f; }).validate(),
                      Contains("angle_increment_rad = 0 must be in (0, angle_max_rad - angle_min_rad]"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.range_min_m = 40.f; }).validate(),
                      Contains("range_min_m = 40 must be in [0, range_max_m = 30)"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.range_max_m = std::numeric_limits<float>::infinity(); }).validate(),
                      Contains("range_max_m = inf must be finite"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.mount_height_m = -0.1f; }).validate(),
                      Contains("mount_height_m = -0.1 must be finite and >= 0"));
  REQUIRE_THROWS_WITH(with([](auto& p) { p.scan_time_s = -1.f; }).validate(),
                      Contains("scan_time_s = -1 must be finite and > 0"));
}
