#pragma once
// The three-class map every exploration block reads (paper 003 Sec. 4.2.1):
// open, unknown or occupied per cell, with the geometry of the grid it was
// classified from, and the cell windows incremental updates work on.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit::exploration {

/// Below the prior probability a cell is open, at it unknown, above it
/// occupied. The byte values are chosen so that a sum of up to 15 cells
/// holds both counts in one byte, open cells in the low nibble and occupied
/// ones in the high nibble; the median filter relies on it, and "unknown is
/// 0" lets the frontier test use a plain minimum.
enum class CellClass : std::uint8_t { kUnknown = 0, kOpen = 1, kOccupied = 16 };

/// A rectangle of cells [i_begin, i_end) x [j_begin, j_end); empty when
/// either side has no cell.
struct CellWindow {
  int i_begin = 0;
  int j_begin = 0;
  int i_end = 0;
  int j_end = 0;

  [[nodiscard]] static CellWindow whole(int width, int height) noexcept { return {0, 0, width, height}; }
  [[nodiscard]] bool empty() const noexcept { return i_end <= i_begin || j_end <= j_begin; }
  [[nodiscard]] bool contains(int i, int j) const noexcept {
    return i >= i_begin && i < i_end && j >= j_begin && j < j_end;
  }
  /// The window with `cells` more on every side (not clipped).
  [[nodiscard]] CellWindow grown(int cells) const noexcept {
    return {i_begin - cells, j_begin - cells, i_end + cells, j_end + cells};
  }
  /// The part inside a width x height grid.
  [[nodiscard]] CellWindow clipped(int width, int height) const noexcept {
    return {std::max(i_begin, 0), std::max(j_begin, 0), std::min(i_end, width), std::min(j_end, height)};
  }
  /// The smallest window holding both (an empty one is ignored).
  [[nodiscard]] CellWindow united(const CellWindow& other) const noexcept {
    if (empty()) return other;
    if (other.empty()) return *this;
    return {std::min(i_begin, other.i_begin), std::min(j_begin, other.j_begin), std::max(i_end, other.i_end),
            std::max(j_end, other.j_end)};
  }
  [[nodiscard]] std::size_t cell_count() const noexcept {
    return empty() ? 0 : std::size_t(i_end - i_begin) * std::size_t(j_end - j_begin);
  }
};

/// One CellClass byte per cell, row-major from cell (0, 0), rows along +y,
/// with the frames of mapping::OccupancyGrid: cell (i, j) covers
/// [i, i+1) x [j, j+1) cells of `resolution` metres from `origin`, the world
/// pose of cell (0, 0)'s lower-left corner (map_server's origin).
class ClassifiedGrid {
 public:
  ClassifiedGrid() = default;
  /// All cells unknown. \throw travkit::Error as reset() does.
  ClassifiedGrid(int width, int height, double resolution_m, const Pose2& origin = {}) {
    reset(width, height, resolution_m, origin);
  }

  /// New geometry, all cells unknown; keeps the buffer's capacity.
  /// \throw travkit::Error for a non-positive size or one above
  ///        mapping::kMaxGridCells, a resolution that is not finite and
  ///        positive, or a non-finite origin.
  void reset(int width, int height, double resolution_m, const Pose2& origin = {}) {
    using travkit::detail::throw_error;
    if (width <= 0 || height <= 0) throw_error("ClassifiedGrid: size ", width, " x ", height, " must be positive");
    if (std::int64_t(width) * height > mapping::kMaxGridCells) {
      throw_error("ClassifiedGrid: ", width, " x ", height, " cells exceed the limit of ", mapping::kMaxGridCells);
    }
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) {
      throw_error("ClassifiedGrid: resolution ", resolution_m, " m must be finite and > 0");
    }
    if (!(std::isfinite(origin.x) && std::isfinite(origin.y) && std::isfinite(origin.yaw))) {
      throw_error("ClassifiedGrid: origin must be finite");
    }
    width_ = width;
    height_ = height;
    resolution_ = resolution_m;
    origin_ = origin;
    cells_.assign(std::size_t(width) * std::size_t(height), CellClass::kUnknown);
  }

  [[nodiscard]] int width() const noexcept { return width_; }               ///< [cells] along origin +x
  [[nodiscard]] int height() const noexcept { return height_; }             ///< [cells] along origin +y
  [[nodiscard]] double resolution() const noexcept { return resolution_; }  ///< [m] cell side
  [[nodiscard]] const Pose2& origin() const noexcept { return origin_; }    ///< T_world_grid
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }
  [[nodiscard]] bool empty() const noexcept { return cells_.empty(); }

  [[nodiscard]] bool contains(int i, int j) const noexcept { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  /// Row-major index; precondition contains(i, j).
  [[nodiscard]] std::size_t index(int i, int j) const noexcept {
    return std::size_t(j) * std::size_t(width_) + std::size_t(i);
  }
  [[nodiscard]] Eigen::Vector2i cell_of(std::size_t index) const noexcept {
    return {static_cast<int>(index % std::size_t(width_)), static_cast<int>(index / std::size_t(width_))};
  }
  /// Precondition contains(i, j).
  [[nodiscard]] CellClass at(int i, int j) const noexcept { return cells_[index(i, j)]; }
  void set(int i, int j, CellClass c) noexcept { cells_[index(i, j)] = c; }
  [[nodiscard]] const CellClass* data() const noexcept { return cells_.data(); }
  [[nodiscard]] CellClass* data() noexcept { return cells_.data(); }

  /// The cell holding world point (x, y) [m], nullopt outside (or non-finite).
  [[nodiscard]] std::optional<Eigen::Vector2i> world_to_cell(double x, double y) const noexcept {
    const Eigen::Vector2d g = origin_.inverse().transform(Eigen::Vector2d(x, y)) / resolution_;
    if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < width_ && g.y() < height_)) return std::nullopt;
    return Eigen::Vector2i(static_cast<int>(g.x()), static_cast<int>(g.y()));
  }
  /// World position [m] of the centre of cell (i, j).
  [[nodiscard]] Eigen::Vector2d cell_center(int i, int j) const noexcept {
    return origin_.transform(Eigen::Vector2d((i + 0.5) * resolution_, (j + 0.5) * resolution_));
  }
  /// Same size, resolution and origin (exactly).
  [[nodiscard]] bool same_geometry(const ClassifiedGrid& o) const noexcept {
    return width_ == o.width_ && height_ == o.height_ && resolution_ == o.resolution_ && origin_.x == o.origin_.x &&
           origin_.y == o.origin_.y && origin_.yaw == o.origin_.yaw;
  }
  [[nodiscard]] std::size_t count(CellClass c) const noexcept {
    return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), c));
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Pose2 origin_;
  std::vector<CellClass> cells_;
};

}  // namespace travkit::exploration
