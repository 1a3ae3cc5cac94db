#pragma once
// travkit::LaserScan <-> sensor_msgs/LaserScan (ROS 1 or ROS 2). The fields
// are the same by design (core/laser_scan.hpp); only the stamp and the
// frame, which travkit's scan does not carry, need the caller.
#include <string>

#include "travkit/core/laser_scan.hpp"
#include "travkit/ros/stamp.hpp"

namespace travkit::ros {

/// Copies `scan` into a LaserScan message: stamp, every field, ranges and
/// intensities; header.frame_id = `frame_id`. The message's vectors keep
/// their capacity, so a message reused for every frame allocates nothing
/// once it has held the largest scan.
/// \throw travkit::Error when the scan's stamp does not fit the message's
///        stamp (see seconds_to_stamp).
template <class ScanMessage>
void to_scan_message(const LaserScan& scan, const std::string& frame_id, ScanMessage& message) {
  seconds_to_stamp(scan.stamp, message.header.stamp);
  message.header.frame_id.assign(frame_id.begin(), frame_id.end());
  message.angle_min = scan.angle_min;
  message.angle_max = scan.angle_max;
  message.angle_increment = scan.angle_increment;
  message.time_increment = scan.time_increment;
  message.scan_time = scan.scan_time;
  message.range_min = scan.range_min;
  message.range_max = scan.range_max;
  message.ranges.assign(scan.ranges.begin(), scan.ranges.end());
  message.intensities.assign(scan.intensities.begin(), scan.intensities.end());
}

/// A LaserScan message as travkit's scan (stamp in seconds). Ranges are
/// copied as they are: +inf, NaN and values outside [range_min, range_max)
/// keep their REP-117 meaning (core/range_reading.hpp).
/// \throw travkit::Error when the header is unusable (LaserScan::check_header:
///        range limits, non-finite angles, intensities neither empty nor one
///        per range).
template <class ScanMessage>
[[nodiscard]] LaserScan from_scan_message(const ScanMessage& message) {
  LaserScan scan;
  scan.stamp = stamp_to_seconds(message.header.stamp);
  scan.angle_min = message.angle_min;
  scan.angle_max = message.angle_max;
  scan.angle_increment = message.angle_increment;
  scan.time_increment = message.time_increment;
  scan.scan_time = message.scan_time;
  scan.range_min = message.range_min;
  scan.range_max = message.range_max;
  scan.ranges.assign(message.ranges.begin(), message.ranges.end());
  scan.intensities.assign(message.intensities.begin(), message.intensities.end());
  scan.check_header("from_scan_message");
  return scan;
}

}  // namespace travkit::ros
