#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/pff/filter.hpp"

using travkit::pff::Filter;
using travkit::pff::PffParams;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool all_empty(const travkit::LaserScan& scan) {
  for (float r : scan.ranges)
    if (!std::isinf(r)) return false;
  return true;
}
}  // namespace

TEST_CASE("an empty cloud gives a scan of no returns", "[pff][edge]") {
  Filter filter(PffParams::with_sensor_height(0.4f));
  const std::vector<Eigen::Vector3f> empty;
  const auto& scan = filter.process(empty, 3.0);
  CHECK(scan.ranges.size() == 900);
  CHECK(all_empty(scan));
  CHECK(scan.stamp == 3.0);
  CHECK(filter.stats().input_points == 0);
  CHECK(filter.stats().filled_bins == 0);
}

TEST_CASE("NaN and inf points are counted as invalid, never binned", "[pff][edge]") {
  Filter filter(PffParams::with_sensor_height(0.4f));
  const std::vector<Eigen::Vector3f> bad = {
      {kNaN, 0, 0}, {0, kNaN, 0}, {1, 1, kNaN}, {kInf, 0, 0}, {0, -kInf, 0}, {1, 0, kInf}, {kNaN, kNaN, kNaN}};
  const auto& scan = filter.process(bad);
  CHECK(filter.stats().dropped_invalid == bad.size());
  CHECK(all_empty(scan));
}

TEST_CASE("all points filtered by height leave the scan empty", "[pff][edge]") {
  Filter filter(PffParams::with_sensor_height(0.4f));
  std::vector<Eigen::Vector3f> ceiling;
  for (int i = 0; i < 100; ++i) ceiling.emplace_back(float(i) * 0.05f + 1.0f, 0.5f, 2.0f);
  const auto& scan = filter.process(ceiling);
  CHECK(filter.stats().dropped_height == 100);
  CHECK(all_empty(scan));
}

TEST_CASE("points at the sensor's foot are dropped by range_min", "[pff][edge]") {
  Filter filter(PffParams::with_sensor_height(0.4f));
  const std::vector<Eigen::Vector3f> origin = {{0, 0, 0}, {0, 0, -0.2f}, {0.01f, 0, -0.2f}};
  filter.process(origin);
  CHECK(filter.stats().dropped_range == 3);
}

TEST_CASE("huge coordinates are dropped by range, without overflow trouble", "[pff][edge]") {
  Filter filter(PffParams::with_sensor_height(0.4f));
  const std::vector<Eigen::Vector3f> huge = {{1e30f, 0, 0}, {-3e38f, 3e38f, 0}, {1e19f, 1e19f, -0.2f}};
  const auto& scan = filter.process(huge);
  CHECK(filter.stats().dropped_range == 3);
  CHECK(all_empty(scan));
}

TEST_CASE("points exactly at +-pi and +-theta/2 land in the documented bins", "[pff][edge]") {
  SECTION("full circle: +pi and -pi are bin 0") {
    Filter filter(PffParams::with_sensor_height(0.4f));
    const std::vector<Eigen::Vector3f> behind = {{-2.0f, 0.0f, -0.2f}, {-3.0f, -0.0f, -0.2f}};
    const auto& scan = filter.process(behind);
    CHECK(scan.ranges[0] == 2.0f);
    CHECK(filter.stats().obstacle_points == 2);
  }
  SECTION("theta = 90: the edges are beams 0 and n-1, beyond is outside") {
    PffParams p = PffParams::with_sensor_height(0.4f);
    p.fov_deg = 90.0f;
    p.resolution_deg = 1.0f;
    Filter filter(p);
    const std::vector<Eigen::Vector3f> edges = {{2.0f, 2.0f, -0.2f}, {3.0f, -3.0f, -0.2f}, {1.0f, 1.01f, -0.2f}};
    const auto& scan = filter.process(edges);
    REQUIRE(scan.ranges.size() == 91);
    CHECK(scan.ranges[90] == Approx(std::sqrt(8.0f)));
    CHECK(scan.ranges[0] == Approx(std::sqrt(18.0f)));
    CHECK(filter.stats().dropped_fov == 1);
    CHECK(scan.angle_min == Approx(-travkit::kPi<float> / 4));
    CHECK(scan.angle_max == Approx(travkit::kPi<float> / 4));
  }
}

TEST_CASE("R that does not divide 360 and theta = 360 stay in bounds", "[pff][edge]") {
  PffParams p = PffParams::with_sensor_height(0.4f);
  p.resolution_deg = 0.7f;
  Filter filter(p);
  std::vector<Eigen::Vector3f> ring;
  for (int k = 0; k < 3600; ++k) {
    const double a = -travkit::kPi<double> + k * travkit::kPi<double> / 1800;
    ring.emplace_back(float(3 * std::cos(a)), float(3 * std::sin(a)), -0.2f);
  }
  const auto& scan = filter.process(ring);
  CHECK(scan.ranges.size() == 515);
  CHECK(filter.stats().filled_bins == 515);
  for (float r : scan.ranges) REQUIRE(r == Approx(3.0f));
}

TEST_CASE("the no-return policy fills empty beams", "[pff][edge]") {
  PffParams p = PffParams::with_sensor_height(0.4f);
  const std::vector<Eigen::Vector3f> one = {{2.0f, 0.0f, -0.2f}};
  p.no_return = travkit::pff::NoReturn::kRangeMaxPlusOne;
  Filter plus_one(p);
  CHECK(plus_one.process(one).ranges[0] == p.range_max_m + 1.0f);
  CHECK(plus_one.scan().ranges[450] == 2.0f);
  p.no_return = travkit::pff::NoReturn::kNaN;
  Filter nan(p);
  CHECK(std::isnan(nan.process(one).ranges[0]));
}

TEST_CASE("classify() and process() agree on what is invalid", "[pff][edge]") {
  Filter filter(PffParams::with_sensor_height(0.4f));
  const auto huge = filter.classify(3e38f, 3e38f, 0.0f);  // finite, its distance overflows
  CHECK(huge.band != travkit::pff::Band::kInvalid);
  CHECK_FALSE(huge.in_range);
  CHECK(filter.classify(kNaN, 0.0f, 0.0f).band == travkit::pff::Band::kInvalid);
  const std::vector<Eigen::Vector3f> cloud = {{3e38f, 3e38f, 0.0f}, {kNaN, 0.0f, 0.0f}};
  filter.process(cloud);
  CHECK(filter.stats().dropped_range == 1);
  CHECK(filter.stats().dropped_invalid == 1);
}
