#include "carmen_file.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "gzip_text.hpp"
#include "travkit/core/error.hpp"

namespace travkit_examples {

travkit::localization::CarmenLog read_carmen_log_any(const std::string& path,
                                                     const travkit::localization::CarmenReadOptions& options) {
  std::string text;
  try {
    text = read_text_maybe_gzip(path);
  } catch (const travkit::Error& e) {
    travkit::detail::throw_error("CARMEN log: ", e.what());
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
