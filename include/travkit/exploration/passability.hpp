#pragma once
// Where a round robot may drive on a classified map: open cells that no
// occupied cell comes within the robot radius of. The goal choice and the
// planner share one such map, so a goal is only chosen if the planner can
// reach it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/mapping/traversable_area.hpp"

namespace travkit::exploration {

/// Inflation is mapping::ObstacleInflation, the rule TraversableAreaSolver
/// uses too, so the two agree cell for cell: a cell is blocked when the
/// centre of an occupied cell lies within robot_radius_m of its centre;
/// unknown cells neither drive nor inflate, the grid border does not
/// inflate. A map of its own (not the solver's) because it runs on a
/// ClassifiedGrid (any source map, median-filtered or not) and keeps
/// "open but blocked" apart, which the escape rule below needs.
///
/// Moves (used by DistanceField and GridPlanner): 8-connected, a diagonal
/// only when both cells it cuts past are allowed too, so the reachable set
/// is exactly the 4-connected one of traversable_area and no path slips
/// through a wall drawn diagonally. A robot whose own cell is open but
/// blocked (a wall seen late) may leave it: from a blocked open cell every
/// open neighbour is allowed, so paths can escape the inflated band.
class PassabilityMap {
 public:
  /// Recomputes the mask for `grid`; reuses buffers.
  /// \throw travkit::Error unless robot_radius_m is finite and >= 0.
  void build(const ClassifiedGrid& grid, double robot_radius_m) {
    if (!(std::isfinite(robot_radius_m) && robot_radius_m >= 0.0)) {
      travkit::detail::throw_error("PassabilityMap: robot_radius_m = ", robot_radius_m, " m must be finite and >= 0");
    }
    width_ = grid.width();
    height_ = grid.height();
    resolution_ = grid.resolution();
    const std::size_t n = grid.size();
    state_.resize(n);
    const CellClass* cells = grid.data();
    for (std::size_t c = 0; c < n; ++c) state_[c] = cells[c] == CellClass::kOpen ? kPassable : kClosed;
    if (robot_radius_m <= 0.0 || n == 0) return;
    inflation_.apply(
        width_, height_, robot_radius_m / grid.resolution(),
        [&](int i, int j) { return cells[index(i, j)] == CellClass::kOccupied; },
        [&](int i, int j) {
          std::uint8_t& s = state_[index(i, j)];
          if (s == kPassable) s = kBlockedOpen;
        });
  }

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }  ///< [m]
  [[nodiscard]] bool contains(int i, int j) const noexcept { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  [[nodiscard]] std::size_t index(int i, int j) const noexcept {
    return std::size_t(j) * std::size_t(width_) + std::size_t(i);
  }
  /// Open and not blocked; precondition contains(i, j).
  [[nodiscard]] bool passable(int i, int j) const noexcept { return state_[index(i, j)] == kPassable; }
  /// Open (blocked by inflation or not).
  [[nodiscard]] bool open(int i, int j) const noexcept { return state_[index(i, j)] != kClosed; }

  /// Whether the robot may step from cell `from` to in-grid cell `to`, by the move rule above.
  [[nodiscard]] bool can_enter(std::size_t from, std::size_t to) const noexcept {
    return state_[to] == kPassable || (state_[from] == kBlockedOpen && state_[to] == kBlockedOpen);
  }
  /// One 8-neighbour move from (i, j) by (di, dj), corner cutting excluded.
  [[nodiscard]] bool can_move(int i, int j, int di, int dj) const noexcept {
    const int ni = i + di, nj = j + dj;
    if (!contains(ni, nj)) return false;
    const std::size_t from = index(i, j);
    if (!can_enter(from, index(ni, nj))) return false;
    if (di != 0 && dj != 0) return can_enter(from, index(ni, j)) && can_enter(from, index(i, nj));
    return true;
  }

 private:
  static constexpr std::uint8_t kClosed = 0;       // unknown or occupied
  static constexpr std::uint8_t kPassable = 1;     // open, no obstacle within the radius
  static constexpr std::uint8_t kBlockedOpen = 2;  // open but too close to an obstacle

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  std::vector<std::uint8_t> state_;
  mapping::ObstacleInflation inflation_;
};

}  // namespace travkit::exploration
