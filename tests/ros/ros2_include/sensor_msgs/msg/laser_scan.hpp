#pragma once
// Stands in for ROS 2's generated header in the test build (no rclcpp on
// Debian 12): the ROS 2-shaped structs under ROS 2's own names, so that
// examples/ros2/ compiles unchanged.
#include "../../../ros2_shaped_messages.hpp"

namespace sensor_msgs::msg {
using ::ros2_shaped::sensor_msgs::msg::LaserScan;
}  // namespace sensor_msgs::msg
