#pragma once
// The goal choice of paper 003 Sec. 4.2.2: the nearest frontier, measured
// as the path the robot would drive through known free space (obstacles
// inflated by its radius), skipping goals that failed before; every choice
// says why it was made.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/exploration/distance_field.hpp"
#include "travkit/exploration/frontier_regions.hpp"
#include "travkit/exploration/passability.hpp"

namespace travkit::exploration {

/// Goals that failed (unreachable in the planner, or reached without the
/// frontier going away): frontier cells within radius_m of one are never
/// goals again.
struct Blacklist {
  std::vector<Eigen::Vector2d> goals_m;  ///< [m] world positions of failed goals
  double radius_m = 0.5;                 ///< [m] exclusion radius around each, finite and >= 0

  void add(const Eigen::Vector2d& goal_m) { goals_m.push_back(goal_m); }
  [[nodiscard]] bool blocks(const Eigen::Vector2d& p_m) const noexcept {
    for (const Eigen::Vector2d& g : goals_m) {
      if ((g - p_m).squaredNorm() <= radius_m * radius_m) return true;
    }
    return false;
  }
};

enum class GoalStatus : std::uint8_t {
  kChosen,          ///< goal holds the nearest reachable frontier
  kNoFrontier,      ///< no region left (inside the valid area): exploration is done
  kNoneReachable,   ///< regions exist, but none has a reachable, non-blacklisted cell: also done
  kRobotOutside,    ///< the robot is outside the grid
  kRobotNotFree,    ///< the robot's cell is unknown or occupied
};

struct Goal {
  std::size_t region = 0;             ///< index into FrontierSet::regions
  Eigen::Vector2i cell{0, 0};         ///< the goal cell, a passable frontier cell of the region
  Eigen::Vector2d position_m{0, 0};   ///< [m] world centre of the cell
  double path_distance_m = 0.0;       ///< [m] shortest drive from the robot's cell
  double straight_distance_m = 0.0;   ///< [m] straight line from the robot, for comparison
  std::size_t region_cells = 0;       ///< [cells] size of the region
  double region_length_m = 0.0;       ///< [m] size of the region
};

struct GoalChoice {
  GoalStatus status = GoalStatus::kNoFrontier;
  std::optional<Goal> goal;          ///< set only for kChosen
  std::size_t regions = 0;           ///< regions offered
  std::size_t unreachable = 0;       ///< regions with no reachable passable cell
  std::size_t blacklisted = 0;       ///< regions whose reachable cells are all blacklisted
  std::string explanation;           ///< one line for logs and people
  /// True when exploration is over: nothing left to explore that can be reached.
  [[nodiscard]] bool done() const noexcept {
    return status == GoalStatus::kNoFrontier || status == GoalStatus::kNoneReachable;
  }
};

/// For every region, the candidate is its passable, reachable,
/// non-blacklisted cell nearest the region's centroid (the middle of the
/// frontier, where the robot sees most of the unknown behind it); the
/// region's distance is the path distance to that cell. The region with the
/// smallest distance wins; ties go to the larger region, then to the first.
class GoalSelector {
 public:
  /// \param robot_radius_m [m] obstacles are inflated by this, finite and >= 0.
  /// \throw travkit::Error for a bad radius or blacklist radius.
  GoalChoice choose(const ClassifiedGrid& map, const FrontierSet& frontiers, const Eigen::Vector2d& robot_m,
                    double robot_radius_m, const Blacklist& blacklist = {}) {
    if (!(std::isfinite(blacklist.radius_m) && blacklist.radius_m >= 0.0)) {
      travkit::detail::throw_error("Blacklist.radius_m = ", blacklist.radius_m, " m must be finite and >= 0");
    }
    passability_.build(map, robot_radius_m);
    GoalChoice choice;
    choice.regions = frontiers.regions.size();
    const std::optional<Eigen::Vector2i> robot = map.empty() ? std::nullopt : map.world_to_cell(robot_m.x(), robot_m.y());
    if (!robot) return explain(choice, GoalStatus::kRobotOutside, "robot outside the grid: no goal");
    if (!distances_.compute(passability_, robot->x(), robot->y())) {
      return explain(choice, GoalStatus::kRobotNotFree, "robot cell is not free (unknown or occupied): no goal");
    }
    if (frontiers.regions.empty()) return explain(choice, GoalStatus::kNoFrontier, "no frontier left: done");
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < frontiers.regions.size(); ++r) {
      const FrontierRegion& region = frontiers.regions[r];
      const std::uint32_t* cells = frontiers.cells_of(region);
      const Eigen::Vector2d centroid_grid = map.origin().inverse().transform(region.centroid_m) / map.resolution();
      bool any_reachable = false;
      double best_offset = std::numeric_limits<double>::infinity();
      std::optional<Eigen::Vector2i> candidate;
      for (std::size_t k = 0; k < region.cell_count; ++k) {
        const Eigen::Vector2i cell = map.cell_of(cells[k]);
        if (!passability_.passable(cell.x(), cell.y()) || !distances_.reachable(cell.x(), cell.y())) continue;
        any_reachable = true;
        if (blacklist.blocks(map.cell_center(cell.x(), cell.y()))) continue;
        const double offset = (Eigen::Vector2d(cell.x() + 0.5, cell.y() + 0.5) - centroid_grid).squaredNorm();
        if (offset < best_offset) {
          best_offset = offset;
          candidate = cell;
        }
      }
      if (!candidate) {
        ++(any_reachable ? choice.blacklisted : choice.unreachable);
        continue;
      }
      const double d = distances_.at(candidate->x(), candidate->y());
      const bool better = d < best_distance ||
                          (d == best_distance && choice.goal && region.cell_count > choice.goal->region_cells);
      if (!better) continue;
      best_distance = d;
      Goal goal;
      goal.region = r;
      goal.cell = *candidate;
      goal.position_m = map.cell_center(candidate->x(), candidate->y());
      goal.path_distance_m = d;
      goal.straight_distance_m = (goal.position_m - robot_m).norm();
      goal.region_cells = region.cell_count;
      goal.region_length_m = region.length_m;
      choice.goal = goal;
    }
    if (!choice.goal) {
      std::ostringstream why;
      why << "no reachable frontier: " << choice.unreachable << " of " << choice.regions
          << " regions unreachable, " << choice.blacklisted << " blacklisted: done";
      return explain(choice, GoalStatus::kNoneReachable, why.str());
    }
    std::ostringstream why;
    const Goal& g = *choice.goal;
    why << "region " << g.region << " of " << choice.regions << " (" << g.region_cells << " cells, "
        << g.region_length_m << " m) at (" << g.position_m.x() << ", " << g.position_m.y() << "): path "
        << g.path_distance_m << " m (straight " << g.straight_distance_m << " m), nearest by path; "
        << choice.unreachable << " unreachable, " << choice.blacklisted << " blacklisted";
    return explain(choice, GoalStatus::kChosen, why.str());
  }

  /// The passability map and distance field of the last choose() call.
  [[nodiscard]] const PassabilityMap& passability() const noexcept { return passability_; }
  [[nodiscard]] const DistanceField& distances() const noexcept { return distances_; }

 private:
  static GoalChoice explain(GoalChoice& c, GoalStatus status, std::string why) {
    c.status = status;
    c.explanation = std::move(why);
    return c;
  }

  PassabilityMap passability_;
  DistanceField distances_;
};

}  // namespace travkit::exploration
