// The message adapters over Debian's real ROS 1 message types (roscpp's
// generated headers; no master, no node): the same tests as the ROS 2-shaped
// structs run in the main executable.
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

namespace ros1_messages {
struct Ros1Messages {
  using Time = ::ros::Time;
  using PointField = ::sensor_msgs::PointField;
  using PointCloud2 = ::sensor_msgs::PointCloud2;
  using LaserScan = ::sensor_msgs::LaserScan;
  using Image = ::sensor_msgs::Image;
  using CameraInfo = ::sensor_msgs::CameraInfo;
  using Imu = ::sensor_msgs::Imu;
  using FluidPressure = ::sensor_msgs::FluidPressure;
  using OccupancyGrid = ::nav_msgs::OccupancyGrid;
  /// The camera matrix member: `K` in ROS 1.
  static auto& camera_matrix(CameraInfo& info) { return info.K; }
};
}  // namespace ros1_messages

#define TRAVKIT_ROS_MESSAGE_FAMILIES ros1_messages::Ros1Messages
#include "../message_adapter_tests.hpp"
