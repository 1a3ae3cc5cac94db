#pragma once
// Plain structs shaped like ROS 2's generated message types (Humble/Jazzy
// rosidl C++): the same member names and member types as
// builtin_interfaces/msg/Time, std_msgs/msg/Header, geometry_msgs/msg/*,
// sensor_msgs/msg/* and nav_msgs/msg/*, without the allocator template
// parameter. The adapters must accept them exactly as they accept the real
// generated types, and ROS 1's (tests/ros/ros1/).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ros2_shaped {

namespace builtin_interfaces::msg {
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
}  // namespace builtin_interfaces::msg

namespace std_msgs::msg {
struct Header {
  builtin_interfaces::msg::Time stamp;
  std::string frame_id;
};
}  // namespace std_msgs::msg

namespace geometry_msgs::msg {
struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Point {
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
struct Pose {
  Point position;
  Quaternion orientation;
};
}  // namespace geometry_msgs::msg

namespace sensor_msgs::msg {
struct PointField {
  static constexpr std::uint8_t INT8 = 1, UINT8 = 2, INT16 = 3, UINT16 = 4, INT32 = 5, UINT32 = 6, FLOAT32 = 7,
                                FLOAT64 = 8;
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 0;
};
struct PointCloud2 {
  std_msgs::msg::Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  std::vector<std::uint8_t> data;
  bool is_dense = false;
};
struct LaserScan {
  std_msgs::msg::Header header;
  float angle_min = 0.0f, angle_max = 0.0f, angle_increment = 0.0f, time_increment = 0.0f, scan_time = 0.0f;
  float range_min = 0.0f, range_max = 0.0f;
  std::vector<float> ranges;
  std::vector<float> intensities;
};
struct Image {
  std_msgs::msg::Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;
  std::vector<std::uint8_t> data;
};
struct RegionOfInterest {
  std::uint32_t x_offset = 0, y_offset = 0, height = 0, width = 0;
  bool do_rectify = false;
};
struct CameraInfo {
  std_msgs::msg::Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string distortion_model;
  std::vector<double> d;
  std::array<double, 9> k{};
  std::array<double, 9> r{};
  std::array<double, 12> p{};
  std::uint32_t binning_x = 0;
  std::uint32_t binning_y = 0;
  RegionOfInterest roi;
};
struct Imu {
  std_msgs::msg::Header header;
  geometry_msgs::msg::Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  geometry_msgs::msg::Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  geometry_msgs::msg::Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};
struct FluidPressure {
  std_msgs::msg::Header header;
  double fluid_pressure = 0.0;
  double variance = 0.0;
};
}  // namespace sensor_msgs::msg

namespace nav_msgs::msg {
struct MapMetaData {
  builtin_interfaces::msg::Time map_load_time;
  float resolution = 0.0f;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  geometry_msgs::msg::Pose origin;
};
struct OccupancyGrid {
  std_msgs::msg::Header header;
  MapMetaData info;
  std::vector<std::int8_t> data;
};
}  // namespace nav_msgs::msg

/// The message family the shared adapter tests run over.
struct Ros2Messages {
  using Time = builtin_interfaces::msg::Time;
  using PointField = sensor_msgs::msg::PointField;
  using PointCloud2 = sensor_msgs::msg::PointCloud2;
  using LaserScan = sensor_msgs::msg::LaserScan;
  using Image = sensor_msgs::msg::Image;
  using CameraInfo = sensor_msgs::msg::CameraInfo;
  using Imu = sensor_msgs::msg::Imu;
  using FluidPressure = sensor_msgs::msg::FluidPressure;
  using OccupancyGrid = nav_msgs::msg::OccupancyGrid;
  /// The camera matrix member: `k` in ROS 2.
  static auto& camera_matrix(CameraInfo& info) { return info.k; }
};

}  // namespace ros2_shaped
