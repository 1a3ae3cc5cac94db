#pragma once
// Path distance from the robot to every cell (a wavefront, Dijkstra over
// the passability map), so the goal choice ranks frontiers by how far the
// robot must drive, not by straight line, and never picks one it cannot reach.
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "travkit/exploration/passability.hpp"

namespace travkit::exploration {

/// Steps of the 8-connected grid and their lengths [cells].
namespace detail {
inline constexpr int kStepI[8] = {1, -1, 0, 0, 1, 1, -1, -1};
inline constexpr int kStepJ[8] = {0, 0, 1, -1, 1, -1, 1, -1};
inline constexpr double kStepLength[8] = {1.0, 1.0, 1.0, 1.0, 1.4142135623730951, 1.4142135623730951,
                                          1.4142135623730951, 1.4142135623730951};
}  // namespace detail

/// Shortest path lengths [m] from one start cell by the moves of
/// PassabilityMap (straight steps of one cell, diagonal ones of sqrt 2).
/// Buffers are kept between calls.
class DistanceField {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  /// Runs the wavefront from (start_i, start_j). Returns false, leaving every
  /// cell unreachable, when the start is outside the grid or not open.
  bool compute(const PassabilityMap& map, int start_i, int start_j) {
    map_ = &map;
    distance_.assign(std::size_t(map.width()) * std::size_t(map.height()), kUnreachable);
    reached_ = 0;
    if (!map.contains(start_i, start_j) || !map.open(start_i, start_j)) return false;
    // A binary heap on a kept vector (std::push_heap / pop_heap), so no call allocates once warm.
    heap_.clear();
    const auto later = [](const Entry& a, const Entry& b) { return a.first > b.first; };
    const std::size_t start = map.index(start_i, start_j);
    distance_[start] = 0.0;
    heap_.push_back({0.0, static_cast<std::uint32_t>(start)});
    const double res = map.resolution();
    const auto width = std::uint32_t(map.width());
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), later);
      const auto [d, c] = heap_.back();
      heap_.pop_back();
      if (d > distance_[c]) continue;  // a stale entry
      ++reached_;
      const int i = static_cast<int>(c % width), j = static_cast<int>(c / width);
      for (int k = 0; k < 8; ++k) {
        if (!map.can_move(i, j, detail::kStepI[k], detail::kStepJ[k])) continue;
        const std::size_t n = map.index(i + detail::kStepI[k], j + detail::kStepJ[k]);
        const double nd = d + detail::kStepLength[k] * res;
        if (nd < distance_[n]) {
          distance_[n] = nd;
          heap_.push_back({nd, static_cast<std::uint32_t>(n)});
          std::push_heap(heap_.begin(), heap_.end(), later);
        }
      }
    }
    return true;
  }

  /// [m] path length to cell (i, j), kUnreachable when no path exists.
  /// Precondition: compute() ran and the cell is in its grid.
  [[nodiscard]] double at(int i, int j) const noexcept { return distance_[map_->index(i, j)]; }
  [[nodiscard]] double at_index(std::size_t c) const noexcept { return distance_[c]; }
  [[nodiscard]] bool reachable(int i, int j) const noexcept { return at(i, j) < kUnreachable; }
  /// Cells reached from the start, the start included.
  [[nodiscard]] std::size_t reached_cells() const noexcept { return reached_; }

 private:
  const PassabilityMap* map_ = nullptr;
  std::vector<double> distance_;
  using Entry = std::pair<double, std::uint32_t>;
  std::vector<Entry> heap_;
  std::size_t reached_ = 0;
};

}  // namespace travkit::exploration
