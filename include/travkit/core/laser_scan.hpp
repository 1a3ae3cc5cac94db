#pragma once
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace travkit {

/// A planar range scan with the fields of ROS sensor_msgs/LaserScan, so it
/// can be copied field by field into a ROS message. Beam i points at
/// angle_min + i * angle_increment [rad], counter-clockwise from +x of the
/// scan frame (REP-103). Ranges follow REP-117: +inf means "no return within
/// range_max", NaN an invalid measurement, a value below range_min "too close".
struct LaserScan {
  double stamp = 0.0;            ///< [s] acquisition time of the first beam
  float angle_min = 0.0f;        ///< [rad]
  float angle_max = 0.0f;        ///< [rad] angle of the last beam
  float angle_increment = 0.0f;  ///< [rad]
  float time_increment = 0.0f;   ///< [s] between beams
  float scan_time = 0.0f;        ///< [s] between scans
  float range_min = 0.0f;        ///< [m]
  float range_max = 0.0f;        ///< [m]
  std::vector<float> ranges;     ///< [m]
  std::vector<float> intensities;  ///< empty, or one per range

  std::size_t size() const noexcept { return ranges.size(); }

  /// Angle of beam i [rad].
  float angle(std::size_t i) const noexcept {
    return angle_min + static_cast<float>(i) * angle_increment;
  }

  /// True when range r is a hit a map may mark as an obstacle.
  bool is_hit(float r) const noexcept {
    return std::isfinite(r) && r >= range_min && r <= range_max;
  }

  /// Index of the beam whose angular interval [angle - inc/2, angle + inc/2)
  /// holds `angle_rad`, or nullopt outside the scan.
  std::optional<std::size_t> beam_index(float angle_rad) const noexcept {
    if (ranges.empty() || !(angle_increment > 0.0f) || !std::isfinite(angle_rad)) return std::nullopt;
    const double k =
        std::floor((double(angle_rad) - double(angle_min)) / double(angle_increment) + 0.5);
    if (!(k >= 0.0 && k < double(ranges.size()))) return std::nullopt;  // also NaN angle_min
    return static_cast<std::size_t>(k);
  }
};

}  // namespace travkit
