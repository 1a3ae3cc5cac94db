#include <cmath>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/pff/filter.hpp"

using travkit::pff::Filter;
using travkit::pff::PffParams;

TEST_CASE("the LaserScan has the sensor_msgs/LaserScan fields of the layout", "[pff][conversion]") {
  PffParams p = PffParams::with_sensor_height(0.4f);
  p.fov_deg = 180.0f;
  p.resolution_deg = 0.4f;
  Filter filter(p);
  // 30 deg is beam (30 + 90) / 0.4 = 300, away from any bin edge.
  const std::vector<Eigen::Vector3f> one = {{2.0f * std::cos(0.5235988f), 2.0f * std::sin(0.5235988f), -0.2f}};
  const auto& scan = filter.process(one, 1234.5);
  CHECK(scan.stamp == 1234.5);
  CHECK(scan.angle_min == Approx(-travkit::kPi<float> / 2));
  CHECK(scan.angle_increment == Approx(travkit::deg_to_rad(0.4f)));
  CHECK(scan.angle_max == Approx(scan.angle_min + float(scan.ranges.size() - 1) * scan.angle_increment));
  CHECK(scan.range_min == p.range_min_m);
  CHECK(scan.range_max == p.range_max_m);
  CHECK(scan.ranges.size() == 451);
  const auto beam = scan.beam_index(travkit::kPi<float> / 6);
  REQUIRE(beam.has_value());
  CHECK(*beam == 300);
  CHECK(scan.ranges[*beam] == Approx(2.0f));
}

TEST_CASE("ScanVector is indexed from 0 deg, 0 where nothing was seen", "[pff][conversion]") {
  PffParams p = PffParams::with_sensor_height(0.4f);
  p.resolution_deg = 0.4f;
  Filter filter(p);
  // Obstacles at 0 deg (2 m), 90 deg (3 m) and 270 deg (4 m).
  const std::vector<Eigen::Vector3f> cloud = {{2, 0, -0.2f}, {0, 3, -0.2f}, {0, -4, -0.2f}};
  filter.process(cloud);
  const std::vector<float> v = filter.scan_vector();
  REQUIRE(v.size() == 900);
  CHECK(v[0] == 2.0f);
  CHECK(v[225] == 3.0f);
  CHECK(v[675] == 4.0f);  // 270 deg: (360 / R) * (270 / 360)
  int filled = 0;
  for (float r : v) filled += r != 0.0f ? 1 : 0;
  CHECK(filled == 3);
}

TEST_CASE("a PointCloud2View gives the same scan and can fill intensities", "[pff][conversion]") {
  struct Point {
    float x, y, z, intensity;
  };
  const std::vector<Point> points = {{2, 0, -0.2f, 7}, {2.5f, 0, -0.3f, 9}, {0, 3, -0.1f, 11}, {-1, -1, -0.2f, 13}};
  travkit::PointCloud2Layout layout;
  layout.width = 4;
  layout.point_step = 16;
  layout.row_step = 64;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1}};
  std::vector<std::uint8_t> bytes(64);
  std::memcpy(bytes.data(), points.data(), 64);
  const travkit::PointCloud2View view(layout, bytes.data(), bytes.size());

  PffParams p = PffParams::with_sensor_height(0.4f);
  p.intensity_field = "intensity";
  Filter from_view(p);
  Filter from_vector(p);
  const auto& a = from_view.process(view);
  const auto& b = from_vector.process(points);
  REQUIRE(a.ranges == b.ranges);
  REQUIRE(a.intensities.size() == a.ranges.size());
  CHECK(a.intensities[450] == 7.0f);  // the nearer of the two points at 0 deg
  CHECK(a.intensities[675] == 11.0f);
  CHECK(b.intensities.empty());
  p.intensity_field = "reflectivity";
  Filter missing(p);
  CHECK_THROWS_WITH(missing.process(view), Catch::Contains("no field named 'reflectivity'"));
}

TEST_CASE("to_scan_vector rejects resolutions that give no or too many indices", "[pff][conversion]") {
  const travkit::LaserScan scan;
  CHECK_THROWS_WITH(travkit::pff::to_scan_vector(scan, 0.0f), Catch::Contains("resolution_deg = 0 must be in"));
  CHECK_THROWS_AS(travkit::pff::to_scan_vector(scan, -1.0f), travkit::Error);
  CHECK_THROWS_AS(travkit::pff::to_scan_vector(scan, 1e-9f), travkit::Error);
  CHECK(travkit::pff::to_scan_vector(scan, 0.4f).size() == 900);
}
