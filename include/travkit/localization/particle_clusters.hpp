#pragma once
// The modes of a particle set: particles binned in (x, y, yaw), bins that
// touch (the 26 neighbours, yaw wrapping around) joined into clusters, and
// the weight, mean and covariance of the heaviest one. A pose estimate
// taken from that cluster stays on one hypothesis when the set splits,
// where the weighted mean of all particles sits between the modes (or is
// dragged by a few percent of random particles spread over a large map).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::localization {

/// The heaviest cluster of a particle set.
struct ParticleCluster {
  double weight = 0.0;  ///< its share of the set's weight, in [0, 1]
  Pose2 mean;           ///< weighted mean (circular mean of yaw)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< over (x [m], y [m], yaw [rad]), yaw differences wrapped
  std::size_t particles = 0;  ///< particles in it
};

/// Finds clusters with tables sized once for `max_particles`, so a call
/// allocates nothing.
class ParticleClusters {
 public:
  /// Bins of `xy_m` [m] and `yaw_rad` [rad]. Preconditions: both > 0.
  ParticleClusters(std::size_t max_particles, double xy_m, double yaw_rad)
      : inv_xy_(1.0 / xy_m), yaw_bins_(std::max(1, static_cast<int>(std::ceil(2.0 * kPi<double> / yaw_rad)))) {
    std::size_t capacity = 16;
    while (capacity < 2 * max_particles) capacity *= 2;
    slot_key_.assign(capacity, 0);
    slot_stamp_.assign(capacity, 0);
    slot_bin_.assign(capacity, 0);
    mask_ = capacity - 1;
    bin_key_.resize(max_particles);
    bin_sums_.resize(max_particles);
    cluster_sums_.resize(max_particles);
    root_.resize(max_particles);
    parent_.resize(max_particles);
    particle_bin_.resize(max_particles);
  }

  /// Clusters `particles` (anything with `.pose` and `.weight`; at most
  /// max_particles of them, weights summing to `total` > 0) and returns the
  /// heaviest cluster. Also sets cluster_count().
  template <class Particles>
  ParticleCluster heaviest(const Particles& particles, double total) {
    clear();
    // One pass binning the particles with their weighted sums, so the
    // cluster's mean needs no second look at them (and one cos, sin each).
    const std::size_t n = std::min(particles.size(), particle_bin_.size());
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = particles[i];
      const std::uint32_t b = bin_of(key(p.pose));
      particle_bin_[i] = b;
      Sums& sum = bin_sums_[b];
      sum.w += p.weight;
      sum.x += p.weight * p.pose.x;
      sum.y += p.weight * p.pose.y;
      sum.c += p.weight * std::cos(p.pose.yaw);
      sum.s += p.weight * std::sin(p.pose.yaw);
    }
    join_neighbours();
    // Each cluster's sums gathered at its root; the heaviest root wins.
    // Bin 0 is always a root: join() keeps the smaller index as the parent.
    for (std::uint32_t b = 0; b < bins_; ++b) cluster_sums_[b] = Sums{};
    for (std::uint32_t b = 0; b < bins_; ++b) {
      root_[b] = find(b);
      cluster_sums_[root_[b]] += bin_sums_[b];
    }
    std::uint32_t best = 0;
    clusters_ = 0;
    for (std::uint32_t b = 0; b < bins_; ++b) {
      if (root_[b] != b) continue;
      ++clusters_;
      if (cluster_sums_[b].w > cluster_sums_[best].w) best = b;
    }
    ParticleCluster cluster;
    const Sums& sum = cluster_sums_[best];
    if (!(bins_ > 0 && sum.w > 0.0)) return cluster;  // no weight in it (an empty set): weight 0 says so
    cluster.weight = sum.w / total;
    cluster.mean = {sum.x / sum.w, sum.y / sum.w, std::atan2(sum.s, sum.c)};
    for (std::size_t i = 0; i < n; ++i) {
      if (root_[particle_bin_[i]] != best) continue;
      const auto& p = particles[i];
      const Eigen::Vector3d d(p.pose.x - cluster.mean.x, p.pose.y - cluster.mean.y,
                              angle_difference(p.pose.yaw, cluster.mean.yaw));
      cluster.covariance.noalias() += (p.weight / sum.w) * (d * d.transpose());
      ++cluster.particles;
    }
    return cluster;
  }

  /// Clusters found by the last heaviest().
  [[nodiscard]] std::size_t cluster_count() const noexcept { return clusters_; }

 private:
  static constexpr int kCellBits = 21;
  static constexpr std::uint64_t kCellMask = (std::uint64_t(1) << kCellBits) - 1;

  void clear() noexcept {
    bins_ = 0;
    if (++stamp_ == 0) {
      std::fill(slot_stamp_.begin(), slot_stamp_.end(), 0u);
      stamp_ = 1;
    }
  }

  [[nodiscard]] std::uint64_t key(const Pose2& pose) const noexcept {
    // Clamped before the cast so a pose far off the map (or NaN) still gets a bin.
    const auto cell = [](double v) {
      const double f = std::floor(v);
      const double clamped = f >= 4.0e18 ? 4.0e18 : f >= -4.0e18 ? f : -4.0e18;
      return std::uint64_t(std::int64_t(clamped)) & kCellMask;
    };
    // Headings come wrapped to [-pi, pi) from the motion model; wrap_to_pi
    // returns those at once, where fmod would cost more than the rest.
    const double yaw_cell = std::floor((wrap_to_pi(pose.yaw) + kPi<double>) * double(yaw_bins_) / (2.0 * kPi<double>));
    const auto yaw = std::uint64_t(std::clamp(yaw_cell >= 0.0 ? int(std::min(yaw_cell, 1e9)) : 0, 0, yaw_bins_ - 1));
    return (cell(pose.x * inv_xy_) << (2 * kCellBits)) | (cell(pose.y * inv_xy_) << kCellBits) | yaw;
  }

  [[nodiscard]] std::size_t slot_of(std::uint64_t k) const noexcept {
    return std::size_t((k * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
  }

  /// The bin of key `k`, made when new.
  std::uint32_t bin_of(std::uint64_t k) noexcept {
    std::size_t slot = slot_of(k);
    while (slot_stamp_[slot] == stamp_) {
      if (slot_key_[slot] == k) return slot_bin_[slot];
      slot = (slot + 1) & mask_;
    }
    const std::uint32_t b = bins_++;
    slot_stamp_[slot] = stamp_;
    slot_key_[slot] = k;
    slot_bin_[slot] = b;
    bin_key_[b] = k;
    bin_sums_[b] = Sums{};
    parent_[b] = b;
    return b;
  }

  /// The bin of key `k`, or -1 when no particle fell in it.
  [[nodiscard]] std::int64_t find_bin(std::uint64_t k) const noexcept {
    std::size_t slot = slot_of(k);
    while (slot_stamp_[slot] == stamp_) {
      if (slot_key_[slot] == k) return slot_bin_[slot];
      slot = (slot + 1) & mask_;
    }
    return -1;
  }

  std::uint32_t find(std::uint32_t b) noexcept {
    while (parent_[b] != b) {
      parent_[b] = parent_[parent_[b]];  // path halving
      b = parent_[b];
    }
    return b;
  }

  void join(std::uint32_t a, std::uint32_t b) noexcept {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

  void join_neighbours() noexcept {
    for (std::uint32_t b = 0; b < bins_; ++b) {
      const std::uint64_t k = bin_key_[b];
      const std::uint64_t cx = k >> (2 * kCellBits), cy = (k >> kCellBits) & kCellMask, cyaw = k & kCellMask;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dyaw = -1; dyaw <= 1; ++dyaw) {
            if (dx == 0 && dy == 0 && dyaw == 0) continue;
            const std::uint64_t nx = (cx + std::uint64_t(std::int64_t(dx))) & kCellMask;
            const std::uint64_t ny = (cy + std::uint64_t(std::int64_t(dy))) & kCellMask;
            const std::uint64_t nyaw = std::uint64_t((int(cyaw) + dyaw + yaw_bins_) % yaw_bins_);
            const std::int64_t other = find_bin((nx << (2 * kCellBits)) | (ny << kCellBits) | nyaw);
            if (other >= 0) join(b, std::uint32_t(other));
          }
        }
      }
    }
  }

  double inv_xy_;
  int yaw_bins_;
  std::vector<std::uint64_t> slot_key_;
  std::vector<std::uint32_t> slot_stamp_;
  std::vector<std::uint32_t> slot_bin_;
  std::size_t mask_ = 0;
  std::uint32_t stamp_ = 0;
  std::uint32_t bins_ = 0;
  std::vector<std::uint64_t> bin_key_;
  /// Weighted sums of a bin's (or a cluster's) particles.
  struct Sums {
    double w = 0.0, x = 0.0, y = 0.0, c = 0.0, s = 0.0;
    Sums& operator+=(const Sums& o) noexcept {
      w += o.w;
      x += o.x;
      y += o.y;
      c += o.c;
      s += o.s;
      return *this;
    }
  };
  std::vector<Sums> bin_sums_;
  std::vector<Sums> cluster_sums_;
  std::vector<std::uint32_t> root_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> particle_bin_;
  std::size_t clusters_ = 0;
};

}  // namespace travkit::localization
