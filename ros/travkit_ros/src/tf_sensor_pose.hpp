#pragma once
// pff_node's ~target_frame: the cloud's pose in the target frame looked up
// with tf2_ros for each cloud, at its stamp. Built only when CMake finds
// tf2_ros (TRAVKIT_ROS_HAVE_TF2); without it kHaveTf2 is false and the node
// refuses ~target_frame at start-up.
#include <optional>
#include <string>
#include <utility>

#include <ros/ros.h>

#include "transform_pose.hpp"
#include "travkit/core/pose.hpp"

#if TRAVKIT_ROS_HAVE_TF2
#include <geometry_msgs/TransformStamped.h>
#include <tf2/exceptions.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#endif

namespace travkit_ros {

#if TRAVKIT_ROS_HAVE_TF2
inline constexpr bool kHaveTf2 = true;

/// A tf2 buffer and its listener (which spins a thread of its own, so a
/// lookup can wait inside a subscriber callback). Neither copyable nor
/// movable: the listener holds the buffer.
class TfSensorPose {
 public:
  /// \param tolerance_s [s] the longest a lookup waits for its transform.
  TfSensorPose(std::string target_frame, double tolerance_s)
      : target_frame_(std::move(target_frame)), timeout_(tolerance_s), listener_(buffer_) {}
  TfSensorPose(const TfSensorPose&) = delete;
  TfSensorPose& operator=(const TfSensorPose&) = delete;

  [[nodiscard]] const std::string& target_frame() const noexcept { return target_frame_; }

  /// T_target_source at `stamp`, or nothing (and `error` says why) when tf
  /// cannot give it within the tolerance.
  std::optional<travkit::Pose3d> lookup(const std::string& source_frame, const ::ros::Time& stamp, std::string& error) {
    try {
      return pose_from_transform(buffer_.lookupTransform(target_frame_, source_frame, stamp, timeout_).transform);
    } catch (const tf2::TransformException& e) {
      error = e.what();
      return std::nullopt;
    }
  }

  /// Broadcasts `child` at (x, y, 0) in the target frame, axes aligned, at
  /// `stamp`: the frame of a scan whose origin is the floor under a sensor
  /// that tf placed off the target frame's origin.
  void broadcast_offset_frame(const std::string& child, double x, double y, const ::ros::Time& stamp) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = target_frame_;
    t.child_frame_id = child;
    t.transform.translation.x = x;
    t.transform.translation.y = y;
    t.transform.rotation.w = 1.0;
    broadcaster_.sendTransform(t);
  }

 private:
  std::string target_frame_;
  ::ros::Duration timeout_;
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  tf2_ros::TransformBroadcaster broadcaster_;
};
#else
inline constexpr bool kHaveTf2 = false;

/// Never built: pff_node refuses ~target_frame without tf2_ros.
class TfSensorPose {
 public:
  TfSensorPose(std::string, double) {}
  [[nodiscard]] const std::string& target_frame() const noexcept { return target_frame_; }
  std::optional<travkit::Pose3d> lookup(const std::string&, const ::ros::Time&, std::string& error) {
    error = "built without tf2_ros";
    return std::nullopt;
  }
  void broadcast_offset_frame(const std::string&, double, double, const ::ros::Time&) {}

 private:
  std::string target_frame_;
};
#endif

}  // namespace travkit_ros
