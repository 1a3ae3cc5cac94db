#pragma once
// KLD-sampling (Fox 2003; Probabilistic Robotics Table 8.4): how many
// particles keep the Kullback-Leibler divergence between the sampled and
// the true posterior below err with probability 1 - delta, given the number
// of histogram bins k the particles occupy.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::localization {

/// The KLD bound (Wilson-Hilferty approximation of the chi-square quantile):
/// n = (k - 1) / (2 err) (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3,
/// z the upper 1 - delta quantile of the standard normal. 0 for k <= 1.
/// Preconditions: err > 0.
[[nodiscard]] inline double kld_particle_bound(std::size_t k, double err, double z) noexcept {
  if (k <= 1) return 0.0;
  const double km1 = double(k - 1);
  const double a = 2.0 / (9.0 * km1);
  const double b = 1.0 - a + std::sqrt(a) * z;
  return km1 / (2.0 * err) * b * b * b;
}

/// Counts the distinct (x, y, yaw) bins of a set of poses with a fixed
/// open-addressing table sized once, so counting allocates nothing.
class KldBins {
 public:
  /// Room for `max_poses` poses per count, bins of `xy_m` [m] and `yaw_rad`
  /// [rad]. Preconditions: both sizes > 0.
  KldBins(std::size_t max_poses, double xy_m, double yaw_rad) : inv_xy_(1.0 / xy_m), inv_yaw_(1.0 / yaw_rad) {
    std::size_t capacity = 16;
    while (capacity < 2 * max_poses) capacity *= 2;
    keys_.assign(capacity, 0);
    stamps_.assign(capacity, 0);
    mask_ = capacity - 1;
  }

  /// Starts a new count.
  void clear() noexcept {
    count_ = 0;
    if (++stamp_ == 0) {  // wrapped after 2^32 counts: forget the old stamps
      std::fill(stamps_.begin(), stamps_.end(), 0u);
      stamp_ = 1;
    }
  }

  /// Adds the bin of `pose`; returns true when the bin is new. Precondition:
  /// fewer than half the capacity of distinct bins since clear().
  bool add(const Pose2& pose) noexcept {
    // Clamped before the cast, so a pose far off any map (or NaN, sent to
    // the lowest cell) still lands in a bin instead of overflowing int64.
    const auto cell = [](double v) {
      const double f = std::floor(v);
      const double clamped = f >= 4.0e18 ? 4.0e18 : f >= -4.0e18 ? f : -4.0e18;
      return std::uint64_t(std::int64_t(clamped) & 0x1FFFFF);
    };
    const std::uint64_t key =
        (cell(pose.x * inv_xy_) << 42) | (cell(pose.y * inv_xy_) << 21) | cell(wrap_to_two_pi(pose.yaw) * inv_yaw_);
    std::size_t slot = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
    while (stamps_[slot] == stamp_) {
      if (keys_[slot] == key) return false;
      slot = (slot + 1) & mask_;
    }
    stamps_[slot] = stamp_;
    keys_[slot] = key;
    ++count_;
    return true;
  }

  /// Distinct bins added since clear().
  [[nodiscard]] std::size_t count() const noexcept { return count_; }

 private:
  double inv_xy_;
  double inv_yaw_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> stamps_;
  std::size_t mask_ = 0;
  std::uint32_t stamp_ = 1;  // slots stamped 0 are empty
  std::size_t count_ = 0;
};

}  // namespace travkit::localization
