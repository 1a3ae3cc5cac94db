#pragma once
// The window of cells one scan insertion can change: what an incremental
// frontier update needs to know after each scan.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"

namespace travkit::exploration {

/// The bounding box, clipped to the grid, of every cell mapping::insert_scan
/// may update for this scan: the sensor's cell and each used beam's end
/// (the hit, or the no-return clearing length), one cell of margin for
/// rounding. Follows insert_scan's rules for which beams are used; costs one
/// pass over the ranges, no traversal. A non-finite pose gives an empty window.
[[nodiscard]] inline CellWindow scan_window(const mapping::OccupancyGrid& grid, const LaserScan& scan,
                                            const Pose2& T_map_sensor, const mapping::InsertionParams& params = {}) {
  params.validate();
  const Eigen::Vector2d sensor = grid.world_to_grid(T_map_sensor.x, T_map_sensor.y);
  // A non-finite pose puts no ray in the grid; converting NaN to int below would be undefined.
  if (!sensor.allFinite() || !std::isfinite(T_map_sensor.yaw)) return {};
  Eigen::Vector2d lo = sensor, hi = sensor;
  const double clear_m = std::min(double(params.no_return_clear_m), double(scan.range_max));
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    const float r = scan.ranges[k];
    const bool no_return = r == std::numeric_limits<float>::infinity() || (std::isfinite(r) && r >= scan.range_max);
    const bool hit = !no_return && std::isfinite(r) && r >= scan.range_min;
    if (!hit && !no_return) continue;
    const double length = hit ? double(r) : clear_m;
    if (length <= 0.0) continue;
    const double angle = double(scan.angle(k)) + T_map_sensor.yaw;
    const Eigen::Vector2d end = grid.world_to_grid(T_map_sensor.x + length * std::cos(angle),
                                                   T_map_sensor.y + length * std::sin(angle));
    if (!end.allFinite()) continue;  // a NaN angle (bad angle fields): insert_scan cannot use it either
    lo = lo.cwiseMin(end);
    hi = hi.cwiseMax(end);
  }
  // Clamp before converting so a far sensor cannot overflow int.
  const auto to_cell = [](double v, int size) {
    return static_cast<int>(std::floor(std::clamp(v, -1.0, double(size) + 1.0)));
  };
  const CellWindow box{to_cell(lo.x(), grid.width()) - 1, to_cell(lo.y(), grid.height()) - 1,
                       to_cell(hi.x(), grid.width()) + 2, to_cell(hi.y(), grid.height()) + 2};
  return box.clipped(grid.width(), grid.height());
}

}  // namespace travkit::exploration
