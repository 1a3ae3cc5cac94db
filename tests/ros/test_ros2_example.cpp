// examples/ros2/pff_ros2_callback.hpp, the ROS 2 example of docs/ros.md,
// compiled over the ROS 2-shaped structs (tests/ros/ros2_include/ maps them
// onto ROS 2's header names) and run on a small cloud, so that it cannot rot;
// and the listing in docs/ros.md checked to be that file, byte for byte.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ros2/pff_ros2_callback.hpp"

namespace {

/// A packed x, y, z float32 cloud, one row, as a ROS 2 driver publishes it.
sensor_msgs::msg::PointCloud2 packed_cloud(const std::vector<Eigen::Vector3f>& points) {
  sensor_msgs::msg::PointCloud2 msg;
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t a = 0; a < 3; ++a) {
    sensor_msgs::msg::PointField f;
    f.name = names[a];
    f.offset = 4 * a;
    f.datatype = sensor_msgs::msg::PointField::FLOAT32;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(points.size());
  msg.point_step = 12;
  msg.row_step = 12 * msg.width;
  msg.data.resize(msg.row_step);
  for (std::size_t i = 0; i < points.size(); ++i) std::memcpy(msg.data.data() + 12 * i, points[i].data(), 12);
  msg.header.stamp.sec = 40;
  msg.header.stamp.nanosec = 250000000;
  msg.header.frame_id = "lidar";
  return msg;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("ros2 example: PffCallback turns a PointCloud2 into the library's LaserScan", "[ros]") {
  travkit::ros::CloudToScanParams params;
  params.pff.T_base_sensor = travkit::make_pose(0.0, 0.0, 0.40);
  // Two obstacle points 0.2 m above the floor, one above the robot, one NaN.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {
      {2.0f, 0.0f, -0.2f}, {0.0f, 3.0f, -0.2f}, {1.0f, -1.0f, 1.5f}, {nan, 0.0f, 0.0f}};
  PffCallback callback(params, "base_scan");
  std::string error;
  const sensor_msgs::msg::LaserScan* scan = callback(packed_cloud(points), error);
  REQUIRE(scan != nullptr);
  CHECK(error.empty());
  CHECK(scan->header.frame_id == "base_scan");
  CHECK(scan->header.stamp.sec == 40);
  CHECK(scan->header.stamp.nanosec == 250000000u);

  travkit::ros::CloudToScan reference(params);
  const travkit::LaserScan& expected = reference.process(points, 40.25);
  REQUIRE(scan->ranges.size() == expected.ranges.size());
  CHECK(scan->ranges == expected.ranges);
  CHECK(callback.stats().input_points == 4);
  CHECK(callback.stats().dropped_invalid == 1);
  CHECK(callback.stats().dropped_height == 1);
  CHECK(callback.stats().filled_bins == 2);

  // The two points land in the beams at 0 and +90 degrees.
  int hits = 0;
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    if (!std::isfinite(scan->ranges[i])) continue;
    const double angle = double(scan->angle_min) + double(i) * double(scan->angle_increment);
    const bool ahead = std::abs(angle) < 0.02 && std::abs(scan->ranges[i] - 2.0f) < 1e-4f;
    const bool left = std::abs(angle - 1.5707963) < 0.02 && std::abs(scan->ranges[i] - 3.0f) < 1e-4f;
    CHECK((ahead || left));
    ++hits;
  }
  CHECK(hits == 2);

  SECTION("a malformed cloud is refused without an exception") {
    sensor_msgs::msg::PointCloud2 bad = packed_cloud(points);
    bad.data.resize(20);
    const sensor_msgs::msg::LaserScan* none = callback(bad, error);
    CHECK(none == nullptr);
    CHECK_THAT(error, Catch::Contains("row_step"));
  }
}

TEST_CASE("ros2 example: the listing in docs/ros.md is examples/ros2/pff_ros2_callback.hpp", "[ros]") {
  const std::string source = file_text(TRAVKIT_SOURCE_DIR "/examples/ros2/pff_ros2_callback.hpp");
  const std::string doc = file_text(TRAVKIT_SOURCE_DIR "/docs/ros.md");
  const std::string marker = "<!-- verbatim: examples/ros2/pff_ros2_callback.hpp -->\n```c++\n";
  const std::size_t begin = doc.find(marker);
  REQUIRE(begin != std::string::npos);
  const std::size_t body = begin + marker.size();
  const std::size_t end = doc.find("```\n", body);
  REQUIRE(end != std::string::npos);
  CHECK(doc.substr(body, end - body) == source);
}
