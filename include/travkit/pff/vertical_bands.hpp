#pragma once
#include <cstdint>

#include "travkit/pff/params.hpp"

namespace travkit::pff {

/// The sections of the vertical filter (paper 000, Fig. 3a), by height z in
/// the base frame [m]:
///
///     z > h_r                             kAboveRobot  dropped (red section)
///     min_obstacle_height <= z <= h_r     kObstacle    kept (green section)
///     floor_tolerance < z < min_obstacle  kClearance   dropped: low enough to drive over
///     -hole_depth <= z <= floor_tolerance kFloor       kept apart: locates the floor border
///     z < -hole_depth                     kHole        below the floor: stairs down, holes (blue)
///
/// A NaN height is kInvalid.
enum class Band : std::uint8_t { kInvalid, kAboveRobot, kObstacle, kClearance, kFloor, kHole };

/// Classifies heights by the thresholds of a PffParams.
struct VerticalBands {
  float robot_height_m = 0.4f;
  float min_obstacle_height_m = 0.05f;
  float floor_tolerance_m = 0.03f;
  float hole_depth_m = 0.08f;

  static VerticalBands from(const PffParams& p) noexcept {
    return {p.robot_height_m, p.min_obstacle_height_m, p.floor_tolerance_m, p.hole_depth_m};
  }

  [[nodiscard]] Band classify(float z) const noexcept {
    if (z > robot_height_m) return Band::kAboveRobot;
    if (z >= min_obstacle_height_m) return Band::kObstacle;
    if (z > floor_tolerance_m) return Band::kClearance;
    if (z >= -hole_depth_m) return Band::kFloor;
    if (z < -hole_depth_m) return Band::kHole;
    return Band::kInvalid;  // only NaN fails every comparison above
  }
};

}  // namespace travkit::pff
