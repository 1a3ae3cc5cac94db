#pragma once
// Exact Euclidean distance transform in linear time (Felzenszwalb and
// Huttenlocher 2012, "Distance Transforms of Sampled Functions"): for every
// cell, the squared distance to the nearest feature cell, capped.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/grid.hpp"

namespace travkit::localization {

/// Squared distances [cells^2] between cell centres from every cell of a
/// width x height grid to its nearest feature cell, exact up to the cap:
/// min(d^2, cap^2), and cap^2 where no feature lies within the cap (or at
/// all). Two separable passes, O(width x height) whatever the cap: columns
/// by a forward and a backward sweep (row by row, so memory is read in
/// order), then rows by the lower envelope of parabolas. Buffers are kept
/// between calls; a call on a grid no larger than the last allocates nothing.
class DistanceTransform {
 public:
  /// Largest cap [cells]: cap^2 and every sum formed stay within 32 bits.
  static constexpr int kMaxCapCells = 32768;

  /// `is_feature(i, j)` tells whether cell (i, j) is a feature; cells are
  /// stored row-major, index j * width + i.
  /// \throw travkit::Error for a non-positive or too large size, or a cap
  ///        outside [1, kMaxCapCells].
  template <class IsFeature>
  void compute(int width, int height, int cap_cells, IsFeature&& is_feature) {
    using travkit::detail::throw_error;
    if (width <= 0 || height <= 0 || std::int64_t(width) * height > kMaxGridCells) {
      throw_error("DistanceTransform: size ", width, " x ", height, " must be positive and at most ",
                  kMaxGridCells, " cells");
    }
    if (cap_cells < 1 || cap_cells > kMaxCapCells) {
      throw_error("DistanceTransform: cap_cells = ", cap_cells, " must be in [1, ", kMaxCapCells, "]");
    }
    width_ = width;
    height_ = height;
    cap_ = cap_cells;
    const std::size_t w = std::size_t(width);
    squared_.resize(w * std::size_t(height));
    // Pass 1, columns: g = distance to the nearest feature in the column,
    // clamped at the cap. Clamping is exact after the final cap: a clamped
    // term can only win where the true distance is at least the cap.
    const auto cap = std::uint32_t(cap_cells);
    for (int j = 0; j < height; ++j) {
      std::uint32_t* row = &squared_[std::size_t(j) * w];
      const std::uint32_t* below = j > 0 ? row - w : nullptr;
      for (int i = 0; i < width; ++i) {
        row[i] = is_feature(i, j) ? 0u : below != nullptr ? std::min(below[i] + 1u, cap) : cap;
      }
    }
    for (int j = height - 2; j >= 0; --j) {
      std::uint32_t* row = &squared_[std::size_t(j) * w];
      const std::uint32_t* above = row + w;
      for (int i = 0; i < width; ++i) row[i] = std::min(row[i], above[i] + 1u);
    }
    // Pass 2, rows: d^2(i) = min_q (i - q)^2 + g(q)^2 by the lower envelope.
    f_.resize(w);
    v_.resize(w);
    z_.resize(w + 1);
    const std::uint32_t cap2 = cap * cap;
    for (int j = 0; j < height; ++j) {
      std::uint32_t* row = &squared_[std::size_t(j) * w];
      for (std::size_t i = 0; i < w; ++i) f_[i] = double(row[i]) * double(row[i]);
      lower_envelope(row, cap2);
    }
  }

  /// Feature cells are the occupied cells of any grid meeting the Grid
  /// concept of core/grid.hpp, by its own thresholds (travkit::grid_thresholds).
  /// \throw travkit::Error as compute above, or for a grid that fails check_grid.
  template <class Grid, class = std::enable_if_t<is_grid_v<Grid>>>
  void compute(const Grid& grid, int cap_cells) {
    check_grid(grid, "DistanceTransform");
    const GridThresholds thresholds = grid_thresholds(grid);
    compute(int(grid.width()), int(grid.height()), cap_cells, [&grid, &thresholds](int i, int j) {
      return cell_state(grid, i, j, thresholds) == CellState::kOccupied;
    });
  }

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] int cap_cells() const noexcept { return cap_; }
  /// min(d^2, cap^2) [cells^2] at (i, j); precondition: inside the grid.
  [[nodiscard]] std::uint32_t squared(int i, int j) const noexcept {
    return squared_[std::size_t(j) * std::size_t(width_) + std::size_t(i)];
  }
  /// Every cell's min(d^2, cap^2), row-major.
  [[nodiscard]] const std::vector<std::uint32_t>& squared_distances() const noexcept { return squared_; }

 private:
  // Felzenszwalb-Huttenlocher over one row: f_ holds g^2, out gets the capped d^2.
  void lower_envelope(std::uint32_t* out, std::uint32_t cap2) {
    const int n = width_;
    int k = 0;  // index of the rightmost parabola in the envelope
    v_[0] = 0;
    z_[0] = -1e300;
    z_[1] = 1e300;
    for (int q = 1; q < n; ++q) {
      const double fq = f_[std::size_t(q)] + double(q) * double(q);
      const auto intersection = [&](int p) {
        return (fq - (f_[std::size_t(p)] + double(p) * double(p))) / (2.0 * double(q - p));
      };
      double s = intersection(v_[std::size_t(k)]);
      while (s <= z_[std::size_t(k)]) {  // z_[0] = -inf-like: stops at k = 0
        --k;
        s = intersection(v_[std::size_t(k)]);
      }
      ++k;
      v_[std::size_t(k)] = q;
      z_[std::size_t(k)] = s;
      z_[std::size_t(k) + 1] = 1e300;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z_[std::size_t(k) + 1] < double(q)) ++k;
      const int p = v_[std::size_t(k)];
      const double d2 = double(q - p) * double(q - p) + f_[std::size_t(p)];
      out[q] = d2 >= double(cap2) ? cap2 : static_cast<std::uint32_t>(d2);
    }
  }

  int width_ = 0;
  int height_ = 0;
  int cap_ = 1;
  std::vector<std::uint32_t> squared_;
  std::vector<double> f_;
  std::vector<int> v_;
  std::vector<double> z_;
};

}  // namespace travkit::localization
