// CloudToScan and DepthToScan: pointcloud_to_laserscan's and
// depthimage_to_laserscan's parameters mapped onto PFF, checked against the
// filters run directly.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "ros2_shaped_messages.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/pff/floor_calibration.hpp"
#include "travkit/ros/cloud_to_scan.hpp"
#include "travkit/ros/depth_to_scan.hpp"

namespace {

/// Walls around the sensor (0.4 m up) at every half degree, 0.2 m above the
/// floor, at a distance that changes with the direction.
std::vector<Eigen::Vector3f> walls() {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 720; ++i) {
    const double a = travkit::deg_to_rad(0.5 * i);
    const double r = 2.0 + 1.5 * std::abs(std::sin(2.0 * a));
    points.emplace_back(float(r * std::cos(a)), float(r * std::sin(a)), -0.2f);
  }
  return points;
}

std::string data_path(const char* name) { return std::string(TRAVKIT_TEST_DATA_DIR) + "/" + name; }

}  // namespace

TEST_CASE("CloudToScan with symmetric angles is pff::Filter with fov = angle_max - angle_min", "[ros]") {
  travkit::ros::CloudToScanParams p;
  p.angle_min = -travkit::kPi<double> / 2;
  p.angle_max = travkit::kPi<double> / 2;
  p.angle_increment = travkit::kPi<double> / 360;
  p.pff.T_base_sensor = travkit::make_pose(0.0, 0.0, 0.4);
  travkit::ros::CloudToScan converter(p);
  const std::vector<Eigen::Vector3f> points = walls();
  const travkit::LaserScan& scan = converter.process(points, 5.0);

  travkit::pff::PffParams direct = travkit::pff::PffParams::with_sensor_height(0.4f);
  direct.fov_deg = 180.0f;
  direct.resolution_deg = 0.5f;
  direct.range_min_m = 0.05f;
  travkit::pff::Filter filter(direct);
  const travkit::LaserScan& expected = filter.process(points, 5.0);
  CHECK(scan.ranges == expected.ranges);
  CHECK(scan.ranges.size() == 361);
  CHECK(scan.angle_min == Approx(-travkit::kPi<double> / 2).margin(1e-6));
  CHECK(scan.angle_max == Approx(travkit::kPi<double> / 2).margin(1e-6));
  CHECK(scan.scan_time == Approx(1.0 / 30.0));
  CHECK(converter.stats().filled_bins == 361);
}

TEST_CASE("CloudToScan with asymmetric angles reads the same ranges as a full circle at those angles", "[ros]") {
  travkit::ros::CloudToScanParams p;
  p.angle_min = 0.0;
  p.angle_max = travkit::kPi<double>;
  p.angle_increment = travkit::deg_to_rad(0.5);
  p.pff.T_base_sensor = travkit::make_pose(0.0, 0.0, 0.4);
  travkit::ros::CloudToScan converter(p);
  const std::vector<Eigen::Vector3f> points = walls();
  const travkit::LaserScan scan = converter.process(points, 0.0);
  CHECK(scan.angle_min == Approx(0.0).margin(1e-6));
  REQUIRE(scan.ranges.size() == 361);

  travkit::pff::PffParams full = travkit::pff::PffParams::with_sensor_height(0.4f);
  full.resolution_deg = 0.5f;
  full.range_min_m = 0.05f;
  travkit::pff::Filter filter(full);
  const travkit::LaserScan& circle = filter.process(points, 0.0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    // The full circle runs over [-pi, pi): the last beam, at pi, is its first.
    const double angle = double(scan.angle(i));
    const auto k = circle.beam_index(float(angle >= travkit::kPi<double> - 1e-6 ? angle - 2.0 * travkit::kPi<double> : angle));
    REQUIRE(k);
    CHECK(scan.ranges[i] == Approx(circle.ranges[*k]).epsilon(1e-6));
  }
}

TEST_CASE("CloudToScanParams' defaults are pointcloud_to_laserscan's full circle of 1 deg beams", "[ros]") {
  travkit::ros::CloudToScan converter(travkit::ros::CloudToScanParams{});
  const std::vector<Eigen::Vector3f> points = walls();
  const travkit::LaserScan& scan = converter.process(points, 0.0);
  CHECK(scan.ranges.size() == 360);
  CHECK(scan.angle_min == Approx(-travkit::kPi<double>).margin(1e-6));
  CHECK(scan.angle_increment == Approx(travkit::deg_to_rad(1.0)).margin(1e-7));
  CHECK(converter.stats().filled_bins == 360);
}

TEST_CASE("CloudToScan: use_inf false writes range_max + inf_epsilon for empty beams", "[ros]") {
  travkit::ros::CloudToScanParams p;
  p.use_inf = false;
  p.inf_epsilon = 0.5;
  p.range_max = 10.0;
  travkit::ros::CloudToScan converter(p);
  const std::vector<Eigen::Vector3f> one = {{2.0f, 0.0f, 0.0f}};  // 0.4 m above the floor: an obstacle at 0 rad
  const travkit::LaserScan& scan = converter.process(one, 0.0);
  int empty = 0;
  for (float r : scan.ranges) empty += r == 10.5f ? 1 : 0;
  CHECK(empty == int(scan.ranges.size()) - 1);
  CHECK(scan.ranges[*scan.beam_index(0.0f)] == Approx(2.0f));
}

TEST_CASE("CloudToScanParams::validate names pointcloud_to_laserscan's parameter", "[ros]") {
  travkit::ros::CloudToScanParams p;
  SECTION("angles") {
    p.angle_max = p.angle_min;
    CHECK_THROWS_WITH(travkit::ros::CloudToScan(p), Catch::Contains("angle_min"));
  }
  SECTION("more than a circle") {
    p.angle_min = -4.0;
    p.angle_max = 4.0;
    CHECK_THROWS_WITH(travkit::ros::CloudToScan(p), Catch::Contains("2 pi"));
  }
  SECTION("unbounded range_max (pointcloud_to_laserscan's default)") {
    p.range_max = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH(travkit::ros::CloudToScan(p), Catch::Contains("range_max"));
  }
  SECTION("min_height inside the floor band") {
    p.min_height = 0.0;
    CHECK_THROWS_WITH(travkit::ros::CloudToScan(p), Catch::Contains("min_height"));
  }
  SECTION("NaN increment") {
    p.angle_increment = std::nan("");
    CHECK_THROWS_WITH(travkit::ros::CloudToScan(p), Catch::Contains("angle_increment"));
  }
}

TEST_CASE("CloudToScan auto_floor on the VLP-16 frame gives pff_scan --auto-floor's scan", "[ros][real]") {
  const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(data_path("vlp16_indoor_room.pcd"));
  const travkit::PointCloud2View cloud = pcd.view();
  travkit::ros::CloudToScanParams p;
  p.angle_min = -travkit::kPi<double>;
  p.angle_max = travkit::kPi<double>;
  p.angle_increment = travkit::deg_to_rad(0.4);
  p.auto_floor = true;
  travkit::ros::CloudToScan converter(p);
  const travkit::LaserScan scan = converter.process(cloud, 0.0);
  REQUIRE(converter.floor().found);

  // The library's own path: one RANSAC fit, its levelled pose, one filter.
  travkit::pff::FloorCalibrator calibrator(p.floor.calibration);
  const travkit::pff::FloorPlane plane = calibrator.fit(cloud);
  travkit::pff::PffParams direct = p.filter_params();
  direct.T_base_sensor = plane.T_base_sensor(p.floor.calibration.forward_in_sensor);
  travkit::pff::Filter filter(direct);
  const travkit::LaserScan& expected = filter.process(cloud, 0.0);
  CHECK(plane.height_m == converter.floor().height_m);
  REQUIRE(scan.ranges.size() == expected.ranges.size());
  CHECK(scan.ranges == expected.ranges);
  CHECK(converter.stats().filled_bins > 600);
  // A second frame: the tracker's cheap update, same floor within the
  // rebuild tolerance, so the same filter and the same scan.
  const travkit::LaserScan again = converter.process(cloud, 0.1);
  CHECK(again.ranges == scan.ranges);
}

TEST_CASE("DepthToScan gives DepthImageFilter's scan and follows a new CameraInfo", "[ros]") {
  namespace msg = ros2_shaped::sensor_msgs::msg;
  const auto make = [](std::uint32_t width, std::uint32_t height, msg::Image& image, msg::CameraInfo& info) {
    info.width = width;
    info.height = height;
    info.k = {0.8 * width, 0.0, 0.5 * width - 0.5, 0.0, 0.8 * width, 0.5 * height - 0.5, 0.0, 0.0, 1.0};
    image.width = width;
    image.height = height;
    image.encoding = "16UC1";
    image.step = width * 2;
    image.data.assign(std::size_t(image.step) * height, 0);
    for (std::uint32_t v = 0; v < height; ++v) {
      for (std::uint32_t u = 0; u < width; ++u) {
        const std::uint16_t mm = static_cast<std::uint16_t>(1500 + 10 * u);
        std::memcpy(&image.data[std::size_t(v) * image.step + u * 2], &mm, 2);
      }
    }
  };
  travkit::ros::DepthToScanParams p;
  p.pff.T_base_sensor = travkit::make_pose(0.0, 0.0, 0.3);
  travkit::ros::DepthToScan converter(p);
  msg::Image image;
  msg::CameraInfo info;
  for (std::uint32_t width : {80u, 40u}) {
    make(width, width * 3 / 4, image, info);
    const travkit::LaserScan scan = converter.process(image, info, 2.0);
    const travkit::sensors::PinholeIntrinsics k = travkit::ros::intrinsics_from_camera_info(info, 0.0f, 20.0f);
    travkit::pff::DepthImageFilter filter(p.filter_params(k), k);
    std::vector<std::uint16_t> mm(std::size_t(width) * image.height);
    std::memcpy(mm.data(), image.data.data(), mm.size() * 2);
    const travkit::LaserScan& expected = filter.process(mm.data(), width, image.height, 2.0);
    CHECK(scan.ranges == expected.ranges);
    CHECK(converter.stats().filled_bins > width / 2);
    CHECK(scan.scan_time == Approx(0.033));
  }
  info.k[0] = 0.0;
  CHECK_THROWS_WITH(converter.process(image, info, 2.0), Catch::Contains("fx"));
}
