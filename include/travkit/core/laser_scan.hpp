#pragma once
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/range_reading.hpp"

namespace travkit {

/// A planar range scan with the fields of ROS sensor_msgs/LaserScan, so it
/// can be copied field by field into a ROS message. Beam i points at
/// angle_min + i * angle_increment [rad], counter-clockwise from +x of the
/// scan frame (REP-103). Ranges follow REP-117: +inf means "no return within
/// range_max", NaN an invalid measurement, a value below range_min "too close";
/// every block reads ranges by the one rule of core/range_reading.hpp.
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

  /// True when range r is a hit a map may mark as an obstacle:
  /// range_min <= r < range_max (core/range_reading.hpp).
  bool is_hit(float r) const noexcept { return travkit::is_hit(r, range_min, range_max); }
  /// What range r says under this scan's limits (core/range_reading.hpp).
  RangeReading reading(float r) const noexcept { return read_range(r, range_min, range_max); }

  /// What is wrong with the header a consumer relies on, or nullptr: range
  /// limits as check_range_limits requires (range_max may be +inf),
  /// angle_min, angle_increment and stamp finite, intensities empty or one
  /// per range.
  [[nodiscard]] const char* header_problem() const noexcept {
    if (!(range_min >= 0.0f && std::isfinite(range_min))) return "range_min must be finite and >= 0";
    if (!(range_max > range_min)) return "range_max must be > range_min";
    if (!(std::isfinite(angle_min) && std::isfinite(angle_increment))) {
      return "angle_min and angle_increment must be finite";
    }
    if (!std::isfinite(stamp)) return "stamp must be finite";
    if (!intensities.empty() && intensities.size() != ranges.size()) {
      return "intensities must be empty or one per range";
    }
    return nullptr;
  }

  /// \throw travkit::Error naming `who`, the problem and the limits when
  ///        header_problem() finds one.
  void check_header(const char* who) const {
    if (const char* problem = header_problem()) {
      detail::throw_error(who, ": scan header: ", problem, " (range_min = ", range_min, " m, range_max = ", range_max,
                          " m, angle_min = ", angle_min, ", angle_increment = ", angle_increment, ", stamp = ", stamp,
                          ", ", intensities.size(), " intensities for ", ranges.size(), " ranges)");
    }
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
