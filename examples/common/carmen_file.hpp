#pragma once
// CARMEN logs as the data sets ship them: plain text or gzip (.log.gz),
// told apart by content, not by name.
#include <string>

#include "travkit/localization/carmen_log.hpp"

namespace travkit_examples {

/// read_carmen_log on the file at `path`, decompressed first when it is
/// gzip. \throw travkit::Error when the file cannot be opened, is a
/// damaged gzip stream, or as read_carmen_log.
travkit::localization::CarmenLog read_carmen_log_any(const std::string& path,
                                                     const travkit::localization::CarmenReadOptions& options = {});

}  // namespace travkit_examples

namespace travkit_examples {

/// Spaces the log's scans by the front laser's angular resolution when a
/// PARAM line gives it (laser_front_laser_resolution or
/// laser_frontlaser_resolution [deg]) and the widest scan then spans at
/// most 360 deg; otherwise keeps read_carmen_log's 180 deg. Returns a
/// line for the user saying which.
std::string use_logged_beam_spacing(travkit::localization::CarmenLog& log);

/// What was read: "F FLASER, O ODOM (R raw odometry), P PARAM, C comment, S other lines".
std::string carmen_log_summary(const travkit::localization::CarmenLog& log);

}  // namespace travkit_examples
