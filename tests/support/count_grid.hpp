#pragma once
// A user's grid type as the WritableGrid concept allows one: hit and miss
// counts per cell instead of log-odds, its own accessor types (origin by
// value, float resolution), no LogOddsParams constructor, and a log of
// every update insertion made, in order, so a test can replay them.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/pose.hpp"

namespace test_grids {

struct CellUpdate {
  int i = 0, j = 0;
  bool hit = false;
};

class CountGrid {
 public:
  CountGrid(int width, int height, float resolution_m, const travkit::Pose2& origin)
      : width_(width), height_(height), resolution_(resolution_m), origin_(origin),
        hits_(std::size_t(width) * std::size_t(height), 0), misses_(hits_.size(), 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  float resolution() const { return resolution_; }
  travkit::Pose2 origin() const { return origin_; }
  /// Hits over observations; NaN (unknown) for a cell never observed.
  float occupancy(int i, int j) const {
    const std::size_t k = index(i, j);
    const std::uint32_t n = hits_[k] + misses_[k];
    return n == 0 ? std::numeric_limits<float>::quiet_NaN() : float(hits_[k]) / float(n);
  }
  void update_hit(int i, int j) { record(i, j, true); }
  void update_miss(int i, int j) { record(i, j, false); }

  std::uint32_t hits(int i, int j) const { return hits_[index(i, j)]; }
  std::uint32_t misses(int i, int j) const { return misses_[index(i, j)]; }
  const std::vector<CellUpdate>& updates() const { return updates_; }
  /// Updates asked for outside the grid: insertion promises none.
  std::size_t outside_updates() const { return outside_; }

 private:
  std::size_t index(int i, int j) const { return std::size_t(j) * std::size_t(width_) + std::size_t(i); }
  void record(int i, int j, bool hit) {
    if (i < 0 || j < 0 || i >= width_ || j >= height_) {
      ++outside_;
      return;
    }
    ++(hit ? hits_ : misses_)[index(i, j)];
    updates_.push_back({i, j, hit});
  }

  int width_, height_;
  float resolution_;
  travkit::Pose2 origin_;
  std::vector<std::uint32_t> hits_, misses_;
  std::vector<CellUpdate> updates_;
  std::size_t outside_ = 0;
};

}  // namespace test_grids
