#pragma once
// What the simulated auto-mapping loop is configured with: the robot's 2D
// LiDAR, the map, the robot's size and speed, and the frontier and scan
// insertion rules (paper 003 Sec. 4.2.2, the mock sales floor of 4.4.2).
#include <cmath>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/noise.hpp"

namespace travkit::exploration {

/// A low-cost 2D LiDAR: 360 deg at 0.5 deg, 0.15-8 m, 0.25 m above the floor.
[[nodiscard]] inline sensors::Lidar2dParams low_cost_lidar() noexcept {
  sensors::Lidar2dParams p;
  p.angle_increment_rad = kPi<float> / 360.0f;
  p.angle_min_rad = -kPi<float>;
  p.angle_max_rad = kPi<float> - p.angle_increment_rad;
  p.range_min_m = 0.15f;
  p.range_max_m = 8.0f;
  p.mount_height_m = 0.25f;
  return p;
}

/// Everything explore_scene() is configured with. The defaults are a small
/// indoor robot: 0.2 m radius at 0.4 m/s, mapping at 5 cm.
struct SimExplorationParams {
  sensors::Lidar2dParams lidar = low_cost_lidar();  ///< the robot's scanner, mounted at the robot's centre
  sim::RangeNoise noise{true, 0.01, 0.0, 0.005};    ///< range noise of the scans (seeded by the caller)
  double resolution_m = 0.05;                       ///< [m] map cell side
  double map_margin_m = 0.5;                        ///< [m] map bounds = scene bounds grown by this
  double robot_radius_m = 0.2;                      ///< [m] obstacles are inflated by this for goals and paths
  double speed_mps = 0.4;                           ///< [m/s] fixed driving speed
  double scan_spacing_m = 0.25;                     ///< [m] travel between scans along the path
  double dwell_s = 1.0;                             ///< [s] standing at each goal, scanning (Sec. 4.2.2)
  double blacklist_radius_m = 0.4;                  ///< [m] around goals reached without the frontier going away
  int max_goals = 400;                              ///< safety net only: the loop must end long before
  FrontierParams frontiers;                         ///< median size and region size limits
  mapping::InsertionParams insertion;               ///< scan insertion rules

  /// \throw travkit::Error naming the field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    lidar.validate();
    noise.validate();
    frontiers.validate();
    insertion.validate();
    const auto positive = [](double v, const char* name) {
      if (!(std::isfinite(v) && v > 0.0)) throw_error("SimExplorationParams.", name, " = ", v, " must be finite and > 0");
    };
    positive(resolution_m, "resolution_m");
    positive(speed_mps, "speed_mps");
    positive(scan_spacing_m, "scan_spacing_m");
    const auto non_negative = [](double v, const char* name) {
      if (!(std::isfinite(v) && v >= 0.0)) throw_error("SimExplorationParams.", name, " = ", v, " must be finite and >= 0");
    };
    non_negative(map_margin_m, "map_margin_m");
    non_negative(robot_radius_m, "robot_radius_m");
    non_negative(dwell_s, "dwell_s");
    non_negative(blacklist_radius_m, "blacklist_radius_m");
    if (max_goals < 1) throw_error("SimExplorationParams.max_goals = ", max_goals, " must be >= 1");
  }
};

}  // namespace travkit::exploration
