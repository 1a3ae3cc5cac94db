#include "travkit/core/laser_scan.hpp"

#include <limits>

#include <catch2/catch.hpp>

TEST_CASE("LaserScan beam angles and indices", "[core][scan]") {
  travkit::LaserScan scan;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.25f;
  scan.ranges.assign(9, 1.0f);
  scan.angle_max = scan.angle(8);
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  CHECK(scan.angle_max == Approx(1.0f));
  CHECK(scan.beam_index(-1.0f) == std::optional<std::size_t>(0));
  CHECK(scan.beam_index(-0.13f) == std::optional<std::size_t>(3));
  CHECK(scan.beam_index(1.12f) == std::optional<std::size_t>(8));
  CHECK_FALSE(scan.beam_index(1.13f).has_value());
  CHECK_FALSE(scan.beam_index(-1.2f).has_value());
  CHECK_FALSE(scan.beam_index(std::numeric_limits<float>::quiet_NaN()).has_value());
}

TEST_CASE("LaserScan classifies REP-117 ranges", "[core][scan]") {
  travkit::LaserScan scan;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  CHECK(scan.is_hit(5.0f));
  CHECK_FALSE(scan.is_hit(std::numeric_limits<float>::infinity()));
  CHECK_FALSE(scan.is_hit(std::numeric_limits<float>::quiet_NaN()));
  CHECK_FALSE(scan.is_hit(0.05f));
  CHECK_FALSE(scan.is_hit(10.5f));
}

TEST_CASE("LaserScan::beam_index is safe for a NaN angle_min copied from a message", "[core][scan]") {
  travkit::LaserScan scan;
  scan.angle_min = std::numeric_limits<float>::quiet_NaN();
  scan.angle_increment = 0.1f;
  scan.ranges.assign(10, 1.0f);
  CHECK_FALSE(scan.beam_index(0.0f).has_value());
}
