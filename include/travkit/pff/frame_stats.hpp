#pragma once
#include <cstdint>

namespace travkit::pff {

/// What stage 1 decided for one point; each dropped point is counted once,
/// by the first test it fails: invalid, range, height, then (in the caller,
/// which computes the angle) field of view.
enum class PointCode : std::uint8_t {
  kInvalid = 0,   ///< non-finite coordinate
  kRange = 1,     ///< horizontal distance outside [range_min, range_max) (also finite points whose distance overflows)
  kHeight = 2,    ///< above h_r or in the ground-clearance band
  kFov = 3,       ///< outside [-theta/2, theta/2]
  kFloorOnly = 4, ///< floor, counted but not needed (holes off)
  kObstacle = 5,
  kFloor = 6,
  kHole = 7,
};
inline constexpr int kPointCodes = 8;

/// Why a bin's range is what it is, as far as the stair rule goes (one per
/// bin, Filter::wall_reasons()).
enum class WallReason : std::uint8_t {
  kNone = 0,            ///< not a hole bin
  kFloorBorder,         ///< wall at the farthest floor return before the hole
  kNoFloorFixed,        ///< no floor before a deep hole: wall at fixed_wall_distance_m
  kNoFloorCrossing,     ///< no floor before a deep hole: wall where its rays cross the floor plane
  kShallowIgnored,      ///< hole bin, no floor seen before it, nothing deeper than blind_hole_depth_m: no wall
  kObstacleNearer,      ///< a wall was due but an obstacle is nearer: the obstacle's range stands
};


/// What one frame did, point by point. Each input point is counted once, by
/// the first test it fails, in this order: invalid, range, height, field of
/// view; the rest are floor, obstacle or hole points.
struct FrameStats {
  std::uint64_t input_points = 0;
  std::uint64_t dropped_invalid = 0;  ///< NaN or inf coordinate; in a depth image, a depth that is 0, NaN or outside the intrinsics' range
  std::uint64_t dropped_range = 0;    ///< horizontal distance outside [range_min_m, range_max_m)
  std::uint64_t dropped_height = 0;   ///< above h_r, or in the ground-clearance band
  std::uint64_t dropped_fov = 0;      ///< angle outside [-theta/2, theta/2]
  std::uint64_t floor_points = 0;     ///< in the floor band
  std::uint64_t obstacle_points = 0;  ///< in the obstacle band
  std::uint64_t hole_points = 0;      ///< below the floor by more than hole_depth_m
  std::uint64_t hole_points_on_slope = 0;  ///< of hole_points: within the ground slope allowance, not counted as holes
  std::uint64_t hole_points_in_blind_zone = 0; ///< of hole_points: their rays crossed the floor nearer than any floor return of the frame
  std::uint32_t hole_bins = 0;        ///< bins holding at least min_hole_points hole points (beyond the slope allowance)
  std::uint32_t wall_bins = 0;        ///< bins whose range is a virtual wall
  std::uint32_t walls_at_floor_border = 0;  ///< of wall_bins: at the last floor return before the hole
  std::uint32_t walls_without_floor = 0;    ///< of wall_bins: no floor seen before a hole deeper than blind_hole_depth_m
  std::uint32_t shallow_holes_ignored = 0;  ///< hole bins with no floor seen and no point deeper than blind_hole_depth_m
  std::uint32_t filled_bins = 0;      ///< bins with a range (obstacle or wall)
};

}  // namespace travkit::pff
