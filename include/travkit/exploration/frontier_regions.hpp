#pragma once
// Frontier regions: frontier cells gathered by 8-connected blob colouring,
// regions below a minimum size dropped (paper 003 Sec. 4.2.1), each with its
// size, centroid and a goal cell that is guaranteed to be a frontier cell.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/exploration/classified_grid.hpp"

namespace travkit::exploration {

/// Which regions are kept: both limits must hold.
struct RegionSizeParams {
  int min_region_cells = 3;          ///< [cells] smaller regions are noise, >= 1
  double min_region_length_m = 0.0;  ///< [m] cells * resolution must reach this, finite and >= 0

  /// \throw travkit::Error naming the field out of range.
  void validate() const {
    if (!(min_region_cells >= 1)) {
      travkit::detail::throw_error("RegionSizeParams.min_region_cells = ", min_region_cells, " must be >= 1");
    }
    if (!(std::isfinite(min_region_length_m) && min_region_length_m >= 0.0)) {
      travkit::detail::throw_error("RegionSizeParams.min_region_length_m = ", min_region_length_m,
                                   " m must be finite and >= 0");
    }
  }
};

/// One frontier region; its cells are FrontierSet::cells[first, first + cell_count).
struct FrontierRegion {
  std::size_t first = 0;             ///< position of the region's first cell in FrontierSet::cells
  std::size_t cell_count = 0;        ///< [cells]
  double length_m = 0.0;             ///< [m] cell_count * resolution, the region's size in metres
  Eigen::Vector2d centroid_m{0, 0};  ///< [m] world mean of the cell centres; may lie in an obstacle
  Eigen::Vector2i goal_cell{0, 0};   ///< the region's cell nearest the centroid: open, never an obstacle
  Eigen::Vector2d goal_m{0, 0};      ///< [m] world centre of goal_cell
};

/// The frontiers of one map. Regions are ordered by their smallest cell
/// index (row-major), and a region's cells in breadth-first order from that
/// cell, so two detections of the same map give identical sets.
struct FrontierSet {
  std::vector<std::uint32_t> cells;     ///< row-major cell indices, grouped by region
  std::vector<FrontierRegion> regions;  ///< kept regions only
  std::size_t frontier_cells = 0;       ///< frontier cells inside the valid area, before the size limit
  std::size_t dropped_regions = 0;      ///< regions below the size limits
  std::size_t outside_area_cells = 0;   ///< frontier cells ignored because they lie outside the valid area

  [[nodiscard]] bool empty() const noexcept { return regions.empty(); }
  /// Pointer to the first of `region.cell_count` cell indices.
  [[nodiscard]] const std::uint32_t* cells_of(const FrontierRegion& region) const noexcept {
    return cells.data() + region.first;
  }
  void clear() noexcept {
    cells.clear();
    regions.clear();
    frontier_cells = dropped_regions = outside_area_cells = 0;
  }
};

/// Blob colouring of the frontier cells listed in `sorted_cells` (ascending
/// row-major indices; `mask` holds 1 at exactly those cells of `grid`,
/// 0 elsewhere). Writes the regions into `out` (cells, regions,
/// frontier_cells, dropped_regions; outside_area_cells is the caller's).
/// `mask` is used as the visited marker and restored before returning.
/// Cost O(listed cells), never O(grid).
inline void colour_regions(const ClassifiedGrid& grid, const std::vector<std::uint32_t>& sorted_cells,
                           std::uint8_t* mask, const RegionSizeParams& params, FrontierSet& out) {
  params.validate();
  out.cells.clear();
  out.regions.clear();
  out.dropped_regions = 0;
  out.frontier_cells = sorted_cells.size();
  if (out.cells.capacity() < sorted_cells.size()) out.cells.reserve(sorted_cells.size());
  const int width = grid.width(), height = grid.height();
  constexpr std::uint8_t kVisited = 2;
  for (const std::uint32_t seed : sorted_cells) {
    if (mask[seed] != 1) continue;
    FrontierRegion region;
    region.first = out.cells.size();
    mask[seed] = kVisited;
    out.cells.push_back(seed);
    Eigen::Vector2d sum(0.0, 0.0);
    // Breadth-first over 8 neighbours, using out.cells itself as the queue.
    for (std::size_t head = region.first; head < out.cells.size(); ++head) {
      const std::uint32_t c = out.cells[head];
      const int i = static_cast<int>(c % std::uint32_t(width)), j = static_cast<int>(c / std::uint32_t(width));
      sum += Eigen::Vector2d(i + 0.5, j + 0.5);
      for (int dj = -1; dj <= 1; ++dj) {
        const int nj = j + dj;
        if (nj < 0 || nj >= height) continue;
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di;
          if (ni < 0 || ni >= width) continue;
          const std::size_t n = std::size_t(nj) * std::size_t(width) + std::size_t(ni);
          if (mask[n] != 1) continue;
          mask[n] = kVisited;
          out.cells.push_back(static_cast<std::uint32_t>(n));
        }
      }
    }
    region.cell_count = out.cells.size() - region.first;
    region.length_m = double(region.cell_count) * grid.resolution();
    if (region.cell_count < std::size_t(params.min_region_cells) || region.length_m < params.min_region_length_m) {
      out.cells.resize(region.first);  // the cells stay marked visited until the restore below
      ++out.dropped_regions;
      continue;
    }
    const Eigen::Vector2d centroid = sum / double(region.cell_count);  // grid coordinates [cells]
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = region.first; k < out.cells.size(); ++k) {
      const Eigen::Vector2i cell = grid.cell_of(out.cells[k]);
      const double d2 = (Eigen::Vector2d(cell.x() + 0.5, cell.y() + 0.5) - centroid).squaredNorm();
      if (d2 < best) {
        best = d2;
        region.goal_cell = cell;
      }
    }
    region.centroid_m = grid.origin().transform(centroid * grid.resolution());
    region.goal_m = grid.cell_center(region.goal_cell.x(), region.goal_cell.y());
    out.regions.push_back(region);
  }
  for (const std::uint32_t c : sorted_cells) mask[c] = 1;
}

}  // namespace travkit::exploration
