#pragma once
// CARMEN log files (the text logs of the CARMEN robot toolkit, as in the
// Radish and Freiburg data sets): FLASER laser lines with the laser and
// odometry poses, and ODOM lines.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/io/detail/parse.hpp"

namespace travkit::localization {

/// How FLASER ranges become a LaserScan. FLASER lines carry no geometry:
/// CARMEN's front laser spans 180 deg centred on the robot's +x.
struct CarmenReadOptions {
  double fov_rad = kPi<double>;  ///< [rad] from the first to the last beam, centred on +x, in (0, 2 pi]
  double max_range_m = 81.91;    ///< [m] readings at or beyond this are "no return" (SICK's 81.91 code) and read +inf, > 0
  double min_range_m = 0.0;      ///< [m] the scans' range_min, in [0, max_range_m)

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(fov_rad > 0.0 && fov_rad <= 2.0 * kPi<double>)) {
      throw_error("CarmenReadOptions.fov_rad = ", fov_rad, " must be in (0, 2 pi]");
    }
    if (!(std::isfinite(max_range_m) && max_range_m > 0.0)) {
      throw_error("CarmenReadOptions.max_range_m = ", max_range_m, " must be finite and > 0");
    }
    if (!(min_range_m >= 0.0 && min_range_m < max_range_m)) {
      throw_error("CarmenReadOptions.min_range_m = ", min_range_m, " must be in [0, max_range_m)");
    }
  }
};

/// `FLASER n r_1 .. r_n x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp`.
struct CarmenLaser {
  std::size_t line = 0;  ///< 1-based line number in the log
  /// Beam i at -fov/2 + i fov / (n - 1) (0 for n = 1); ranges >= max_range_m
  /// are +inf, negative ones NaN; stamp = ipc_timestamp.
  LaserScan scan;
  Pose2 laser_pose;  ///< [m, m, rad] x y theta: the laser's pose (corrected, if the log was)
  Pose2 odometry;    ///< [m, m, rad] odom_x odom_y odom_theta: the robot's raw odometry
  double timestamp = 0.0;         ///< [s] ipc_timestamp, when the reading was taken
  std::string hostname;           ///< ipc_hostname
  double logger_timestamp = 0.0;  ///< [s] logger_timestamp, relative to the start of logging
};

/// `ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp`.
struct CarmenOdometry {
  std::size_t line = 0;  ///< 1-based line number in the log
  Pose2 pose;            ///< [m, m, rad]
  double tv = 0.0;       ///< [m/s] translational velocity
  double rv = 0.0;       ///< [rad/s] rotational velocity
  double accel = 0.0;    ///< [m/s^2]
  double timestamp = 0.0;
  std::string hostname;
  double logger_timestamp = 0.0;
};

/// `PARAM name value ...`: one setting of the robot that recorded the log.
struct CarmenParam {
  std::size_t line = 0;  ///< 1-based line number in the log
  std::string name;
  std::string value;  ///< the word after the name, as written
};

struct CarmenLog {
  std::vector<CarmenLaser> lasers;      ///< every FLASER line, in file order
  std::vector<CarmenOdometry> odometry;  ///< every ODOM line, in file order
  std::vector<CarmenParam> params;      ///< every PARAM line with a name and a value, in file order
  std::size_t comment_lines = 0;        ///< lines starting with '#'
  std::size_t skipped_lines = 0;        ///< lines of other message types (SYNC, RAWLASER1, NEFF, ...)
};

/// True for an ODOM line the robot's wheel encoders wrote. Logs whose poses
/// were corrected by SLAM (the Radish / Freiburg "-corrected" logs) also
/// hold ODOM lines stamped ipc_timestamp 0 after each scan, copies of the
/// corrected pose: those are not odometry, and feeding them to a filter
/// would hand it the answer.
[[nodiscard]] inline bool is_raw_odometry(const CarmenOdometry& odometry) noexcept {
  return odometry.timestamp != 0.0;
}

/// The number of the last PARAM line called `name`, if it has one that
/// reads as a finite number.
[[nodiscard]] inline std::optional<double> carmen_param(const CarmenLog& log, std::string_view name) {
  for (auto it = log.params.rbegin(); it != log.params.rend(); ++it) {
    if (it->name != name) continue;
    const std::optional<double> v = io::detail::parse_number<double>(it->value);
    if (v && std::isfinite(*v)) return v;
    return std::nullopt;
  }
  return std::nullopt;
}

/// For every FLASER line (same order as log.lasers), the index into
/// log.odometry of the last raw ODOM line (is_raw_odometry) before it in the
/// file, or npos when none precedes it. File order, not timestamps: logs
/// written with "%g" stamps (1.13486e+09) give hundreds of lines one stamp.
[[nodiscard]] inline std::vector<std::size_t> raw_odometry_before_scans(const CarmenLog& log) {
  std::vector<std::size_t> before(log.lasers.size(), std::size_t(-1));
  std::size_t next_odometry = 0, last_raw = std::size_t(-1);
  for (std::size_t k = 0; k < log.lasers.size(); ++k) {
    while (next_odometry < log.odometry.size() && log.odometry[next_odometry].line < log.lasers[k].line) {
      if (is_raw_odometry(log.odometry[next_odometry])) last_raw = next_odometry;
      ++next_odometry;
    }
    before[k] = last_raw;
  }
  return before;
}

/// For every FLASER line (same order as log.lasers), the robot's raw
/// odometry when the scan was taken, as a transform lookup would give it:
/// between a, the last raw ODOM line before the scan in the file, and b,
/// the first after it, at u = (t_scan - t_a) / (t_b - t_a) clamped to
/// [0, 1] (x, y linearly, theta along the shorter arc); at u = 1/2 when a
/// and b carry the same stamp (logs written with "%g" stamps, 1.13486e+09,
/// give hundreds of lines one stamp: the scan is known only to lie between
/// them); a alone when no raw ODOM line follows; nullopt when none
/// precedes. Taking a alone lags the scan by up to one odometry period,
/// 20 deg and more in a fast turn, and a log that drops messages during a
/// turn can leave a scan with the pose from before the turn.
[[nodiscard]] inline std::vector<std::optional<Pose2>> raw_odometry_at_scans(const CarmenLog& log) {
  const std::vector<std::size_t> before = raw_odometry_before_scans(log);
  std::vector<std::optional<Pose2>> at(log.lasers.size());
  std::size_t after = 0;  // first raw ODOM after the current scan, in the file
  for (std::size_t k = 0; k < log.lasers.size(); ++k) {
    if (before[k] == std::size_t(-1)) continue;
    const CarmenOdometry& a = log.odometry[before[k]];
    after = std::max(after, before[k] + 1);
    while (after < log.odometry.size() &&
           (log.odometry[after].line < log.lasers[k].line || !is_raw_odometry(log.odometry[after]))) {
      ++after;
    }
    at[k] = a.pose;
    if (after == log.odometry.size()) continue;
    const CarmenOdometry& b = log.odometry[after];
    const double t = log.lasers[k].timestamp;
    double u = 0.5;
    if (a.timestamp < b.timestamp) {
      u = std::clamp((t - a.timestamp) / (b.timestamp - a.timestamp), 0.0, 1.0);
    } else if (a.timestamp != b.timestamp) {
      continue;  // stamps running backwards: no telling where the scan lies, keep a
    }
    if (!std::isfinite(u)) continue;  // a NaN scan stamp
    at[k] = Pose2{a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
                  wrap_to_pi(a.pose.yaw + u * angle_difference(b.pose.yaw, a.pose.yaw))};
  }
  return at;
}

/// Re-spaces every scan of the log `increment_rad` apart, centred on +x
/// (CARMEN's front laser), for logs whose PARAM lines give the laser's
/// angular resolution: 180 beams 1 deg apart span 179 deg, not the 180 deg
/// read_carmen_log assumes. Preconditions: increment_rad > 0.
inline void set_beam_spacing(CarmenLog& log, double increment_rad) {
  for (CarmenLaser& laser : log.lasers) {
    LaserScan& scan = laser.scan;
    const double half = 0.5 * increment_rad * double(scan.ranges.size() - 1);
    scan.angle_min = static_cast<float>(-half);
    scan.angle_max = static_cast<float>(half);
    scan.angle_increment = static_cast<float>(scan.ranges.size() > 1 ? increment_rad : 0.0);
  }
}

namespace detail {

/// The words of one line and where they came from, for error messages.
class CarmenFields {
 public:
  CarmenFields(std::size_t line, std::string_view type, const std::vector<std::string_view>& words)
      : line_(line), type_(type), words_(words) {}

  [[nodiscard]] std::size_t size() const noexcept { return words_.size(); }

  [[nodiscard]] double number(std::size_t k, const char* field) const {
    const std::optional<double> v = io::detail::parse_number<double>(words_[k]);
    if (!v) {
      travkit::detail::throw_error("CARMEN log line ", line_, ": ", type_, " ", field, ": '", words_[k],
                                   "' is not a number");
    }
    return *v;
  }
  [[nodiscard]] Pose2 pose(std::size_t k, const char* field) const {
    return {number(k, field), number(k + 1, field), number(k + 2, field)};
  }
  [[nodiscard]] std::string word(std::size_t k) const { return std::string(words_[k]); }

  /// \throw travkit::Error unless there are exactly `expected` words.
  void require(std::size_t expected, const char* layout) const {
    if (words_.size() != expected) {
      travkit::detail::throw_error("CARMEN log line ", line_, ": ", type_, " needs ", expected, " fields (", layout,
                                   "), found ", words_.size());
    }
  }

 private:
  std::size_t line_;
  std::string_view type_;
  const std::vector<std::string_view>& words_;
};

inline CarmenLaser parse_flaser(const CarmenFields& f, std::size_t line, const CarmenReadOptions& options) {
  constexpr const char* kLayout = "FLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp";
  if (f.size() < 2) f.require(11, kLayout);
  const double n_value = f.number(1, "reading count");
  if (!(n_value >= 1.0 && n_value == std::floor(n_value) && n_value <= double(f.size()))) {
    travkit::detail::throw_error("CARMEN log line ", line, ": FLASER reading count ", n_value,
                                 " must be a whole number from 1 to the fields on the line");
  }
  const auto n = static_cast<std::size_t>(n_value);
  f.require(n + 11, kLayout);
  CarmenLaser laser;
  laser.line = line;
  LaserScan& scan = laser.scan;
  const double half = 0.5 * options.fov_rad;
  scan.angle_min = static_cast<float>(-half);
  scan.angle_max = static_cast<float>(n == 1 ? -half : half);
  scan.angle_increment = static_cast<float>(n == 1 ? 0.0 : options.fov_rad / double(n - 1));
  scan.range_min = static_cast<float>(options.min_range_m);
  scan.range_max = static_cast<float>(options.max_range_m);
  scan.ranges.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = f.number(2 + k, "range");
    scan.ranges[k] = r >= options.max_range_m ? std::numeric_limits<float>::infinity()
                     : r >= 0.0             ? static_cast<float>(r)
                                            : std::numeric_limits<float>::quiet_NaN();
  }
  laser.laser_pose = f.pose(n + 2, "laser pose");
  laser.odometry = f.pose(n + 5, "odometry pose");
  laser.timestamp = f.number(n + 8, "ipc_timestamp");
  laser.hostname = f.word(n + 9);
  laser.logger_timestamp = f.number(n + 10, "logger_timestamp");
  scan.stamp = laser.timestamp;
  return laser;
}

inline CarmenOdometry parse_odom(const CarmenFields& f, std::size_t line) {
  f.require(10, "ODOM x y theta tv rv accel ipc_timestamp hostname logger_timestamp");
  CarmenOdometry odom;
  odom.line = line;
  odom.pose = f.pose(1, "pose");
  odom.tv = f.number(4, "tv");
  odom.rv = f.number(5, "rv");
  odom.accel = f.number(6, "accel");
  odom.timestamp = f.number(7, "ipc_timestamp");
  odom.hostname = f.word(8);
  odom.logger_timestamp = f.number(9, "logger_timestamp");
  return odom;
}

}  // namespace detail

/// Reads a CARMEN log. Tolerated: blank lines, '#' comment lines (counted),
/// PARAM lines (kept as text in params; one without a value is skipped) and
/// lines of any other message type (SYNC, RAWLASER*, ROBOTLASER*, NEFF, ...:
/// counted in skipped_lines, not checked). FLASER and ODOM lines must be
/// complete: the exact field count and numbers where numbers belong.
/// \throw travkit::Error for invalid options or a malformed FLASER or ODOM
///        line; the message gives the line number and the field.
[[nodiscard]] inline CarmenLog read_carmen_log(std::istream& in, const CarmenReadOptions& options = {}) {
  options.validate();
  CarmenLog log;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    const std::vector<std::string_view> words = io::detail::split_words(text);
    if (words.empty()) continue;
    if (words[0].front() == '#') {
      ++log.comment_lines;
      continue;
    }
    const detail::CarmenFields fields(line, words[0], words);
    if (words[0] == "FLASER") {
      log.lasers.push_back(detail::parse_flaser(fields, line, options));
    } else if (words[0] == "ODOM") {
      log.odometry.push_back(detail::parse_odom(fields, line));
    } else if (words[0] == "PARAM" && words.size() >= 3) {
      log.params.push_back({line, std::string(words[1]), std::string(words[2])});
    } else {
      ++log.skipped_lines;
    }
  }
  if (in.bad()) travkit::detail::throw_error("CARMEN log: read error");
  return log;
}

/// \throw travkit::Error when the file cannot be opened, or as read_carmen_log.
[[nodiscard]] inline CarmenLog read_carmen_log_file(const std::string& path, const CarmenReadOptions& options = {}) {
  std::ifstream in(path);
  if (!in) travkit::detail::throw_error("CARMEN log: cannot open '", path, "'");
  return read_carmen_log(in, options);
}

}  // namespace travkit::localization
