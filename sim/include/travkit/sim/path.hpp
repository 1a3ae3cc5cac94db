#pragma once
// A robot's route through a scene, sampled where it takes its scans.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::sim {

/// Poses every `step_m` metres along the polyline through `waypoints` [m],
/// the first waypoint included and the last one added when the arc length
/// is not a multiple of step_m; each pose faces along its segment (the
/// previous segment's heading at a waypoint, the first segment's at the
/// start). Zero-length segments are skipped. One waypoint gives one pose
/// facing +x.
/// \throw travkit::Error for no waypoints, a non-finite waypoint, or a
///        step_m that is not finite and > 0.
[[nodiscard]] inline std::vector<Pose2> sample_path(const std::vector<Eigen::Vector2d>& waypoints, double step_m) {
  using travkit::detail::throw_error;
  if (waypoints.empty()) throw_error("sample_path: no waypoints");
  if (!(std::isfinite(step_m) && step_m > 0.0)) throw_error("sample_path: step_m = ", step_m, " must be finite and > 0");
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (!waypoints[k].allFinite()) throw_error("sample_path: waypoint ", k, " is not finite");
  }
  // One waypoint is one pose facing +x. Said here, before the loops, so that
  // GCC 12 does not follow a one-element route into them and warn
  // (-Warray-bounds) about reads the loop conditions rule out.
  if (waypoints.size() == 1) return {Pose2{waypoints[0].x(), waypoints[0].y(), 0.0}};
  std::vector<Pose2> poses;
  double heading = 0.0;
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::Vector2d d = waypoints[k] - waypoints[k - 1];
    if (d.norm() > 0.0) {
      heading = std::atan2(d.y(), d.x());
      break;
    }
  }
  poses.push_back({waypoints[0].x(), waypoints[0].y(), heading});
  double carried = 0.0;  // arc length since the last pose
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::Vector2d a = waypoints[k - 1], d = waypoints[k] - a;
    const double length = d.norm();
    if (!(length > 0.0)) continue;
    heading = std::atan2(d.y(), d.x());
    // Positions are computed from the segment start each time, so rounding
    // does not accumulate over a long route.
    double s = step_m - carried;
    for (; s <= length + 1e-12; s += step_m) {
      const Eigen::Vector2d p = a + d * (std::min(s, length) / length);
      poses.push_back({p.x(), p.y(), heading});
    }
    carried = length - (s - step_m);
  }
  const Eigen::Vector2d last = waypoints.back();
  if (std::hypot(poses.back().x - last.x(), poses.back().y - last.y()) > 1e-9) {
    poses.push_back({last.x(), last.y(), heading});
  }
  return poses;
}

/// Length [m] of the polyline through `points`.
[[nodiscard]] inline double path_length(const std::vector<Eigen::Vector2d>& points) noexcept {
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
  return length;
}

}  // namespace travkit::sim
