#pragma once
#include <algorithm>
#include <cassert>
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
/// horizontal and kept squared until the end, so the per-point work is a
/// compare and a store. The buffers are sized once per bin count and reused.
class BinAccumulator {
 public:
  static constexpr std::uint32_t kNoPoint = 0xFFFFFFFFu;      ///< winner of an empty bin
  static constexpr std::uint32_t kVirtualWall = 0xFFFFFFFEu;  ///< winner of a bin closed by a wall

  /// Starts a frame; allocates only when the bin count grows or when
  /// `floor_capacity` (the frame's point count) exceeds every earlier frame's.
  void reset(std::uint32_t bins, std::size_t floor_capacity, const PffParams& params) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    nearest_d2_.assign(bins, kInf);
    winner_.assign(bins, kNoPoint);
    hole_votes_.assign(bins, 0);
    deep_votes_.assign(bins, 0);
    reasons_.assign(bins, WallReason::kNone);
    hole_depth_m_ = params.hole_depth_m;
    blind_depth_m_ = params.blind_hole_depth_m;
    slope_ = static_cast<float>(std::tan(deg_to_rad(double(params.ground_slope_deg))));
    skip_blind_zone_ = params.skip_blind_zone_rays;
    on_slope_ = 0;
    blind_zone_ = 0;
    hole_crossing_d2_.assign(bins, kInf);
    border_d2_.assign(bins, -1.0f);
    floor_count_ = 0;
    nearest_floor_d2_ = kInf;
    hole_count_ = 0;
    hole_limit_ = floor_capacity;
    if (floor_.size() < floor_capacity) floor_.resize(floor_capacity);
    if (hole_.size() < floor_capacity) hole_.resize(floor_capacity);
  }

  /// One kept point of stage 1 in its bin: `code` is kObstacle, kFloor or
  /// kHole, `z` its height [m], `index` its place in the input and
  /// `sensor_z` the sensor's height over the scan origin [m].
  void add(PointCode code, std::uint32_t bin, float d2, float z, std::uint32_t index, float sensor_z) noexcept {
    if (code == PointCode::kObstacle) {
      add_obstacle(bin, d2, index);
    } else if (code == PointCode::kFloor) {
      add_floor(bin, d2);
    } else {
      add_hole(bin, d2, z, floor_crossing_d2(sensor_z, z, d2));
    }
  }

  void add_obstacle(std::uint32_t bin, float d2, std::uint32_t index) noexcept {
    if (d2 < nearest_d2_[bin]) {
      nearest_d2_[bin] = d2;
      winner_[bin] = index;
    }
  }

  /// A point below the floor band, at height `z` (< -hole_depth_m) and
  /// squared horizontal distance `d2`; `crossing_d2`: squared distance at
  /// which the ray to it crosses the floor plane. Kept until the frame ends,
  /// like floor points: whether it is a hole depends on where the floor
  /// before it ended (place_walls). Room comes from reset(): with none
  /// (holes off) the point is not kept.
  void add_hole(std::uint32_t bin, float d2, float z, float crossing_d2) noexcept {
    if (hole_count_ >= hole_limit_) return;
    HolePoint& h = hole_[hole_count_++];
    h.bin = bin;
    h.d2 = d2;
    h.z = z;
    h.crossing_d2 = crossing_d2;
  }

  /// Floor points are kept until the frame ends: the floor border of a bin
  /// is the farthest floor point nearer than where the rays to that bin's
  /// hole points cross the floor plane, which is only known once every
  /// point has been seen. Capacity comes from
  /// reset(), so this never allocates within a frame.
  void add_floor(std::uint32_t bin, float d2) noexcept {
    assert(floor_count_ < floor_.size() && "reset() must reserve room for every point");
    if (floor_count_ == floor_.size()) return;
    // Field by field into the buffer: building the pair first and copying it
    // makes the CPU reload two 4-byte stores as one 8-byte word, a
    // store-forwarding stall that once cost a fifth of the whole frame.
    FloorPoint& f = floor_[floor_count_++];
    f.bin = bin;
    f.d2 = d2;
    nearest_floor_d2_ = std::min(nearest_floor_d2_, d2);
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
      const HolePoint& h = hole_[k];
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
    //    height). Such points do not vote.
    // No floor seen anywhere: nothing to judge by.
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

  /// The farthest floor return nearer than hole_crossing_d2_, per bin with
  /// at least `min_votes` hole votes.
  void find_borders(std::uint32_t min_votes) noexcept {
    for (std::size_t k = 0; k < floor_count_; ++k) {
      const FloorPoint& f = floor_[k];
      if (hole_votes_[f.bin] >= min_votes && f.d2 < hole_crossing_d2_[f.bin] && f.d2 > border_d2_[f.bin]) {
        border_d2_[f.bin] = f.d2;
      }
    }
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
  struct FloorPoint {
    std::uint32_t bin;
    float d2;
  };
  std::vector<float> nearest_d2_;
  std::vector<std::uint32_t> winner_;
  std::vector<std::uint32_t> hole_votes_;
  std::vector<std::uint32_t> deep_votes_;  ///< hole votes deeper than blind_hole_depth_m
  std::vector<WallReason> reasons_;
  float hole_depth_m_ = 0.08f;
  float blind_depth_m_ = 0.2f;
  float slope_ = 0.0f;  ///< tan(ground_slope_deg)
  std::uint64_t blind_zone_ = 0;
  bool skip_blind_zone_ = true;
  std::uint64_t on_slope_ = 0;
  std::vector<float> hole_crossing_d2_;
  std::vector<float> border_d2_;
  struct HolePoint {
    std::uint32_t bin;
    float d2;
    float z;
    float crossing_d2;
  };
  std::vector<FloorPoint> floor_;
  std::vector<HolePoint> hole_;  ///< like floor_: the first hole_count_ are this frame's
  std::size_t hole_count_ = 0;
  std::size_t hole_limit_ = 0;  ///< this frame's room: 0 with holes off
  std::size_t floor_count_ = 0;
  float nearest_floor_d2_ = std::numeric_limits<float>::infinity();  ///< of this frame's floor points
};

}  // namespace travkit::pff
