#pragma once
// The per-frame statistics of pff::Filter on ~stats, as one std_msgs/String
// of key=value pairs. Debian 12's ROS 1 has no diagnostic_msgs installed by
// default (libdiagnostic-msgs-dev is a separate package), and std_msgs is
// already a dependency; a key=value line is easy to grep in `rostopic echo`
// and to parse in a test. The keys are FrameStats' member names, then
// latency_ms: the node's own delay for that frame.
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <string>

#include <ros/ros.h>
#include <std_msgs/String.h>

#include "node_params.hpp"
#include "travkit/pff/frame_stats.hpp"

namespace travkit_ros {

/// One line: `stamp=SEC.NSEC input_points=N dropped_invalid=N ... filled_bins=N latency_ms=X`,
/// latency_ms [ms] from the message's receipt (roscpp's MessageEvent: before
/// it waited in the subscriber queue) to its scan's publication.
inline std::string stats_line(const ::ros::Time& stamp, const travkit::pff::FrameStats& s, double latency_ms) {
  char text[560];
  std::snprintf(text, sizeof text,
                "stamp=%u.%09u input_points=%" PRIu64 " dropped_invalid=%" PRIu64 " dropped_range=%" PRIu64
                " dropped_height=%" PRIu64 " dropped_fov=%" PRIu64 " floor_points=%" PRIu64 " obstacle_points=%" PRIu64
                " hole_points=%" PRIu64 " hole_bins=%" PRIu32 " wall_bins=%" PRIu32 " filled_bins=%" PRIu32
                " latency_ms=%.3f",
                stamp.sec, stamp.nsec, s.input_points, s.dropped_invalid, s.dropped_range, s.dropped_height,
                s.dropped_fov, s.floor_points, s.obstacle_points, s.hole_points, s.hole_bins, s.wall_bins,
                s.filled_bins, latency_ms);
  return text;
}

/// [s] of wall time between two ~stats messages; 0 = every frame.
/// \throw ParameterError for a negative or non-finite value.
inline double read_diagnostics_period(Parameters& p) {
  const double period = p.get<double>("diagnostics_period", 1.0);
  if (!std::isfinite(period) || period < 0.0) {
    throw ParameterError("parameter ~diagnostics_period = " + std::to_string(period) + " must be >= 0 [s]");
  }
  return period;
}

/// Publishes a frame's statistics at most once per period of wall time: a
/// monitor wants the node's current state, not every frame at 30 Hz.
class StatsTopic {
 public:
  StatsTopic(::ros::NodeHandle& private_nh, double period_s)
      : period_(std::chrono::duration<double>(period_s)),
        publisher_(private_nh.advertise<std_msgs::String>("stats", 10)) {}

  /// `received`: when roscpp received the frame's message (ros::Time, wall
  /// time unless /use_sim_time); called after the scan is published.
  void offer(const ::ros::Time& stamp, const travkit::pff::FrameStats& stats, const ::ros::Time& received) {
    const auto now = std::chrono::steady_clock::now();
    if (published_once_ && now - last_ < period_) return;
    published_once_ = true;
    last_ = now;
    message_.data = stats_line(stamp, stats, 1000.0 * (::ros::Time::now() - received).toSec());
    publisher_.publish(message_);
  }

 private:
  std::chrono::duration<double> period_;
  std::chrono::steady_clock::time_point last_{};
  bool published_once_ = false;
  std_msgs::String message_;
  ::ros::Publisher publisher_;
};

}  // namespace travkit_ros
