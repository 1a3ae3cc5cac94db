#pragma once
// What the examples use to tell why nothing in an input was usable: medians
// of what was read, the time unit a too-long time step suggests, and what a
// CARMEN log without FLASER lines holds instead.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "travkit/localization/carmen_log.hpp"

namespace travkit_examples {

/// The median of the finite `values` (taken by value: it reorders them); NaN when none is.
inline double median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return std::nan("");
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

/// The median step between consecutive finite times that increase; NaN when there is none.
inline double median_step(const std::vector<double>& times) {
  std::vector<double> steps;
  double previous = std::nan("");
  for (const double t : times) {
    if (!std::isfinite(t)) continue;
    if (t > previous) steps.push_back(t - previous);  // false while previous is NaN
    previous = t;
  }
  return median(std::move(steps));
}

/// Why every sample after the first restarted `who` (a detector) when the
/// samples are a median `step` apart, more than the `max_gap_s` [s] it
/// bridges: the unit that would make `step` a common sampling interval
/// (about 1 ms to 10 s), with the gap itself as the other explanation.
inline std::string explain_long_steps(double step, double max_gap_s, const std::string& who) {
  const char* unit = step < 1e4 ? "milliseconds" : step < 1e7 ? "microseconds" : "nanoseconds";
  return std::string("timestamps look like ") + unit + " (the median step between samples is " + number_text(step) +
         ", more than the " + number_text(max_gap_s) + " s gap " + who +
         " bridges): give the time column in seconds";
}

/// Why the CARMEN log read from `path` gave no FLASER line: what it held instead.
inline std::string no_flaser_line(const std::string& path, const travkit::localization::CarmenLog& log) {
  const std::size_t other = log.comment_lines + log.skipped_lines + log.odometry.size() + log.params.size();
  if (other == 0) return "'" + path + "' holds no FLASER line (the file is empty)";
  return "'" + path + "' holds no FLASER line, only " + std::to_string(log.comment_lines) + " comment, " +
         std::to_string(log.odometry.size()) + " ODOM, " + std::to_string(log.params.size()) + " PARAM and " +
         std::to_string(log.skipped_lines) +
         " other lines: the scans must be FLASER lines (old-style CARMEN laser messages)";
}

/// Whether x, y and yaw are all finite (a NaN pose moves and scores nothing).
inline bool finite_pose(const travkit::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

/// "lines 3, 9, 12" or "lines 3, 9, 12, ... (40 in all)": the first few of `lines` for a message.
inline std::string line_list(const std::vector<std::size_t>& lines) {
  std::string text = lines.size() == 1 ? "line " : "lines ";
  for (std::size_t k = 0; k < lines.size() && k < 5; ++k) text += (k > 0 ? ", " : "") + std::to_string(lines[k]);
  if (lines.size() > 5) text += ", ... (" + std::to_string(lines.size()) + " in all)";
  return text;
}

}  // namespace travkit_examples
