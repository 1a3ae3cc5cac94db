// The CARMEN log reader (localization::read_carmen_log) over arbitrary
// text: any bytes must either read or throw travkit::Error, and a log that
// reads must hold well-formed scans and a raw odometry pose for every scan
// that has one before it.
//
// Input: u8 flags; with bit 0 three raw doubles (fov_rad, max_range_m,
// min_range_m) replace the default options (validate() may throw); the
// rest is the log text.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "travkit/localization/carmen_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  travkit::localization::CarmenReadOptions options;
  if ((in.take<std::uint8_t>() & 1u) != 0) {
    options.fov_rad = in.take<double>();
    options.max_range_m = in.take<double>();
    options.min_range_m = in.take<double>();
  }
  std::istringstream text(std::string(reinterpret_cast<const char*>(in.here()), in.remaining()));
  try {
    const travkit::localization::CarmenLog log = travkit::localization::read_carmen_log(text, options);
    for (const auto& laser : log.lasers) {
      const travkit::LaserScan& scan = laser.scan;
      travkit_fuzz::check(!scan.ranges.empty() && laser.line >= 1);
      for (const float r : scan.ranges) travkit_fuzz::check(std::isnan(r) || r >= 0.0f);
      travkit_fuzz::check(scan.angle_min <= scan.angle_max);
    }
    for (const auto& odom : log.odometry) travkit_fuzz::check(odom.line >= 1);
    // Odometry at each scan: one entry per scan, present only when a raw
    // ODOM line precedes it, and finite when the lines around it are.
    const auto at = travkit::localization::raw_odometry_at_scans(log);
    const auto before = travkit::localization::raw_odometry_before_scans(log);
    travkit_fuzz::check(at.size() == log.lasers.size() && before.size() == log.lasers.size());
    for (std::size_t k = 0; k < at.size(); ++k) {
      travkit_fuzz::check(at[k].has_value() == (before[k] != std::size_t(-1)));
      if (before[k] != std::size_t(-1)) travkit_fuzz::check(before[k] < log.odometry.size());
    }
    (void)travkit::localization::carmen_param(log, "laser_front_laser_resolution");
  } catch (const travkit::Error&) {
    // Invalid options or a malformed FLASER / ODOM line: documented.
  }
  return 0;
}
