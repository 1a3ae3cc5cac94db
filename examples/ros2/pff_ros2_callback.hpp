#pragma once
// A ROS 2 node's PointCloud2 -> LaserScan step with travkit's adapters: hold
// one of these in the node and call it from the subscription callback.
// docs/ros.md shows it verbatim with the rclcpp lines around it; the tests
// compile it over ROS 2-shaped structs, since rclcpp is not on every machine.
#include <string>
#include <utility>
#include <sensor_msgs/msg/laser_scan.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include "travkit/ros/ros.hpp"

class PffCallback {
 public:
  PffCallback(const travkit::ros::CloudToScanParams& params, std::string scan_frame)
      : converter_(params), scan_frame_(std::move(scan_frame)) {}  // throws for a bad parameter

  /// The scan of `msg`, or nullptr when the cloud is malformed (`error` says
  /// why); a bad message must not stop the node, so nothing throws here.
  const sensor_msgs::msg::LaserScan* operator()(const sensor_msgs::msg::PointCloud2& msg, std::string& error) {
    try {
      const travkit::ros::PointCloud2MessageView cloud(msg);  // in place: no copy of the points
      const double stamp_s = travkit::ros::stamp_to_seconds(msg.header.stamp);
      travkit::ros::to_scan_message(converter_.process(cloud.view(), stamp_s), scan_frame_, out_);
      return &out_;
    } catch (const travkit::Error& e) {
      error = e.what();
      return nullptr;
    }
  }
  [[nodiscard]] const travkit::pff::FrameStats& stats() const noexcept { return converter_.stats(); }

 private:
  travkit::ros::CloudToScan converter_;
  std::string scan_frame_;
  sensor_msgs::msg::LaserScan out_;  // reused: its vectors keep their capacity between frames
};
