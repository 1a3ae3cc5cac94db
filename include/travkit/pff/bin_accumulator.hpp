#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"

namespace travkit::pff {

/// Squared horizontal distance from the sensor's footprint to where the ray
/// from the sensor (at height sensor_z above the scan origin) to a hole
/// point at height z and squared horizontal distance planar_d2 crosses the
/// floor plane z = 0: the farthest the floor edge can be, since the ray met
/// no floor before going under it.
[[nodiscard]] inline float floor_crossing_d2(float sensor_z, float z, float planar_d2) noexcept {
  if (!(sensor_z > 0.0f)) return planar_d2;
  const float t = sensor_z / (sensor_z - z);
  return t * t * planar_d2;
}

/// Stage 2 of PFF: the nearest obstacle per angle bin (Fig. 5) and the
/// virtual walls of bins that look into a hole (Fig. 4). Distances are
/// horizontal and kept squared until the end, so an obstacle costs a
/// compare. Floor and hole points are kept to the end of the frame, since
/// where a bin's floor ends depends on every point; floor points are
/// chained per bin, so the end of the frame reads only the bins with holes.
/// The buffers are sized once and reused: no allocation within a frame.
class BinAccumulator {
 public:
  static constexpr std::uint32_t kNoPoint = 0xFFFFFFFFu;      ///< winner of an empty bin
  static constexpr std::uint32_t kVirtualWall = 0xFFFFFFFEu;  ///< winner of a bin closed by a wall

  /// Starts a frame; allocates only when the bin count grows or when
  /// `capacity` (the frame's point count, 0 with holes off) exceeds every
  /// earlier frame's. `sensor_z`: the sensor's height over the scan origin [m].
  void reset(std::uint32_t bins, std::size_t capacity, const PffParams& params, float sensor_z) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    nearest_d2_.assign(bins, kInf);
    winner_.assign(bins, kNoPoint);
    hole_votes_.assign(bins, 0);
    deep_votes_.assign(bins, 0);
    reasons_.assign(bins, WallReason::kNone);
    hole_crossing_d2_.assign(bins, kInf);
    border_d2_.assign(bins, -1.0f);
    floor_head_.assign(bins, kNoPoint);
    sensor_z_ = sensor_z;
    hole_depth_m_ = params.hole_depth_m;
    blind_depth_m_ = params.blind_hole_depth_m;
    slope_ = static_cast<float>(std::tan(deg_to_rad(double(params.ground_slope_deg))));
    skip_blind_zone_ = params.skip_blind_zone_rays;
    on_slope_ = blind_zone_ = 0;
    floor_count_ = hole_count_ = 0;
    nearest_floor_d2_ = kInf;
    capacity_ = capacity;
    if (floor_d2_.size() < capacity) {
      floor_d2_.resize(capacity);
      floor_next_.resize(capacity);
      hole_.resize(capacity);
    }
  }

  /// The kept points of one block: point `slot[j]` of the block (input
  /// index first + slot[j]) lies in bin `bin[j]` (< 0: outside the field of
  /// view, skipped), with its kind (PointCode::kObstacle, kFloor, kHole),
  /// squared distance and height in `kind`, `d2`, `z`, indexed by slot.
  /// One loop over raw pointers, so the compiler keeps them in registers.
  void add_kept(std::size_t count, const std::int32_t* slot, const std::int32_t* bin, const std::int32_t* kind,
                const float* d2, const float* z, std::uint32_t first) noexcept {
    // Everything the loop updates in locals: a member written through
    // `this` would be reloaded after every store the compiler cannot prove
    // unrelated.
    float* nearest = nearest_d2_.data();
    std::uint32_t* winner = winner_.data();
    float* floor_d2 = floor_d2_.data();
    std::uint32_t* floor_next = floor_next_.data();
    std::uint32_t* floor_head = floor_head_.data();
    HolePoint* holes = hole_.data();
    std::size_t floors = floor_count_, hole_count = hole_count_;
    float nearest_floor = nearest_floor_d2_;
    const std::size_t capacity = capacity_;
    for (std::size_t j = 0; j < count; ++j) {
      if (bin[j] < 0) continue;
      const auto b = static_cast<std::uint32_t>(bin[j]);
      const auto i = static_cast<std::size_t>(slot[j]);
      const float d = d2[i];
      if (kind[i] == std::int32_t(PointCode::kObstacle)) {
        if (d < nearest[b]) {
          nearest[b] = d;
          winner[b] = first + static_cast<std::uint32_t>(i);
        }
      } else if (kind[i] == std::int32_t(PointCode::kFloor)) {
        if (floors >= capacity) continue;  // room comes from reset()
        floor_d2[floors] = d;
        floor_next[floors] = floor_head[b];
        floor_head[b] = static_cast<std::uint32_t>(floors++);
        nearest_floor = std::min(nearest_floor, d);
      } else {
        if (hole_count >= capacity) continue;
        holes[hole_count++] = HolePoint{b, d, z[i], 0.0f};
      }
    }
    floor_count_ = floors;
    hole_count_ = hole_count;
    nearest_floor_d2_ = nearest_floor;
  }

  /// What place_walls() did.
  struct WallCounts {
    std::uint32_t hole_bins = 0, walls = 0, at_border = 0, without_floor = 0, shallow_ignored = 0;
  };

  /// Closes every bin with at least min_hole_points hole points with a
  /// virtual wall at the floor border when floor was seen before the hole;
  /// without it, only a hole deeper than blind_hole_depth_m gets a wall, as
  /// params.wall_policy says. The wall wins the bin when it is nearer than
  /// the bin's nearest obstacle. wall_reasons() says what each bin got.
  ///
  /// "Before the hole" means nearer than the smallest floor crossing of the
  /// rays to the bin's hole points: a ray that reaches a point below the
  /// floor met no floor on its way, so there is none where it passes z = 0,
  /// and the edge is nearer than that. This keeps floor-level points beyond
  /// the hole (the far side of a stairwell, the top of its far wall) from
  /// being taken for the border, which comparing with the hole point itself
  /// would allow.
  WallCounts place_walls(const PffParams& params) {
    const auto bins = static_cast<std::uint32_t>(nearest_d2_.size());
    WallCounts counts;
    if (hole_count_ == 0) return counts;

    // 1. Where the floor before each bin's holes ends, judged by every
    //    point below the band.
    for (std::size_t k = 0; k < hole_count_; ++k) {
      HolePoint& h = hole_[k];
      h.crossing_d2 = floor_crossing_d2(sensor_z_, h.z, h.d2);
      hole_crossing_d2_[h.bin] = std::min(hole_crossing_d2_[h.bin], h.crossing_d2);
    }
    find_borders(0);
    // 2. Which of them are holes: deeper than the band by more than ground
    //    falling away at ground_slope_deg from that border (from the
    //    sensor's footprint when no floor was seen) could be.
    //    A ray that crosses the floor plane nearer than any floor return of
    //    the frame crossed it where this sensor sees no floor at all (inside
    //    its minimum range, under its own mount): the missing floor is no
    //    evidence, and what it returned can be a reflection in a polished
    //    floor (a mirror keeps the horizontal distance and flips the
    //    height). Such points do not vote. No floor seen anywhere: nothing
    //    to judge by.
    const float nearest_floor_d2 = floor_count_ == 0 || !skip_blind_zone_ ? 0.0f : nearest_floor_d2_;
    std::fill(hole_crossing_d2_.begin(), hole_crossing_d2_.end(), std::numeric_limits<float>::infinity());
    for (std::size_t k = 0; k < hole_count_; ++k) {
      const HolePoint& h = hole_[k];
      if (h.crossing_d2 < nearest_floor_d2) {
        ++blind_zone_;
        continue;
      }
      const float border = border_d2_[h.bin] > 0.0f ? std::sqrt(border_d2_[h.bin]) : 0.0f;
      const float allowance = hole_depth_m_ + std::max(0.0f, std::sqrt(h.d2) - border) * slope_;
      if (-h.z <= allowance) {
        ++on_slope_;
        continue;
      }
      ++hole_votes_[h.bin];
      deep_votes_[h.bin] += -h.z > blind_depth_m_ ? 1u : 0u;
      hole_crossing_d2_[h.bin] = std::min(hole_crossing_d2_[h.bin], h.crossing_d2);
    }
    for (std::uint32_t b = 0; b < bins; ++b) counts.hole_bins += hole_votes_[b] >= params.min_hole_points ? 1u : 0u;
    if (counts.hole_bins == 0) return counts;
    // 3. The border again, before the holes that remain.
    std::fill(border_d2_.begin(), border_d2_.end(), -1.0f);
    find_borders(params.min_hole_points);

    const float fixed_d2 = params.fixed_wall_distance_m * params.fixed_wall_distance_m;
    const float min_d2 = params.range_min_m * params.range_min_m;
    for (std::uint32_t b = 0; b < bins; ++b) {
      if (hole_votes_[b] < params.min_hole_points) continue;
      float wall_d2 = border_d2_[b];
      WallReason reason = WallReason::kFloorBorder;
      if (wall_d2 < 0.0f) {
        if (deep_votes_[b] < params.min_hole_points) {
          reasons_[b] = WallReason::kShallowIgnored;
          ++counts.shallow_ignored;
          continue;
        }
        const bool fixed = params.wall_policy == StairWallPolicy::kFixedDistance;
        wall_d2 = fixed ? fixed_d2 : hole_crossing_d2_[b];
        reason = fixed ? WallReason::kNoFloorFixed : WallReason::kNoFloorCrossing;
      }
      // A wall nearer than range_min would read as "too close" (REP-117) and be ignored by mappers.
      wall_d2 = std::max(wall_d2, min_d2);
      if (wall_d2 < nearest_d2_[b]) {
        nearest_d2_[b] = wall_d2;
        winner_[b] = kVirtualWall;
        reasons_[b] = reason;
        ++counts.walls;
        counts.at_border += reason == WallReason::kFloorBorder ? 1u : 0u;
        counts.without_floor += reason == WallReason::kFloorBorder ? 0u : 1u;
      } else {
        reasons_[b] = WallReason::kObstacleNearer;
      }
    }
    return counts;
  }

  /// Hole points of this frame whose rays crossed the floor plane nearer
  /// than any floor return of the frame.
  [[nodiscard]] std::uint64_t hole_points_in_blind_zone() const noexcept { return blind_zone_; }
  /// Hole points of this frame within the ground slope allowance.
  [[nodiscard]] std::uint64_t hole_points_on_slope() const noexcept { return on_slope_; }
  /// Per bin, what the stair rule decided in the last place_walls().
  [[nodiscard]] const std::vector<WallReason>& wall_reasons() const noexcept { return reasons_; }

  [[nodiscard]] std::uint32_t size() const noexcept { return static_cast<std::uint32_t>(nearest_d2_.size()); }
  /// Squared horizontal distance of bin b's nearest point, +inf when empty [m^2].
  [[nodiscard]] float nearest_d2(std::uint32_t b) const noexcept { return nearest_d2_[b]; }
  /// Index of the input point that won bin b, kNoPoint or kVirtualWall.
  [[nodiscard]] const std::vector<std::uint32_t>& winners() const noexcept { return winner_; }
  [[nodiscard]] std::uint32_t hole_votes(std::uint32_t b) const noexcept { return hole_votes_[b]; }

 private:
  /// Per bin with a hole crossing and at least `min_votes` hole votes, the
  /// farthest floor return nearer than the crossing, walking that bin's
  /// chain of floor points only.
  void find_borders(std::uint32_t min_votes) noexcept {
    const auto bins = static_cast<std::uint32_t>(nearest_d2_.size());
    for (std::uint32_t b = 0; b < bins; ++b) {
      const float crossing = hole_crossing_d2_[b];
      if (hole_votes_[b] < min_votes || !(crossing < std::numeric_limits<float>::infinity())) continue;
      float border = border_d2_[b];
      for (std::uint32_t k = floor_head_[b]; k != kNoPoint; k = floor_next_[k]) {
        const float d = floor_d2_[k];
        if (d < crossing && d > border) border = d;
      }
      border_d2_[b] = border;
    }
  }

  struct HolePoint {
    std::uint32_t bin;
    float d2, z;
    float crossing_d2;  ///< set by place_walls
  };

  std::vector<float> nearest_d2_;
  std::vector<std::uint32_t> winner_;
  std::vector<std::uint32_t> hole_votes_;
  std::vector<std::uint32_t> deep_votes_;  ///< hole votes deeper than blind_hole_depth_m
  std::vector<WallReason> reasons_;
  std::vector<float> hole_crossing_d2_;
  std::vector<float> border_d2_;
  // This frame's floor points: the first floor_count_ entries, each chained
  // to the previous one of its bin (floor_head_ holds the last).
  std::vector<float> floor_d2_;
  std::vector<std::uint32_t> floor_next_;
  std::vector<std::uint32_t> floor_head_;
  std::vector<HolePoint> hole_;  ///< this frame's: the first hole_count_
  std::size_t floor_count_ = 0, hole_count_ = 0;
  std::size_t capacity_ = 0;  ///< this frame's room: 0 with holes off
  float nearest_floor_d2_ = std::numeric_limits<float>::infinity();
  float sensor_z_ = 0.0f;
  float hole_depth_m_ = 0.08f;
  float blind_depth_m_ = 0.2f;
  float slope_ = 0.0f;  ///< tan(ground_slope_deg)
  bool skip_blind_zone_ = true;
  std::uint64_t on_slope_ = 0, blind_zone_ = 0;
};

}  // namespace travkit::pff
