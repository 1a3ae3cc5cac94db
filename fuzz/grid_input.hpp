#pragma once
// A small OccupancyGrid whose geometry comes from a fuzzer's input, for the
// mapping targets: by default 0.1 m cells centred on the world origin (so
// most inputs reach the ray casting), with one flag bit raw doubles for the
// resolution and the origin, NaN, inf, 1e300 and denormals included.
#include <cstdint>
#include <optional>

#include "fuzz_input.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit_fuzz {

/// Input: u8 width, u8 height (each mod 64, + 1), u8 flags; with flags bit 0
/// the resolution [m] and the origin x [m], y [m], yaw [rad] follow as raw
/// doubles. nullopt when the constructor refuses the geometry (documented
/// travkit::Error).
inline std::optional<travkit::mapping::OccupancyGrid> take_grid(Input& in) {
  const int width = in.take<std::uint8_t>() % 64 + 1;
  const int height = in.take<std::uint8_t>() % 64 + 1;
  double resolution = 0.1;
  travkit::Pose2 origin{-0.5 * width * resolution, -0.5 * height * resolution, 0.0};
  if (in.take_bool()) {
    resolution = in.take<double>();
    origin = {in.take<double>(), in.take<double>(), in.take<double>()};
  }
  try {
    return travkit::mapping::OccupancyGrid(width, height, resolution, origin);
  } catch (const travkit::Error&) {
    return std::nullopt;
  }
}

inline travkit::Pose2 take_pose2(Input& in) {
  const double x = in.take<double>(), y = in.take<double>();
  return {x, y, in.take<double>()};
}

/// Every cell's log-odds stays finite and within the grid's clamps.
inline void check_cells(const travkit::mapping::OccupancyGrid& grid) {
  const float lo = travkit::mapping::log_odds(grid.params().clamp_min);
  const float hi = travkit::mapping::log_odds(grid.params().clamp_max);
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const float l = grid.log_odds_at(i, j);
      check(l >= lo && l <= hi);
    }
  }
}

}  // namespace travkit_fuzz
