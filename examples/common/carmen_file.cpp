#include "carmen_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "travkit/core/error.hpp"

namespace travkit_examples {

travkit::localization::CarmenLog read_carmen_log_any(const std::string& path,
                                                     const travkit::localization::CarmenReadOptions& options) {
  // gzread passes a file that is not gzip through unchanged, so one path
  // reads both; its own buffering keeps memory at one copy of the text.
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), gzclose);
  if (!file) travkit::detail::throw_error("CARMEN log: cannot open '", path, "'");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file.get(), buffer, sizeof buffer);
    if (n < 0) {
      int code = 0;
      const char* message = gzerror(file.get(), &code);
      travkit::detail::throw_error("CARMEN log '", path, "': ", message != nullptr ? message : "read error");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  std::istringstream in(text);
  return travkit::localization::read_carmen_log(in, options);
}

}  // namespace travkit_examples

namespace travkit_examples {

std::string use_logged_beam_spacing(travkit::localization::CarmenLog& log) {
  std::size_t widest = 1;
  for (const auto& laser : log.lasers) widest = std::max(widest, laser.scan.ranges.size());
  for (const char* name : {"laser_front_laser_resolution", "laser_frontlaser_resolution"}) {
    const std::optional<double> degrees = travkit::localization::carmen_param(log, name);
    if (!degrees) continue;
    if (!(*degrees > 0.0 && *degrees * double(widest - 1) <= 360.0)) {
      return std::string("PARAM ") + name + " " + std::to_string(*degrees) + " deg does not fit " +
             std::to_string(widest) + " beams in 360 deg: ignored, beams spread over 180 deg";
    }
    travkit::localization::set_beam_spacing(log, travkit::deg_to_rad(*degrees));
    char text[160];
    std::snprintf(text, sizeof text, "beams %.3g deg apart (PARAM %s)", *degrees, name);
    return text;
  }
  return "beams spread over 180 deg (no laser resolution PARAM in the log)";
}

std::string carmen_log_summary(const travkit::localization::CarmenLog& log) {
  std::size_t raw = 0;
  for (const auto& odometry : log.odometry) raw += travkit::localization::is_raw_odometry(odometry) ? 1 : 0;
  return std::to_string(log.lasers.size()) + " FLASER, " + std::to_string(log.odometry.size()) + " ODOM (" +
         std::to_string(raw) + " raw odometry, " + std::to_string(log.odometry.size() - raw) +
         " stamped 0), " + std::to_string(log.params.size()) + " PARAM, " + std::to_string(log.comment_lines) +
         " comment and " + std::to_string(log.skipped_lines) + " other lines";
}

}  // namespace travkit_examples
