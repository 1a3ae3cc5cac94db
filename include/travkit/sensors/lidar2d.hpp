#pragma once
#include <cmath>
#include <cstddef>
#include <limits>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"

namespace travkit::sensors {

/// A planar scanning rangefinder, described the way sensor_msgs/LaserScan
/// describes its scans: beam i at angle_min + i * angle_increment,
/// counter-clockwise from +x of the scan frame (REP-103), the last beam at
/// angle_max. A full 360 deg sensor therefore ends one increment short of
/// angle_min + 2 pi, so no direction is measured twice.
struct Lidar2dParams {
  float angle_min_rad = -kPi<float>;                        ///< [rad] first beam, >= -2 pi
  float angle_max_rad = kPi<float> * (1.f - 1.f / 180.f);  ///< [rad] last beam, in (angle_min, angle_min + 2 pi]
  float angle_increment_rad = kPi<float> / 180.f;           ///< [rad] between beams, in (0, span]
  float range_min_m = 0.1f;                                 ///< [m] nearer returns are invalid, in [0, range_max_m)
  float range_max_m = 30.f;                                 ///< [m] farther means no return, finite
  float mount_height_m = 0.f;                               ///< [m] scan plane above the floor, >= 0; presets leave 0
  float scan_time_s = 0.1f;                                 ///< [s] one mirror turn, > 0

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    constexpr float kTwoPi = 2.f * kPi<float>;
    // The small slack lets a span computed in degrees round past 2 pi.
    constexpr float kSlack = 1e-5f;
    if (!(angle_min_rad >= -kTwoPi - kSlack))
      throw_error("Lidar2dParams: angle_min_rad = ", angle_min_rad, " must be >= -2 pi");
    if (!(angle_max_rad > angle_min_rad && angle_max_rad - angle_min_rad <= kTwoPi + kSlack))
      throw_error("Lidar2dParams: angle_max_rad = ", angle_max_rad,
                  " must be in (angle_min_rad, angle_min_rad + 2 pi]");
    if (!(angle_increment_rad > 0.f && angle_increment_rad <= angle_max_rad - angle_min_rad))
      throw_error("Lidar2dParams: angle_increment_rad = ", angle_increment_rad,
                  " must be in (0, angle_max_rad - angle_min_rad]");
    if (!(range_min_m >= 0.f && range_min_m < range_max_m))
      throw_error("Lidar2dParams: range_min_m = ", range_min_m, " must be in [0, range_max_m = ", range_max_m, ")");
    if (!std::isfinite(range_max_m)) throw_error("Lidar2dParams: range_max_m = ", range_max_m, " must be finite");
    if (!(mount_height_m >= 0.f && std::isfinite(mount_height_m)))
      throw_error("Lidar2dParams: mount_height_m = ", mount_height_m, " must be finite and >= 0");
    if (!(scan_time_s > 0.f && std::isfinite(scan_time_s)))
      throw_error("Lidar2dParams: scan_time_s = ", scan_time_s, " must be finite and > 0");
  }
};

/// Beams from angle_min to angle_max inclusive. Precondition: params valid.
[[nodiscard]] inline std::size_t beam_count(const Lidar2dParams& p) noexcept {
  // Rounded, since span / increment of exact decimal specs lands a hair off an integer.
  return static_cast<std::size_t>(std::lround((p.angle_max_rad - p.angle_min_rad) / p.angle_increment_rad)) + 1;
}

/// A LaserScan with this sensor's fields and beam_count() ranges at +inf
/// (REP-117: no return), intensities empty. time_increment is the mirror's
/// time per increment, scan_time * increment / 2 pi, whatever the span.
/// \throw travkit::Error when the params fail validate().
[[nodiscard]] inline LaserScan make_empty_scan(const Lidar2dParams& p) {
  p.validate();
  LaserScan scan;
  scan.angle_min = p.angle_min_rad;
  scan.angle_max = p.angle_max_rad;
  scan.angle_increment = p.angle_increment_rad;
  scan.time_increment = p.scan_time_s * p.angle_increment_rad / (2.f * kPi<float>);
  scan.scan_time = p.scan_time_s;
  scan.range_min = p.range_min_m;
  scan.range_max = p.range_max_m;
  scan.ranges.assign(beam_count(p), std::numeric_limits<float>::infinity());
  return scan;
}

/// Slamtec RPLIDAR A3: 360 deg, 16,000 samples/s at 10 Hz = 1600 beams
/// (0.225 deg), 0.2-25 m.
[[nodiscard]] inline Lidar2dParams rplidar_a3() noexcept {
  Lidar2dParams p;
  p.angle_increment_rad = 2.f * kPi<float> / 1600.f;
  p.angle_min_rad = -kPi<float>;
  p.angle_max_rad = kPi<float> - p.angle_increment_rad;
  p.range_min_m = 0.2f;
  p.range_max_m = 25.f;
  p.scan_time_s = 0.1f;
  return p;
}

/// Hokuyo UTM-30LX: 270 deg at 0.25 deg = 1081 beams, 0.1-30 m, 40 Hz.
[[nodiscard]] inline Lidar2dParams hokuyo_utm30lx() noexcept {
  Lidar2dParams p;
  p.angle_min_rad = deg_to_rad(-135.f);
  p.angle_max_rad = deg_to_rad(135.f);
  p.angle_increment_rad = deg_to_rad(0.25f);
  p.range_min_m = 0.1f;
  p.range_max_m = 30.f;
  p.scan_time_s = 0.025f;
  return p;
}

/// SICK LMS 2xx in its 180 deg, 0.5 deg mode (361 beams), as in the CARMEN
/// logs of Radish: 81.91 m is the "no return" code, so readers should map
/// r >= range_max to +inf. 0.5 deg interlaces two 75 Hz mirror turns.
[[nodiscard]] inline Lidar2dParams sick_lms_180() noexcept {
  Lidar2dParams p;
  p.angle_min_rad = -kPi<float> / 2.f;
  p.angle_max_rad = kPi<float> / 2.f;
  p.angle_increment_rad = deg_to_rad(0.5f);
  p.range_min_m = 0.01f;
  p.range_max_m = 81.91f;
  p.scan_time_s = 2.f / 75.f;
  return p;
}

}  // namespace travkit::sensors
