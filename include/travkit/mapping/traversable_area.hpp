#pragma once
// Traversable area of an occupancy grid for a round robot (paper 000,
// Sec. IV-D, Table IV "traversable square meters"): occupied cells are
// inflated by the robot radius and the free, unblocked cells reachable from
// the robot's cell are counted.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit::mapping {

/// The one obstacle-inflation rule of travkit's maps (the traversable area
/// here, exploration's passability map): a cell is blocked when the centre
/// of an occupied cell lies within the robot radius of its centre, with a
/// relative tolerance of 1e-9 so a radius that is an exact multiple of the
/// resolution includes that ring despite rounding. Applied by stamping a
/// disc of integer offsets around every occupied cell: exact for
/// centre-to-centre distances and O(occupied * disc), cheaper than a
/// distance transform until radii reach many tens of cells. Cells outside
/// the grid are never occupied, so the border does not inflate. The disc is
/// kept between calls and rebuilt only when the radius or the grid's size
/// changes.
class ObstacleInflation {
 public:
  /// Calls `block(i, j)` for every cell of a width x height grid within
  /// `radius_cells` [cells] (finite, >= 0) of a cell for which
  /// `occupied(i, j)` holds; a cell may be blocked more than once.
  template <class IsOccupied, class Block>
  void apply(int width, int height, double radius_cells, IsOccupied&& occupied, Block&& block) {
    build_disc(radius_cells, width, height);
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        if (!occupied(i, j)) continue;
        for (const Eigen::Vector2i& d : disc_) {
          const int bi = i + d.x(), bj = j + d.y();
          if (bi >= 0 && bj >= 0 && bi < width && bj < height) block(bi, bj);
        }
      }
    }
  }

  /// Offsets (di, dj) of the last apply(): di^2 + dj^2 <= radius_cells^2.
  [[nodiscard]] const std::vector<Eigen::Vector2i>& disc() const noexcept { return disc_; }

 private:
  /// Offsets beyond the grid's extent can reach no cell, so each axis stops
  /// there: a huge radius then costs at most the grid, and the squares below
  /// are taken in double so they cannot overflow int.
  void build_disc(double radius_cells, int width, int height) {
    if (radius_cells == disc_radius_cells_ && width == disc_width_ && height == disc_height_) return;
    disc_radius_cells_ = radius_cells;
    disc_width_ = width;
    disc_height_ = height;
    disc_.clear();
    const double r2 = radius_cells * radius_cells * (1.0 + 1e-9);
    const double reach = std::floor(radius_cells * (1.0 + 1e-9));
    const int reach_i = static_cast<int>(std::min(reach, double(std::max(width - 1, 0))));
    const int reach_j = static_cast<int>(std::min(reach, double(std::max(height - 1, 0))));
    for (int dj = -reach_j; dj <= reach_j; ++dj) {
      for (int di = -reach_i; di <= reach_i; ++di) {
        if (double(di) * double(di) + double(dj) * double(dj) <= r2) disc_.emplace_back(di, dj);
      }
    }
  }

  std::vector<Eigen::Vector2i> disc_;
  double disc_radius_cells_ = -1.0;
  int disc_width_ = -1, disc_height_ = -1;
};

/// What one traversable-area query found.
struct TraversableResult {
  double area_m2 = 0.0;          ///< [m^2] cells * resolution^2
  std::size_t cells = 0;         ///< reachable free, unblocked cells (robot cell included)
  bool robot_cell_free = false;  ///< robot inside the grid, its cell free and not blocked by inflation
};

/// Holds the per-cell buffers and the inflation disc so that repeated
/// queries on grids of the same (or smaller) size allocate nothing.
///
/// Rules:
/// - Inflation: ObstacleInflation's rule with robot_radius_m (distance <=
///   radius, centre to centre). Distances are measured in the grid frame, so
///   the origin's yaw does not matter. Cells outside the grid are neither
///   occupied nor traversable: the border itself does not inflate.
/// - Unknown cells (never observed or between the thresholds) are not
///   traversable and do not inflate: an unseen cell is not evidence of an
///   obstacle, but it is no licence to drive either.
/// - Flood fill is 4-connected: scan insertion leaves thin diagonal walls
///   whose cells touch only at corners, and an 8-connected fill would leak
///   through them (with radius 0) and count the room behind the wall.
/// - A robot outside the grid (or at a non-finite position) or in a cell
///   that is not free or is blocked gives area 0, cells 0 and
///   robot_cell_free false; this is a normal answer, not an error.
class TraversableAreaSolver {
 public:
  /// \param grid any grid meeting the Grid concept of core/grid.hpp, read
  ///        by its own thresholds (travkit::grid_thresholds).
  /// \param robot_xy [m] robot position in the grid's world frame.
  /// \param robot_radius_m [m] robot radius, finite and >= 0; 0 skips inflation.
  /// \throw travkit::Error naming robot_radius_m when it is negative or not
  ///        finite, or when the grid fails check_grid.
  template <class Grid>
  TraversableResult solve(const Grid& grid, const Eigen::Vector2d& robot_xy, double robot_radius_m) {
    if (!(std::isfinite(robot_radius_m) && robot_radius_m >= 0.0)) {
      travkit::detail::throw_error("traversable_area: robot_radius_m = ", robot_radius_m,
                                   " m must be finite and >= 0");
    }
    check_grid(grid, "traversable_area");
    const GridThresholds thresholds = grid_thresholds(grid);
    const auto state = [&grid, &thresholds](int i, int j) { return cell_state(grid, i, j, thresholds); };
    const int w = int(grid.width()), h = int(grid.height());
    const std::size_t n = std::size_t(w) * std::size_t(h);
    TraversableResult result;
    queue_.clear();
    const std::optional<Eigen::Vector2i> robot = world_to_cell(grid, robot_xy.x(), robot_xy.y());
    if (!robot || state(robot->x(), robot->y()) != CellState::kFree) return result;

    // 1 = traversable and not yet reached, 0 = blocked, unknown, occupied or already reached.
    open_.assign(n, 0);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        if (state(i, j) == CellState::kFree) open_[index(i, j, w)] = 1;
      }
    }
    if (robot_radius_m > 0.0) {
      inflation_.apply(
          w, h, robot_radius_m / double(grid.resolution()),
          [&](int i, int j) { return state(i, j) == CellState::kOccupied; },
          [&](int i, int j) { open_[index(i, j, w)] = 0; });
    }
    const std::size_t start = index(robot->x(), robot->y(), w);
    if (open_[start] == 0) return result;
    result.robot_cell_free = true;

    // Breadth-first fill; the queue never holds more than n cells, and
    // clear() keeps the capacity so later calls do not allocate.
    queue_.clear();
    if (queue_.capacity() < n) queue_.reserve(n);
    open_[start] = 0;
    queue_.push_back(start);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const std::size_t c = queue_[head];
      const int i = static_cast<int>(c % std::size_t(w)), j = static_cast<int>(c / std::size_t(w));
      const int ni[4] = {i + 1, i - 1, i, i};
      const int nj[4] = {j, j, j + 1, j - 1};
      for (int k = 0; k < 4; ++k) {
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= w || nj[k] >= h) continue;
        const std::size_t nc = index(ni[k], nj[k], w);
        if (open_[nc] == 0) continue;
        open_[nc] = 0;
        queue_.push_back(nc);
      }
    }
    result.cells = queue_.size();
    result.area_m2 = double(result.cells) * double(grid.resolution()) * double(grid.resolution());
    return result;
  }

  /// Row-major indices (j * width + i) of the cells the last solve() reached,
  /// in breadth-first order; empty when it returned area 0. Valid until the
  /// next solve(). Experiments use it to ask where the region goes (e.g.
  /// into a stairwell), not only how big it is.
  [[nodiscard]] const std::vector<std::size_t>& reached_cells() const noexcept { return queue_; }

 private:
  [[nodiscard]] static std::size_t index(int i, int j, int w) noexcept {
    return std::size_t(j) * std::size_t(w) + std::size_t(i);
  }

  std::vector<std::uint8_t> open_;
  std::vector<std::size_t> queue_;
  ObstacleInflation inflation_;
};

/// Convenience wrapper: one query with fresh buffers (allocates). Use a
/// TraversableAreaSolver for repeated queries. Same rules and errors.
template <class Grid>
[[nodiscard]] TraversableResult traversable_area(const Grid& grid, const Eigen::Vector2d& robot_xy,
                                                 double robot_radius_m) {
  TraversableAreaSolver solver;
  return solver.solve(grid, robot_xy, robot_radius_m);
}

}  // namespace travkit::mapping
