#pragma once
// Frontier detection, full and incremental: median filter, frontier cells,
// valid area, blob colouring. After a scan changed a bounded window of the
// map, update() redoes the per-cell work only around that window (as the
// wavefront-frontier-detector family seeds its search from the new scan)
// and gives exactly what a full detect() of the new map would.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/exploration/frontier_cells.hpp"
#include "travkit/exploration/frontier_regions.hpp"
#include "travkit/exploration/median_filter.hpp"
#include "travkit/exploration/valid_area.hpp"

namespace travkit::exploration {

struct FrontierParams {
  int median_size = 3;          ///< [cells] median window side, odd in [1, 15]; 1 turns the filter off
  RegionSizeParams region_size;  ///< regions below these limits are dropped

  /// \throw travkit::Error naming the field out of range.
  void validate() const {
    if (!(median_size >= 1 && median_size <= 15 && median_size % 2 == 1)) {
      travkit::detail::throw_error("FrontierParams.median_size = ", median_size, " must be odd and in [1, 15]");
    }
    region_size.validate();
  }
};

/// Keeps the filtered map, the frontier mask and the sorted frontier list
/// between calls, so an update costs O(window + frontier cells) and
/// allocates only when the map or the frontier grows.
///
/// Why the result is the same: a filtered cell depends on the raw map
/// within median radius r, and a frontier cell on the filtered map within 1,
/// so after raw changes inside W only filtered cells in W.grown(r) and
/// frontier cells in W.grown(r + 1) can change. Those are recomputed, the
/// list entries in that window replaced, and the regions coloured again
/// from the whole (sorted) list, which fixes merges and splits of regions
/// that reach outside the window.
class FrontierDetector {
 public:
  /// \throw travkit::Error when params are invalid.
  explicit FrontierDetector(const FrontierParams& params = {})
      : params_((params.validate(), params)), median_(params.median_size) {}

  /// Frontiers outside `area` are ignored from the next call on; nullopt
  /// means the whole grid. Forces the next update() to be a full detection.
  void set_valid_area(std::optional<ValidArea> area) {
    area_ = std::move(area);
    ready_ = false;
  }
  [[nodiscard]] const std::optional<ValidArea>& valid_area() const noexcept { return area_; }

  /// Full detection on `raw` (an empty grid gives no frontier).
  const FrontierSet& detect(const ClassifiedGrid& raw) {
    result_.clear();
    list_.clear();
    ready_ = false;
    if (raw.empty()) return result_;
    median_.apply(raw, filtered_);
    mask_.assign(raw.size(), 0);
    const CellWindow all = CellWindow::whole(raw.width(), raw.height());
    mark_frontier_cells(filtered_, all, mask_.data(), row_buffer_);
    outside_ = 0;
    collect(all, list_);
    finish();
    ready_ = true;
    return result_;
  }

  /// `raw` is the previous map changed only inside `changed`. Falls back to
  /// detect() before the first detection, after set_valid_area, or when the
  /// geometry changed.
  const FrontierSet& update(const ClassifiedGrid& raw, const CellWindow& changed) {
    if (!ready_ || raw.empty() || !filtered_.same_geometry(raw)) return detect(raw);
    // Nothing changed. Checked before growing: grown() of an empty window is not empty.
    if (changed.empty()) return result_;
    const int w = raw.width(), h = raw.height();
    const CellWindow filtered_window = changed.grown(median_.radius()).clipped(w, h);
    if (filtered_window.empty()) return result_;
    const CellWindow frontier_window = filtered_window.grown(1).clipped(w, h);
    median_.apply(raw, filtered_window, filtered_);
    // Old entries in the window leave the list (and the outside count).
    std::size_t kept = 0;
    for (const std::uint32_t c : list_) {
      const Eigen::Vector2i cell = raw.cell_of(c);
      if (!frontier_window.contains(cell.x(), cell.y())) list_[kept++] = c;
    }
    list_.resize(kept);
    outside_ -= std::min(outside_, count_outside(frontier_window));
    mark_frontier_cells(filtered_, frontier_window, mask_.data(), row_buffer_);
    fresh_.clear();
    collect(frontier_window, fresh_);
    // Both runs are sorted: one merge keeps the list in row-major order.
    const std::size_t middle = list_.size();
    list_.insert(list_.end(), fresh_.begin(), fresh_.end());
    std::inplace_merge(list_.begin(), list_.begin() + std::ptrdiff_t(middle), list_.end());
    finish();
    return result_;
  }

  [[nodiscard]] const FrontierSet& frontiers() const noexcept { return result_; }
  /// The median-filtered map the frontiers were found in.
  [[nodiscard]] const ClassifiedGrid& filtered() const noexcept { return filtered_; }
  [[nodiscard]] const FrontierParams& params() const noexcept { return params_; }

 private:
  /// Appends the marked cells of `window` inside the valid area; marked
  /// cells outside it are cleared in the mask (mask 3 remembers them, so
  /// the outside count can be updated per window) and counted.
  void collect(const CellWindow& window, std::vector<std::uint32_t>& out) {
    const std::size_t start = out.size();
    append_marked_cells(mask_.data(), filtered_.width(), filtered_.height(), window, out);
    if (!area_) return;
    std::size_t kept = start;
    for (std::size_t k = start; k < out.size(); ++k) {
      const Eigen::Vector2i cell = filtered_.cell_of(out[k]);
      if (area_->contains(filtered_.cell_center(cell.x(), cell.y()))) {
        out[kept++] = out[k];
      } else {
        mask_[out[k]] = kOutside;
        ++outside_;
      }
    }
    out.resize(kept);
  }

  /// Frontier cells outside the area that the window held before it is recomputed.
  [[nodiscard]] std::size_t count_outside(const CellWindow& window) const {
    if (!area_) return 0;
    std::size_t n = 0;
    for (int j = window.j_begin; j < window.j_end; ++j) {
      const std::uint8_t* row = mask_.data() + filtered_.index(window.i_begin, j);
      for (int i = 0; i < window.i_end - window.i_begin; ++i) n += row[i] == kOutside ? 1 : 0;
    }
    return n;
  }

  void finish() {
    colour_regions(filtered_, list_, mask_.data(), params_.region_size, result_);
    result_.outside_area_cells = outside_;
  }

  static constexpr std::uint8_t kOutside = 3;

  FrontierParams params_;
  MedianFilter median_;
  std::optional<ValidArea> area_;
  ClassifiedGrid filtered_;
  std::vector<std::uint8_t> mask_;  // 1 frontier inside the area, 3 frontier outside, 0 not a frontier
  std::vector<std::uint8_t> row_buffer_;
  std::vector<std::uint32_t> list_;   // frontier cells inside the area, ascending
  std::vector<std::uint32_t> fresh_;  // those found by the last update's window
  std::size_t outside_ = 0;
  FrontierSet result_;
  bool ready_ = false;
};

}  // namespace travkit::exploration
