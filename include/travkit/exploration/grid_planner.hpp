#pragma once
// A* on the passability map: the path the exploration loop drives to its
// goal, or a clear reason why there is none.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/exploration/distance_field.hpp"
#include "travkit/exploration/passability.hpp"

namespace travkit::exploration {

enum class PlanStatus : std::uint8_t {
  kFound,           ///< cells holds the path, start first, goal last
  kStartOutside,    ///< the start cell is not in the grid
  kStartNotOpen,    ///< the start cell is unknown or occupied
  kGoalOutside,     ///< the goal cell is not in the grid
  kGoalNotPassable, ///< the goal is unknown, occupied or within the robot radius of an obstacle
  kUnreachable,     ///< both fine, but no path joins them
};

[[nodiscard]] inline const char* to_string(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::kFound: return "found";
    case PlanStatus::kStartOutside: return "start outside the grid";
    case PlanStatus::kStartNotOpen: return "start cell not open";
    case PlanStatus::kGoalOutside: return "goal outside the grid";
    case PlanStatus::kGoalNotPassable: return "goal not passable";
    case PlanStatus::kUnreachable: return "unreachable";
  }
  return "?";
}

struct Plan {
  PlanStatus status = PlanStatus::kUnreachable;
  std::vector<Eigen::Vector2i> cells;  ///< start to goal, 8-connected; empty unless kFound
  double length_m = 0.0;               ///< [m] sum of the steps; 0 unless kFound
  [[nodiscard]] bool found() const noexcept { return status == PlanStatus::kFound; }
};

/// A* with the octile distance as heuristic (admissible and consistent for
/// these moves, so the path is a shortest one and its length equals the
/// DistanceField's). Moves follow PassabilityMap: no corner cutting, escape
/// from a blocked start. Buffers are kept between calls.
class GridPlanner {
 public:
  Plan plan(const PassabilityMap& map, const Eigen::Vector2i& start, const Eigen::Vector2i& goal) {
    Plan result;
    if (!map.contains(start.x(), start.y())) return fail(result, PlanStatus::kStartOutside);
    if (!map.open(start.x(), start.y())) return fail(result, PlanStatus::kStartNotOpen);
    if (!map.contains(goal.x(), goal.y())) return fail(result, PlanStatus::kGoalOutside);
    if (!map.passable(goal.x(), goal.y()) && start != goal) return fail(result, PlanStatus::kGoalNotPassable);
    const std::size_t n = std::size_t(map.width()) * std::size_t(map.height());
    cost_.assign(n, DistanceField::kUnreachable);
    parent_.assign(n, kNoParent);
    heap_.clear();
    const double res = map.resolution();
    const auto heuristic = [&](int i, int j) {
      const double dx = std::abs(i - goal.x()), dy = std::abs(j - goal.y());
      return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
    };
    const auto later = [](const Entry& a, const Entry& b) { return a.first > b.first; };
    const std::size_t s = map.index(start.x(), start.y()), g = map.index(goal.x(), goal.y());
    cost_[s] = 0.0;
    heap_.push_back({heuristic(start.x(), start.y()), static_cast<std::uint32_t>(s)});
    const auto width = std::uint32_t(map.width());
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), later);
      const std::uint32_t c = heap_.back().second;
      const double f = heap_.back().first;
      heap_.pop_back();
      const int i = static_cast<int>(c % width), j = static_cast<int>(c / width);
      if (f > cost_[c] + heuristic(i, j) + 1e-9 * res) continue;  // stale
      if (c == g) break;
      for (int k = 0; k < 8; ++k) {
        if (!map.can_move(i, j, detail::kStepI[k], detail::kStepJ[k])) continue;
        const int ni = i + detail::kStepI[k], nj = j + detail::kStepJ[k];
        const std::size_t nc = map.index(ni, nj);
        const double nd = cost_[c] + detail::kStepLength[k] * res;
        if (nd < cost_[nc]) {
          cost_[nc] = nd;
          parent_[nc] = c;
          heap_.push_back({nd + heuristic(ni, nj), static_cast<std::uint32_t>(nc)});
          std::push_heap(heap_.begin(), heap_.end(), later);
        }
      }
    }
    if (!(cost_[g] < DistanceField::kUnreachable)) return fail(result, PlanStatus::kUnreachable);
    result.status = PlanStatus::kFound;
    result.length_m = cost_[g];
    for (std::uint32_t c = static_cast<std::uint32_t>(g);; c = parent_[c]) {
      result.cells.emplace_back(static_cast<int>(c % width), static_cast<int>(c / width));
      if (c == s) break;
    }
    std::reverse(result.cells.begin(), result.cells.end());
    return result;
  }

 private:
  using Entry = std::pair<double, std::uint32_t>;
  static constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();

  static Plan fail(Plan& p, PlanStatus status) {
    p.status = status;
    return p;
  }

  std::vector<double> cost_;
  std::vector<std::uint32_t> parent_;
  std::vector<Entry> heap_;
};

}  // namespace travkit::exploration
