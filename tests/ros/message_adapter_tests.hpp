#pragma once
// The adapter tests, written once over a message family (a struct naming
// the message types, see ros2_shaped::Ros2Messages) and run over every
// family the including file lists in TRAVKIT_ROS_MESSAGE_FAMILIES: the
// ROS 2-shaped structs in the main test executable, Debian's real ROS 1
// types in tests/ros/ros1/. The same expectations for both generations.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/floors/elevator_detector.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/ros/ros.hpp"

#ifndef TRAVKIT_ROS_MESSAGE_FAMILIES
#error "define TRAVKIT_ROS_MESSAGE_FAMILIES (the message family types) before including this file"
#endif

namespace ros_adapter_tests {

/// Writes `value` at `target`, most significant byte first when `big_endian`.
template <class T>
void put(std::uint8_t* target, T value, bool big_endian) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  const bool host_big = first == 0;
  if (big_endian != host_big) std::reverse(bytes, bytes + sizeof(T));
  std::memcpy(target, bytes, sizeof(T));
}

/// An organized cloud of `points` (row-major, `width` per row) with x, y, z
/// of type Scalar, a uint16 "ring" field after them, 4 padding bytes per
/// point and 8 per row: every stride differs from the packed one.
template <class Family, class Scalar = float>
typename Family::PointCloud2 make_cloud(const std::vector<Eigen::Vector3f>& points, std::uint32_t width,
                                        bool big_endian) {
  using Field = typename Family::PointField;
  typename Family::PointCloud2 msg;
  const std::uint8_t xyz_type = std::is_same_v<Scalar, double> ? 8 : 7;
  const std::uint32_t s = sizeof(Scalar);
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t a = 0; a < 3; ++a) {
    Field f;
    f.name = names[a];
    f.offset = a * s;
    f.datatype = xyz_type;
    f.count = 1;
    msg.fields.push_back(f);
  }
  Field ring;
  ring.name = "ring";
  ring.offset = 3 * s;
  ring.datatype = 4;  // UINT16
  ring.count = 1;
  msg.fields.push_back(ring);
  msg.width = width;
  msg.height = static_cast<std::uint32_t>(points.size() / width);
  msg.point_step = 3 * s + 2 + 4;
  msg.row_step = msg.point_step * width + 8;
  msg.is_bigendian = big_endian;
  msg.is_dense = false;
  msg.data.assign(std::size_t(msg.row_step) * msg.height, 0xEE);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint8_t* p = msg.data.data() + (i / width) * msg.row_step + (i % width) * msg.point_step;
    for (std::uint32_t a = 0; a < 3; ++a) put<Scalar>(p + a * s, static_cast<Scalar>(points[i][int(a)]), big_endian);
    put<std::uint16_t>(p + 3 * s, static_cast<std::uint16_t>(i % 16), big_endian);
  }
  travkit::ros::seconds_to_stamp(12.5, msg.header.stamp);
  msg.header.frame_id = "velodyne";
  return msg;
}

/// A ring of walls around a sensor 0.4 m up, with floor points and a few NaNs.
inline std::vector<Eigen::Vector3f> room_points() {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 720; ++i) {
    const float a = float(i) * 0.5f * 3.14159265f / 180.0f;
    const float r = 2.0f + 1.5f * std::abs(std::sin(2.0f * a));
    points.emplace_back(r * std::cos(a), r * std::sin(a), -0.2f);              // wall, 0.2 m above the floor
    points.emplace_back(0.8f * std::cos(a), 0.8f * std::sin(a), -0.4f);        // floor
    points.emplace_back(i % 97 == 0 ? std::numeric_limits<float>::quiet_NaN() : r, 0.0f, 1.5f);  // above h_r, some NaN
  }
  return points;
}

}  // namespace ros_adapter_tests

TEMPLATE_TEST_CASE("ros stamps: seconds round trip, carry, limits", "[ros]", TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using Time = typename TestType::Time;
  Time t{};
  travkit::ros::seconds_to_stamp(1.25, t);
  CHECK(t.sec == 1);
  CHECK(travkit::ros::stamp_to_seconds(t) == 1.25);
  travkit::ros::seconds_to_stamp(1700000000.123456, t);
  CHECK(t.sec == 1700000000u);
  CHECK(std::abs(travkit::ros::stamp_to_seconds(t) - 1700000000.123456) < 1e-6);
  // Just below a whole second rounds to the next one, never to 1e9 ns.
  travkit::ros::seconds_to_stamp(4.9999999999, t);
  CHECK(t.sec == 5);
  CHECK(travkit::ros::stamp_to_seconds(t) == 5.0);
  CHECK_THROWS_AS(travkit::ros::seconds_to_stamp(std::nan(""), t), travkit::Error);
  CHECK_THROWS_AS(travkit::ros::seconds_to_stamp(1e12, t), travkit::Error);
  if constexpr (std::is_signed_v<decltype(t.sec)>) {
    travkit::ros::seconds_to_stamp(-1.5, t);  // ROS 2: sec -2, nanosec 0.5 s
    CHECK(t.sec == -2);
    CHECK(travkit::ros::stamp_to_seconds(t) == -1.5);
  } else {
    CHECK_THROWS_AS(travkit::ros::seconds_to_stamp(-1.5, t), travkit::Error);  // ROS 1: unsigned seconds
  }
}

TEMPLATE_TEST_CASE("ros PointCloud2: layout from the message, both byte orders, float and double", "[ros]",
                   TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using namespace ros_adapter_tests;
  const std::vector<Eigen::Vector3f> points = {{1, 2, 3}, {-4, 5.5f, 0.25f}, {7, -8, 9}, {0.5f, 0.125f, -1},
                                               {10, 20, 30}, {-0.75f, 1e-3f, 2}};
  const bool big = GENERATE(false, true);
  const bool as_double = GENERATE(false, true);
  const auto msg = as_double ? make_cloud<TestType, double>(points, 3, big) : make_cloud<TestType, float>(points, 3, big);
  const travkit::ros::PointCloud2MessageView cloud(msg);
  const travkit::PointCloud2View& view = cloud.view();
  REQUIRE(view.size() == points.size());
  CHECK(view.width() == 3);
  CHECK(view.height() == 2);
  CHECK(view.is_organized());
  CHECK(view.is_double() == as_double);
  CHECK_FALSE(cloud.is_dense());
  for (std::size_t i = 0; i < points.size(); ++i) CHECK(view.position(i) == points[i]);
  const travkit::FieldAccessor ring = view.field("ring");
  CHECK(ring.read(view.point_bytes(1, 2)) == 5.0f);
}

TEMPLATE_TEST_CASE("ros PointCloud2: malformed messages are refused with travkit::Error", "[ros]",
                   TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using namespace ros_adapter_tests;
  const std::vector<Eigen::Vector3f> points = {{1, 2, 3}, {4, 5, 6}};
  auto msg = make_cloud<TestType>(points, 2, false);
  SECTION("data shorter than row_step * height") {
    msg.data.pop_back();
    CHECK_THROWS_WITH(travkit::ros::PointCloud2MessageView(msg), Catch::Contains("buffer holds"));
  }
  SECTION("no z") {
    msg.fields[2].name = "w";
    CHECK_THROWS_WITH(travkit::ros::PointCloud2MessageView(msg), Catch::Contains("missing z"));
  }
  SECTION("a field past point_step") {
    msg.fields[3].offset = msg.point_step - 1;
    CHECK_THROWS_WITH(travkit::ros::PointCloud2MessageView(msg), Catch::Contains("point_step"));
  }
  SECTION("an unknown datatype") {
    msg.fields[3].datatype = 9;
    CHECK_THROWS_WITH(travkit::ros::PointCloud2MessageView(msg), Catch::Contains("datatype 9"));
  }
  SECTION("integer x, y, z") {
    for (int a = 0; a < 3; ++a) msg.fields[std::size_t(a)].datatype = 5;
    CHECK_THROWS_AS(travkit::ros::PointCloud2MessageView(msg), travkit::Error);
  }
  SECTION("row_step smaller than a row") {
    msg.row_step = msg.point_step;
    CHECK_THROWS_WITH(travkit::ros::PointCloud2MessageView(msg), Catch::Contains("row_step"));
  }
  SECTION("an empty field name") {
    msg.fields[3].name.clear();
    CHECK_THROWS_WITH(travkit::ros::PointCloud2MessageView(msg), Catch::Contains("empty name"));
  }
}

TEMPLATE_TEST_CASE("ros PointCloud2 through PFF gives the scan of the same points as a vector", "[ros]",
                   TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using namespace ros_adapter_tests;
  const std::vector<Eigen::Vector3f> points = room_points();
  const auto msg = make_cloud<TestType>(points, 3, GENERATE(false, true));
  travkit::pff::Filter from_message(travkit::pff::PffParams{});
  travkit::pff::Filter from_vector(travkit::pff::PffParams{});
  const travkit::ros::PointCloud2MessageView cloud(msg);
  const travkit::LaserScan& a = from_message.process(cloud.view(), travkit::ros::stamp_to_seconds(msg.header.stamp));
  const travkit::LaserScan& b = from_vector.process(points, 12.5);
  REQUIRE(a.ranges.size() == b.ranges.size());
  CHECK(a.ranges == b.ranges);
  CHECK(a.stamp == 12.5);
  CHECK(from_message.stats().filled_bins == 720);  // one bin per wall point (0.5 deg apart, bins 0.4 deg)
  CHECK(from_message.stats().dropped_invalid == from_vector.stats().dropped_invalid);
  CHECK(from_message.stats().dropped_invalid > 0);
}

TEMPLATE_TEST_CASE("ros LaserScan: travkit -> message -> travkit keeps every field", "[ros]",
                   TRAVKIT_ROS_MESSAGE_FAMILIES) {
  travkit::LaserScan scan;
  scan.stamp = 1700000000.25;
  scan.angle_min = -1.5f;
  scan.angle_increment = 0.01f;
  scan.angle_max = -1.5f + 3 * 0.01f;
  scan.time_increment = 1e-5f;
  scan.scan_time = 0.1f;
  scan.range_min = 0.05f;
  scan.range_max = 30.0f;
  scan.ranges = {1.0f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(), 0.01f};
  scan.intensities = {10, 20, 30, 40};
  typename TestType::LaserScan msg;
  travkit::ros::to_scan_message(scan, "base_scan", msg);
  CHECK(msg.header.frame_id == "base_scan");
  CHECK(msg.header.stamp.sec == 1700000000u);
  CHECK(msg.angle_min == scan.angle_min);
  CHECK(msg.angle_max == scan.angle_max);
  CHECK(msg.scan_time == scan.scan_time);
  CHECK(msg.ranges.size() == 4);
  CHECK(std::isinf(msg.ranges[1]));
  CHECK(std::isnan(msg.ranges[2]));
  const travkit::LaserScan back = travkit::ros::from_scan_message(msg);
  CHECK(back.stamp == scan.stamp);
  CHECK(back.angle_increment == scan.angle_increment);
  CHECK(back.time_increment == scan.time_increment);
  CHECK(back.range_min == scan.range_min);
  CHECK(back.range_max == scan.range_max);
  CHECK(back.ranges[0] == 1.0f);
  CHECK(std::isinf(back.ranges[1]));
  CHECK(std::isnan(back.ranges[2]));
  CHECK(back.ranges[3] == 0.01f);
  CHECK(back.intensities == scan.intensities);
  CHECK(back.reading(back.ranges[3]) == travkit::RangeReading::kTooClose);

  msg.range_max = 0.0f;  // below range_min
  CHECK_THROWS_WITH(travkit::ros::from_scan_message(msg), Catch::Contains("range_max"));
  msg.range_max = 30.0f;
  msg.intensities.resize(2);
  CHECK_THROWS_WITH(travkit::ros::from_scan_message(msg), Catch::Contains("intensities"));
}

TEMPLATE_TEST_CASE("ros CameraInfo -> PinholeIntrinsics", "[ros]", TRAVKIT_ROS_MESSAGE_FAMILIES) {
  typename TestType::CameraInfo info;
  info.width = 640;
  info.height = 480;
  auto& K = TestType::camera_matrix(info);
  const double values[9] = {525.0, 0.0, 319.5, 0.0, 520.0, 239.5, 0.0, 0.0, 1.0};
  for (int i = 0; i < 9; ++i) K[std::size_t(i)] = values[i];
  const travkit::sensors::PinholeIntrinsics k = travkit::ros::intrinsics_from_camera_info(info, 0.3f, 6.0f);
  CHECK(k.fx == 525.0f);
  CHECK(k.fy == 520.0f);
  CHECK(k.cx == 319.5f);
  CHECK(k.cy == 239.5f);
  CHECK(k.width == 640);
  CHECK(k.height == 480);
  CHECK(k.depth_scale == 0.001f);
  CHECK(k.range_min_m == 0.3f);
  CHECK(k.range_max_m == 6.0f);
  SECTION("an uncalibrated camera's zero K") {
    for (auto& v : K) v = 0.0;
    CHECK_THROWS_WITH(travkit::ros::intrinsics_from_camera_info(info, 0.3f, 6.0f), Catch::Contains("fx"));
  }
  SECTION("binning") {
    info.binning_x = 2;
    CHECK_THROWS_WITH(travkit::ros::intrinsics_from_camera_info(info, 0.3f, 6.0f), Catch::Contains("binning"));
  }
  SECTION("a region of interest") {
    info.roi.width = 320;
    info.roi.height = 240;
    CHECK_THROWS_WITH(travkit::ros::intrinsics_from_camera_info(info, 0.3f, 6.0f), Catch::Contains("region"));
  }
  SECTION("a bad depth range") {
    CHECK_THROWS_WITH(travkit::ros::intrinsics_from_camera_info(info, 6.0f, 0.3f), Catch::Contains("range_min_m"));
  }
}

namespace ros_adapter_tests {
/// A depth Image of `depth_m` (row-major) in `encoding`, with `padding`
/// bytes after each row.
template <class Family>
typename Family::Image make_depth_image(const std::vector<float>& depth_m, std::uint32_t width,
                                        const std::string& encoding, bool big_endian, std::uint32_t padding) {
  typename Family::Image image;
  image.width = width;
  image.height = static_cast<std::uint32_t>(depth_m.size() / width);
  image.encoding = encoding;
  image.is_bigendian = big_endian;
  const bool metres = encoding == "32FC1";
  const std::uint32_t pixel = metres ? 4 : 2;
  image.step = width * pixel + padding;
  image.data.assign(std::size_t(image.step) * image.height, 0xAB);
  for (std::size_t i = 0; i < depth_m.size(); ++i) {
    std::uint8_t* p = image.data.data() + (i / width) * image.step + (i % width) * pixel;
    if (metres) {
      put<float>(p, depth_m[i], big_endian);
    } else {
      put<std::uint16_t>(p, static_cast<std::uint16_t>(std::lround(depth_m[i] * 1000.0f)), big_endian);
    }
  }
  return image;
}

/// A camera 0.5 m up looking along +x at a wall 2 m away whose lower half
/// is missing beyond the image centre column: a scan with structure.
inline std::vector<float> wall_depth(std::uint32_t width, std::uint32_t height) {
  std::vector<float> depth(std::size_t(width) * height);
  for (std::uint32_t v = 0; v < height; ++v) {
    for (std::uint32_t u = 0; u < width; ++u) {
      depth[v * width + u] = u > width / 2 && v > height / 2 ? 0.0f : 2.0f + 0.0625f * float(u % 8);
    }
  }
  return depth;
}
}  // namespace ros_adapter_tests

TEMPLATE_TEST_CASE("ros depth Image: encodings, row padding and byte order unpack to the same pixels", "[ros]",
                   TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using namespace ros_adapter_tests;
  const std::uint32_t width = 64, height = 48;
  const std::vector<float> depth = wall_depth(width, height);
  const bool big = GENERATE(false, true);
  const std::uint32_t padding = GENERATE(0u, 6u);
  travkit::ros::DepthImageBuffer buffer;
  SECTION("16UC1 and mono16, millimetres") {
    for (const char* encoding : {"16UC1", "mono16"}) {
      buffer.assign(make_depth_image<TestType>(depth, width, encoding, big, padding));
      REQUIRE(buffer.encoding() == travkit::ros::DepthEncoding::kMillimetres16);
      REQUIRE(buffer.millimetres().size() == depth.size());
      for (std::size_t i = 0; i < depth.size(); ++i) {
        CHECK(buffer.millimetres()[i] == std::uint16_t(std::lround(depth[i] * 1000.0f)));
      }
    }
  }
  SECTION("32FC1, metres") {
    buffer.assign(make_depth_image<TestType>(depth, width, "32FC1", big, padding));
    REQUIRE(buffer.encoding() == travkit::ros::DepthEncoding::kMetres32);
    CHECK(buffer.metres() == depth);
  }
}

TEMPLATE_TEST_CASE("ros depth Image: malformed images are refused", "[ros]", TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using namespace ros_adapter_tests;
  auto image = make_depth_image<TestType>(wall_depth(8, 6), 8, "16UC1", false, 2);
  travkit::ros::DepthImageBuffer buffer;
  SECTION("a colour encoding") {
    image.encoding = "rgb8";
    CHECK_THROWS_WITH(buffer.assign(image), Catch::Contains("'rgb8'"));
  }
  SECTION("step smaller than a row") {
    image.step = 15;
    CHECK_THROWS_WITH(buffer.assign(image), Catch::Contains("step 15"));
  }
  SECTION("data shorter than step * height") {
    image.data.resize(image.data.size() - 1);
    CHECK_THROWS_WITH(buffer.assign(image), Catch::Contains("holds"));
  }
}

TEMPLATE_TEST_CASE("ros depth Image + CameraInfo through DepthImageFilter give the library's scan", "[ros]",
                   TRAVKIT_ROS_MESSAGE_FAMILIES) {
  using namespace ros_adapter_tests;
  const std::uint32_t width = 64, height = 48;
  const std::vector<float> depth = wall_depth(width, height);
  typename TestType::CameraInfo info;
  info.width = width;
  info.height = height;
  auto& K = TestType::camera_matrix(info);
  K = {};
  K[0] = 50.0;
  K[2] = 31.5;
  K[4] = 50.0;
  K[5] = 23.5;
  K[8] = 1.0;
  const travkit::sensors::PinholeIntrinsics k = travkit::ros::intrinsics_from_camera_info(info, 0.3f, 8.0f);
  travkit::pff::PffParams params;
  params.T_base_sensor = travkit::make_pose(0.0, 0.0, 0.2) * travkit::sensors::T_body_optical();
  params.fov_deg = 90.0f;
  params.resolution_deg = 1.0f;
  travkit::pff::DepthImageFilter through_messages(params, k);
  travkit::pff::DepthImageFilter direct(params, k);
  travkit::ros::DepthImageBuffer buffer;
  const bool big = GENERATE(false, true);
  SECTION("16UC1") {
    std::vector<std::uint16_t> millimetres(depth.size());
    for (std::size_t i = 0; i < depth.size(); ++i) millimetres[i] = std::uint16_t(std::lround(depth[i] * 1000.0f));
    buffer.assign(make_depth_image<TestType>(depth, width, "16UC1", big, 4));
    const travkit::LaserScan& a = buffer.process(through_messages, 3.0);
    const travkit::LaserScan& b = direct.process(millimetres.data(), width, height, 3.0);
    CHECK(a.ranges == b.ranges);
    CHECK(through_messages.stats().filled_bins > 20);
  }
  SECTION("32FC1") {
    buffer.assign(make_depth_image<TestType>(depth, width, "32FC1", big, 0));
    const travkit::LaserScan& a = buffer.process(through_messages, 3.0);
    const travkit::LaserScan& b = direct.process(depth.data(), width, height, 3.0);
    CHECK(a.ranges == b.ranges);
    CHECK(through_messages.stats().filled_bins > 20);
  }
  SECTION("an image of another size than the CameraInfo") {
    buffer.assign(make_depth_image<TestType>(std::vector<float>(32 * 24, 2.0f), 32, "32FC1", big, 0));
    CHECK_THROWS_WITH(buffer.process(through_messages, 3.0), Catch::Contains("32 x 24"));
  }
}

TEMPLATE_TEST_CASE("ros OccupancyGrid: read in place, written from any grid", "[ros]", TRAVKIT_ROS_MESSAGE_FAMILIES) {
  typename TestType::OccupancyGrid msg;
  msg.info.width = 3;
  msg.info.height = 2;
  msg.info.resolution = 0.25f;
  msg.info.origin.position.x = 1.0;
  msg.info.origin.position.y = -2.0;
  travkit::ros::yaw_to_quaternion(0.5, msg.info.origin.orientation);
  msg.data = {0, 100, -1, 50, 7, 120};
  const travkit::RosGridView view = travkit::ros::grid_view(msg);
  CHECK(view.width() == 3);
  CHECK(view.height() == 2);
  CHECK(view.resolution() == 0.25);
  CHECK(view.origin().x == 1.0);
  CHECK(view.origin().y == -2.0);
  CHECK(std::abs(view.origin().yaw - 0.5) < 1e-12);
  CHECK(view.occupancy(0, 0) == 0.0f);
  CHECK(view.occupancy(1, 0) == 1.0f);
  CHECK(std::isnan(view.occupancy(2, 0)));
  CHECK(view.occupancy(0, 1) == 0.5f);  // row 1 is the second row of data
  CHECK(std::isnan(view.occupancy(2, 1)));  // 120 is not a probability

  typename TestType::OccupancyGrid out;
  travkit::ros::to_grid_message(view, "map", 42.0, out);
  CHECK(out.header.frame_id == "map");
  CHECK(out.header.stamp.sec == 42u);
  CHECK(out.info.width == 3);
  CHECK(out.info.resolution == 0.25f);
  CHECK(std::abs(travkit::ros::quaternion_yaw(out.info.origin.orientation) - 0.5) < 1e-12);
  CHECK(out.data == std::vector<std::int8_t>{0, 100, -1, 50, 7, -1});
  travkit::ros::to_grid_message(view, "map", 42.0, out, travkit::ros::GridValues::kTrinary);
  CHECK(out.data == std::vector<std::int8_t>{0, 100, -1, -1, 0, -1});  // map_server's thresholds 0.196 / 0.65

  SECTION("travkit's OccupancyGrid writes what its own to_ros_values writes") {
    travkit::mapping::OccupancyGrid grid(4, 3, 0.1, travkit::Pose2{0.5, 0.5, 0.0});
    grid.set_probability(0, 0, 0.9f);
    grid.set_probability(3, 2, 0.05f);
    grid.set_probability(1, 1, 0.5f);
    travkit::ros::to_grid_message(grid, "map", 1.0, out, travkit::ros::GridValues::kTrinary);
    CHECK(out.data == grid.to_ros_values(travkit::mapping::RosValues::kTrinary));
  }
  SECTION("data that does not fill the grid") {
    msg.data.pop_back();
    CHECK_THROWS_WITH(travkit::ros::grid_view(msg), Catch::Contains("5 values for 3 x 2"));
  }
  SECTION("a zero quaternion") {
    msg.info.origin.orientation.w = 0.0;
    msg.info.origin.orientation.z = 0.0;
    CHECK_THROWS_WITH(travkit::ros::grid_view(msg), Catch::Contains("quaternion"));
  }
  SECTION("a zero resolution") {
    msg.info.resolution = 0.0f;
    CHECK_THROWS_WITH(travkit::ros::grid_view(msg), Catch::Contains("resolution"));
  }
}

TEMPLATE_TEST_CASE("ros Imu and FluidPressure -> the floors blocks' samples", "[ros]", TRAVKIT_ROS_MESSAGE_FAMILIES) {
  typename TestType::FluidPressure pressure;
  travkit::ros::seconds_to_stamp(100.5, pressure.header.stamp);
  pressure.fluid_pressure = 101325.0;
  const travkit::ros::PressureSample p = travkit::ros::pressure_sample(pressure);
  CHECK(p.t_s == 100.5);
  CHECK(p.pressure_pa == 101325.0);
  travkit::floors::BarometricFloorEstimator estimator;
  CHECK(travkit::floors::is_accepted(estimator.update(p.t_s, p.pressure_pa).status));

  // An IMU turned +90 deg about x: its +y axis points up, so at rest it
  // feels +9.81 along y.
  typename TestType::Imu imu;
  travkit::ros::seconds_to_stamp(100.25, imu.header.stamp);
  imu.linear_acceleration.x = 0.0;
  imu.linear_acceleration.y = 9.81;
  imu.linear_acceleration.z = 0.0;
  const double half = 0.25 * 3.14159265358979323846;
  imu.orientation.x = std::sin(half);
  imu.orientation.y = 0.0;
  imu.orientation.z = 0.0;
  imu.orientation.w = std::cos(half);
  travkit::ros::ImuSample a = travkit::ros::imu_sample(imu);
  CHECK(a.t_s == 100.25);
  REQUIRE(a.has_orientation);
  CHECK(std::abs(a.vertical_acceleration_mps2() - 9.81) < 1e-9);
  CHECK(a.gravity_in_sensor() == Eigen::Vector3f(0.0f, 9.81f, 0.0f));
  travkit::floors::ElevatorDetector detector;
  CHECK(travkit::floors::is_accepted(detector.update(a.t_s, a.vertical_acceleration_mps2()).status));

  imu.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
  a = travkit::ros::imu_sample(imu);
  CHECK_FALSE(a.has_orientation);
  CHECK(a.vertical_acceleration_mps2() == 0.0);  // +z is not up for this mounting
  CHECK(a.vertical_acceleration_mps2(Eigen::Vector3d(0.0, 2.0, 0.0)) == 9.81);
}
