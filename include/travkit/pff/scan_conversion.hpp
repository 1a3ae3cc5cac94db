#pragma once
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/bin_accumulator.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"

namespace travkit::pff {

/// The range a beam with nothing in its bin reports under a policy [m].
[[nodiscard]] inline float no_return_range(NoReturn policy, float range_max_m) noexcept {
  switch (policy) {
    case NoReturn::kInfinity: return std::numeric_limits<float>::infinity();
    case NoReturn::kRangeMaxPlusOne: return range_max_m + 1.0f;
    case NoReturn::kNaN: return std::numeric_limits<float>::quiet_NaN();
  }
  return std::numeric_limits<float>::infinity();
}

/// Stage 3 (paper 000, Sec. III-C): writes the bins into a LaserScan with
/// the fields of sensor_msgs/LaserScan. `scan.ranges` keeps its capacity
/// from frame to frame. Returns the number of bins with a range.
inline std::uint32_t write_laser_scan(const AngleBins& bins, const BinAccumulator& nearest, const PffParams& params,
                                      double stamp, LaserScan& scan) {
  scan.stamp = stamp;
  scan.angle_min = static_cast<float>(bins.angle_min());
  scan.angle_increment = static_cast<float>(bins.increment());
  scan.angle_max = static_cast<float>(bins.beam_angle(bins.size() - 1));
  scan.time_increment = 0.0f;
  scan.range_min = params.range_min_m;
  scan.range_max = params.range_max_m;
  scan.ranges.resize(bins.size());
  const float empty = no_return_range(params.no_return, params.range_max_m);
  std::uint32_t filled = 0;
  for (std::uint32_t b = 0; b < bins.size(); ++b) {
    // The filters keep d^2 < range_max^2, but the square root of the largest
    // such d^2 can round up to range_max itself; the range is written only
    // when it reads as a hit, so the scan obeys core/range_reading.hpp.
    const float r = std::sqrt(nearest.nearest_d2(b));
    const bool hit = is_hit(r, params.range_min_m, params.range_max_m);
    scan.ranges[b] = hit ? r : empty;
    filled += hit ? 1u : 0u;
  }
  return filled;
}

/// The end of every frame, whatever its input: the statistics from the
/// per-code point counts, the virtual walls (stage 2's last step) and the
/// scan (stage 3).
inline void finish_frame(const std::array<std::uint64_t, kPointCodes>& counts, BinAccumulator& accumulator,
                         const AngleBins& bins, const PffParams& params, double stamp, FrameStats& stats,
                         LaserScan& scan) {
  stats.dropped_invalid = counts[std::size_t(PointCode::kInvalid)];
  stats.dropped_range = counts[std::size_t(PointCode::kRange)];
  stats.dropped_fov = counts[std::size_t(PointCode::kFov)];
  stats.floor_points = counts[std::size_t(PointCode::kFloor)] + counts[std::size_t(PointCode::kFloorOnly)];
  stats.obstacle_points = counts[std::size_t(PointCode::kObstacle)];
  stats.hole_points = counts[std::size_t(PointCode::kHole)];
  // The stages count what they keep and what fails before the band test;
  // the rest failed it.
  stats.dropped_height = stats.input_points - stats.dropped_invalid - stats.dropped_range - stats.dropped_fov -
                         stats.floor_points - stats.obstacle_points - stats.hole_points;
  if (params.detect_holes) {
    const BinAccumulator::WallCounts walls = accumulator.place_walls(params);
    stats.hole_points_on_slope = accumulator.hole_points_on_slope();
    stats.hole_points_in_blind_zone = accumulator.hole_points_in_blind_zone();
    stats.hole_bins = walls.hole_bins;
    stats.wall_bins = walls.walls;
    stats.walls_at_floor_border = walls.at_border;
    stats.walls_without_floor = walls.without_floor;
    stats.shallow_holes_ignored = walls.shallow_ignored;
  }
  stats.filled_bins = write_laser_scan(bins, accumulator, params, stamp, scan);
}

/// The paper's ScanVector: ceil(360 / R) ranges indexed from 0 deg
/// counter-clockwise (index = angle / R, so 270 deg is index 270 / R), 0
/// where nothing was seen. Beam i of `scan` goes to the index nearest its
/// angle; when theta/2 is a multiple of R (every configuration of the
/// paper) that is a one-to-one re-indexing, otherwise two beams may share an
/// index and the nearer range is kept.
/// \throw travkit::Error unless resolution_deg gives between 1 and AngleBins::kMaxBins indices.
[[nodiscard]] inline std::vector<float> to_scan_vector(const LaserScan& scan, float resolution_deg) {
  if (!(resolution_deg > 0.0f && resolution_deg <= 360.0f) || 360.0 / double(resolution_deg) > AngleBins::kMaxBins) {
    detail::throw_error("to_scan_vector: resolution_deg = ", resolution_deg, " must be in [", 360.0 / AngleBins::kMaxBins,
                        ", 360]");
  }
  const double increment = deg_to_rad(double(resolution_deg));
  const auto count = static_cast<std::size_t>(std::ceil(360.0 / double(resolution_deg) - 1e-4));
  std::vector<float> vector(count, 0.0f);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!scan.is_hit(r)) continue;
    const double angle = wrap_to_two_pi(double(scan.angle_min) + double(i) * double(scan.angle_increment));
    std::size_t j = static_cast<std::size_t>(std::llround(angle / increment));
    if (j >= count) j -= count;
    if (vector[j] == 0.0f || r < vector[j]) vector[j] = r;
  }
  return vector;
}

}  // namespace travkit::pff
