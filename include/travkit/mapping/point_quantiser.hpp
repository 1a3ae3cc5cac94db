#pragma once
// Paper 004's "int" trick: coordinates scaled by 1000 and cut to integers,
// i.e. a 1 mm grid, with the points that land in one grid cell merged.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/error.hpp"

namespace travkit::mapping {

/// Quantises points to an integer grid of 1 / scale metres and keeps one
/// point per occupied grid cell, in first-seen order.
///
/// Paper 004 scaled metres by 1000 and applied Processing's int(), which
/// truncates toward zero; that maps the open interval (-1 mm, 1 mm) to 0, a
/// cell twice as wide as the others. Here each coordinate goes to
/// floor(v * scale) so every cell is equally wide (`Rounding::kFloor`,
/// default); `Rounding::kTruncate` reproduces the paper exactly.
///
/// Duplicates are merged with an open-addressing hash set of packed 64-bit
/// keys (21 bits per axis), so a cloud of n points costs O(n) expected time,
/// not the O(n log n) of sort-and-unique. Coordinates must satisfy
/// |v * scale| < 2^20 (1048 m at 1 mm); points outside, and NaN/inf points,
/// are dropped and counted. After the first cloud of a given size nothing is
/// allocated.
class PointQuantiser {
 public:
  enum class Rounding { kFloor, kTruncate };

  /// \param scale grid cells per metre (1000 = the paper's 1 mm), finite and in [1, 1e6].
  /// \throw travkit::Error naming scale when out of range.
  explicit PointQuantiser(double scale = 1000.0, Rounding rounding = Rounding::kFloor)
      : scale_(scale), rounding_(rounding) {
    if (!(std::isfinite(scale) && scale >= 1.0 && scale <= 1e6)) {
      travkit::detail::throw_error("PointQuantiser: scale = ", scale, " cells per metre must be in [1, 1e6]");
    }
  }

  [[nodiscard]] double scale() const noexcept { return scale_; }

  /// Quantises `cloud` (any travkit cloud type); cells() holds the result.
  template <class Cloud>
  void quantise(const Cloud& cloud) {
    const std::size_t n = cloud_traits<Cloud>::size(cloud);
    prepare(n);
    for_each_point(cloud, [&](std::size_t, float x, float y, float z) { add(x, y, z); });
  }

  /// Integer cells, one per distinct input cell, in first-seen order.
  [[nodiscard]] const std::vector<Eigen::Vector3i>& cells() const noexcept { return cells_; }
  /// Points of the last cloud that fell into an already-occupied cell.
  [[nodiscard]] std::size_t duplicates() const noexcept { return duplicates_; }
  /// Points of the last cloud that were NaN/inf or beyond the key range.
  [[nodiscard]] std::size_t rejected() const noexcept { return rejected_; }

  /// Cell k as metres, at the cell's lower corner (the paper's integer
  /// value divided by the scale).
  [[nodiscard]] Eigen::Vector3f position(std::size_t k) const noexcept {
    return (cells_[k].cast<double>() / scale_).cast<float>();
  }

  /// All cells as metres (allocates; for pictures and tests).
  [[nodiscard]] std::vector<Eigen::Vector3f> positions() const {
    std::vector<Eigen::Vector3f> out;
    out.reserve(cells_.size());
    for (std::size_t k = 0; k < cells_.size(); ++k) out.push_back(position(k));
    return out;
  }

 private:
  static constexpr std::int64_t kBias = std::int64_t(1) << 20;
  static constexpr std::uint64_t kEmpty = 0;  // never a key: coordinates stay above -kBias

  void prepare(std::size_t n) {
    // Load factor <= 0.5 keeps probe sequences short.
    std::size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    if (table_.size() != capacity) {
      table_.assign(capacity, kEmpty);
    } else {
      std::fill(table_.begin(), table_.end(), kEmpty);
    }
    cells_.clear();
    if (cells_.capacity() < n) cells_.reserve(n);
    duplicates_ = 0;
    rejected_ = 0;
  }

  [[nodiscard]] bool to_int(float v, std::int64_t& out) const noexcept {
    const double scaled = double(v) * scale_;
    // NaN fails both comparisons.
    if (!(scaled > -double(kBias) && scaled < double(kBias))) return false;
    out = static_cast<std::int64_t>(rounding_ == Rounding::kFloor ? std::floor(scaled) : std::trunc(scaled));
    return out > -kBias && out < kBias;
  }

  void add(float x, float y, float z) noexcept {
    std::int64_t ix = 0, iy = 0, iz = 0;
    if (!to_int(x, ix) || !to_int(y, iy) || !to_int(z, iz)) {
      ++rejected_;
      return;
    }
    const std::uint64_t key = (std::uint64_t(ix + kBias) << 42) | (std::uint64_t(iy + kBias) << 21) |
                              std::uint64_t(iz + kBias);
    const std::size_t mask = table_.size() - 1;
    // Fibonacci hashing spreads keys that differ only in low bits (neighbours).
    std::size_t slot = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
    while (true) {
      const std::uint64_t stored = table_[slot];
      if (stored == key) {
        ++duplicates_;
        return;
      }
      if (stored == kEmpty) break;
      slot = (slot + 1) & mask;
    }
    table_[slot] = key;
    cells_.emplace_back(static_cast<int>(ix), static_cast<int>(iy), static_cast<int>(iz));
  }

  double scale_;
  Rounding rounding_;
  std::vector<std::uint64_t> table_;
  std::vector<Eigen::Vector3i> cells_;
  std::size_t duplicates_ = 0;
  std::size_t rejected_ = 0;
};

}  // namespace travkit::mapping
