#pragma once
// nav_msgs/OccupancyGrid (ROS 1 or ROS 2) <-> travkit's Grid concept
// (core/grid.hpp): a message read in place as a RosGridView, any Grid
// written into a message.
#include <cmath>
#include <cstdint>
#include <string>

#include "travkit/core/error.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/ros/stamp.hpp"

namespace travkit::ros {

/// The yaw [rad] of a geometry_msgs/Quaternion (members x, y, z, w), which
/// need not be normalised. A map's origin turned about anything but z has
/// no meaning for a 2D grid: its tilt is ignored, as map_server does.
/// \throw travkit::Error for a non-finite or zero quaternion.
template <class Quaternion>
[[nodiscard]] double quaternion_yaw(const Quaternion& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  const double norm2 = x * x + y * y + z * z + w * w;
  if (!(std::isfinite(norm2) && norm2 > 1e-12)) {
    travkit::detail::throw_error("quaternion_yaw: quaternion (", x, ", ", y, ", ", z, ", ", w,
                                 ") is zero or not finite");
  }
  return std::atan2(2.0 * (w * z + x * y), norm2 - 2.0 * (y * y + z * z));
}

/// Writes a rotation of `yaw_rad` about z into a geometry_msgs/Quaternion.
template <class Quaternion>
void yaw_to_quaternion(double yaw_rad, Quaternion& q) noexcept {
  q.x = 0.0;
  q.y = 0.0;
  q.z = std::sin(yaw_rad / 2.0);
  q.w = std::cos(yaw_rad / 2.0);
}

/// An OccupancyGrid message seen as a Grid, in place (no copy): its info's
/// width, height, resolution and origin (x, y, yaw; z ignored) and its data.
/// The message must outlive the view.
/// \throw travkit::Error when data does not hold width * height values or
///        the geometry fails check_grid (size, resolution, origin).
template <class GridMessage>
[[nodiscard]] RosGridView grid_view(const GridMessage& message) {
  const auto& info = message.info;
  const std::uint64_t cells = std::uint64_t(info.width) * info.height;
  if (info.width > std::uint32_t(kMaxGridCells) || info.height > std::uint32_t(kMaxGridCells) ||
      cells > std::uint64_t(kMaxGridCells)) {
    travkit::detail::throw_error("grid_view: grid of ", info.width, " x ", info.height,
                                 " cells exceeds the limit of ", kMaxGridCells);
  }
  if (message.data.size() != cells) {
    travkit::detail::throw_error("grid_view: data holds ", message.data.size(), " values for ", info.width, " x ",
                                 info.height, " = ", cells, " cells");
  }
  RosGridView view;
  view.width_cells = static_cast<int>(info.width);
  view.height_cells = static_cast<int>(info.height);
  view.resolution_m = double(info.resolution);
  view.origin_pose = Pose2{info.origin.position.x, info.origin.position.y, quaternion_yaw(info.origin.orientation)};
  view.data = message.data.empty() ? nullptr : message.data.data();
  check_grid(view, "grid_view");
  return view;
}

/// How a Grid's probabilities become OccupancyGrid values.
enum class GridValues {
  kPercent,  ///< round(100 p) for p in [0, 1], -1 for unknown (NaN or out of range)
  kTrinary,  ///< 0 free, 100 occupied, -1 unknown, by the grid's own thresholds (grid_thresholds)
};

/// Writes any Grid into an OccupancyGrid message: header (stamp, frame),
/// info (width, height, resolution, origin with z = 0, map_load_time =
/// stamp) and data, row-major from cell (0, 0). data keeps its capacity.
/// \throw travkit::Error when the grid fails check_grid or the stamp does
///        not fit (seconds_to_stamp).
template <class Grid, class GridMessage>
void to_grid_message(const Grid& grid, const std::string& frame_id, double stamp_s, GridMessage& message,
                     GridValues values = GridValues::kPercent) {
  check_grid(grid, "to_grid_message");
  seconds_to_stamp(stamp_s, message.header.stamp);
  seconds_to_stamp(stamp_s, message.info.map_load_time);
  message.header.frame_id.assign(frame_id.begin(), frame_id.end());
  const int width = int(grid.width()), height = int(grid.height());
  message.info.width = static_cast<std::uint32_t>(width);
  message.info.height = static_cast<std::uint32_t>(height);
  message.info.resolution = static_cast<float>(grid.resolution());
  const Pose2 origin(grid.origin());
  message.info.origin.position.x = origin.x;
  message.info.origin.position.y = origin.y;
  message.info.origin.position.z = 0.0;
  yaw_to_quaternion(origin.yaw, message.info.origin.orientation);
  const GridThresholds thresholds = grid_thresholds(grid);
  message.data.resize(std::size_t(width) * std::size_t(height));
  std::size_t index = 0;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i, ++index) {
      std::int8_t v = -1;
      if (values == GridValues::kTrinary) {
        const CellState state = cell_state(grid, i, j, thresholds);
        v = state == CellState::kOccupied ? 100 : state == CellState::kFree ? 0 : -1;
      } else {
        const float p = float(grid.occupancy(i, j));
        if (p >= 0.0f && p <= 1.0f) v = static_cast<std::int8_t>(std::lround(100.0f * p));
      }
      message.data[index] = v;
    }
  }
}

}  // namespace travkit::ros
