#pragma once
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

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
  void reset(std::uint32_t bins, std::size_t floor_capacity) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    nearest_d2_.assign(bins, kInf);
    winner_.assign(bins, kNoPoint);
    hole_votes_.assign(bins, 0);
    hole_crossing_d2_.assign(bins, kInf);
    border_d2_.assign(bins, -1.0f);
    floor_count_ = 0;
    if (floor_.size() < floor_capacity) floor_.resize(floor_capacity);
  }

  void add_obstacle(std::uint32_t bin, float d2, std::uint32_t index) noexcept {
    if (d2 < nearest_d2_[bin]) {
      nearest_d2_[bin] = d2;
      winner_[bin] = index;
    }
  }

  /// `crossing_d2`: squared distance at which the ray to this point crosses the floor plane.
  void add_hole(std::uint32_t bin, float crossing_d2) noexcept {
    ++hole_votes_[bin];
    hole_crossing_d2_[bin] = std::min(hole_crossing_d2_[bin], crossing_d2);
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
  }

  /// Closes every bin with at least min_hole_points hole points with a
  /// virtual wall, at the floor border when floor was seen before the hole,
  /// else as params.wall_policy says; the wall wins the bin when it is
  /// nearer than the bin's nearest obstacle. Returns {hole bins, wall bins}.
  ///
  /// "Before the hole" means nearer than the smallest floor crossing of the
  /// rays to the bin's hole points: a ray that reaches a point below the
  /// floor met no floor on its way, so there is none where it passes z = 0,
  /// and the edge is nearer than that. This keeps floor-level points beyond
  /// the hole (the far side of a stairwell, the top of its far wall) from
  /// being taken for the border, which comparing with the hole point itself
  /// would allow.
  std::pair<std::uint32_t, std::uint32_t> place_walls(const PffParams& params) {
    const auto bins = static_cast<std::uint32_t>(nearest_d2_.size());
    std::uint32_t hole_bins = 0;
    for (std::uint32_t b = 0; b < bins; ++b) hole_bins += hole_votes_[b] >= params.min_hole_points ? 1u : 0u;
    if (hole_bins == 0) return {0, 0};

    for (std::size_t k = 0; k < floor_count_; ++k) {
      const FloorPoint& f = floor_[k];
      if (hole_votes_[f.bin] >= params.min_hole_points && f.d2 < hole_crossing_d2_[f.bin] &&
          f.d2 > border_d2_[f.bin]) {
        border_d2_[f.bin] = f.d2;
      }
    }
    const float fixed_d2 = params.fixed_wall_distance_m * params.fixed_wall_distance_m;
    const float min_d2 = params.range_min_m * params.range_min_m;
    std::uint32_t walls = 0;
    for (std::uint32_t b = 0; b < bins; ++b) {
      if (hole_votes_[b] < params.min_hole_points) continue;
      float wall_d2 = border_d2_[b];
      if (wall_d2 < 0.0f) {
        wall_d2 = params.wall_policy == StairWallPolicy::kFixedDistance ? fixed_d2 : hole_crossing_d2_[b];
      }
      // A wall nearer than range_min would read as "too close" (REP-117) and be ignored by mappers.
      wall_d2 = std::max(wall_d2, min_d2);
      if (wall_d2 < nearest_d2_[b]) {
        nearest_d2_[b] = wall_d2;
        winner_[b] = kVirtualWall;
        ++walls;
      }
    }
    return {hole_bins, walls};
  }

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
  std::vector<float> hole_crossing_d2_;
  std::vector<float> border_d2_;
  std::vector<FloorPoint> floor_;  ///< sized to the largest frame seen; the first floor_count_ are this frame's
  std::size_t floor_count_ = 0;
};

}  // namespace travkit::pff
