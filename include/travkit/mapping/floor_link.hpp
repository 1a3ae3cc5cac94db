#pragma once
// The ways between floors that a robot (or a person carrying the sensors)
// has taken: a staircase or an elevator, known by where it left one floor
// and where it arrived on the other. Repeated trips through the same
// staircase become one link with a traversal count, so a planner sees one
// way up, not one per trip.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/floors/floor_estimate.hpp"

namespace travkit::mapping {

using floors::TransitionKind;

/// One change of floor placed in the plane: the poses are in the map frame
/// all floors share (x, y continue across floors; see FloorMapSet).
struct FloorTraversal {
  int from_floor = 0;
  int to_floor = 0;
  Pose2 from_pose;               ///< [m, m, rad] where it left from_floor (at the transition's t_departure_s)
  Pose2 to_pose;                 ///< [m, m, rad] where it arrived on to_floor (at the transition's t_arrival_s)
  TransitionKind kind = TransitionKind::kStairs;
  double t_start_s = 0.0;        ///< [s] the last sample on from_floor's level
  double t_end_s = 0.0;          ///< [s] the first sample on to_floor's level
  double height_change_m = 0.0;  ///< [m] up positive, from from_floor to to_floor
};

/// A way between two floors. Its ends are named by the first traversal's
/// direction (floor_a = where it started); a later trip either way through
/// the same place is merged into it.
struct FloorLink {
  int floor_a = 0;
  int floor_b = 0;
  Pose2 pose_a;                  ///< [m, m, rad] the end on floor_a, mean over traversals
  Pose2 pose_b;                  ///< [m, m, rad] the end on floor_b, mean over traversals
  TransitionKind kind = TransitionKind::kStairs;
  std::size_t traversals = 1;    ///< trips merged into this link, either direction
  double height_change_m = 0.0;  ///< [m] from floor_a up to floor_b, mean over traversals
  double first_t_start_s = 0.0;  ///< [s] start of the first trip
  double last_t_end_s = 0.0;     ///< [s] end of the latest trip
};

/// A link seen from one of its floors.
struct FloorLinkEnd {
  std::size_t link = 0;  ///< index into FloorLinks::links()
  Pose2 pose;            ///< [m, m, rad] the end on the floor asked about
  int other_floor = 0;
  Pose2 other_pose;      ///< [m, m, rad] the end on other_floor
  TransitionKind kind = TransitionKind::kStairs;
  std::size_t traversals = 0;
  double height_change_m = 0.0;  ///< [m] from this floor to other_floor, up positive
};

/// [m] planar distance between the positions of two poses.
[[nodiscard]] inline double planar_distance(const Pose2& a, const Pose2& b) noexcept {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// The links between floors, merged by place.
class FloorLinks {
 public:
  /// What add() did.
  struct Added {
    std::size_t link = 0;  ///< index of the link created or merged into
    bool merged = false;   ///< true: an existing link's traversal count went up
  };

  /// A trip joins the existing link of the same kind between the same two
  /// floors (either direction) whose ends both lie within merge_distance_m
  /// [m] of the trip's ends on the same floors, the nearest such link when
  /// several do; the link's ends and height become running means (the yaw
  /// a running mean of wrapped differences, good for headings that agree
  /// within a few tens of degrees). Otherwise the trip is a new link: a
  /// second staircase, or an elevator beside the stairs.
  Added add(const FloorTraversal& trip, double merge_distance_m) {
    std::optional<std::size_t> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const FloorLink& l = links_[k];
      if (l.kind != trip.kind) continue;
      const bool forward = l.floor_a == trip.from_floor && l.floor_b == trip.to_floor;
      const bool backward = l.floor_a == trip.to_floor && l.floor_b == trip.from_floor;
      if (!forward && !backward) continue;
      const double da = planar_distance(l.pose_a, forward ? trip.from_pose : trip.to_pose);
      const double db = planar_distance(l.pose_b, forward ? trip.to_pose : trip.from_pose);
      if (da <= merge_distance_m && db <= merge_distance_m && da + db < best_distance) {
        best = k;
        best_distance = da + db;
      }
    }
    if (!best) {
      links_.push_back({trip.from_floor, trip.to_floor, trip.from_pose, trip.to_pose, trip.kind, 1,
                        trip.height_change_m, trip.t_start_s, trip.t_end_s});
      return {links_.size() - 1, false};
    }
    FloorLink& l = links_[*best];
    const bool forward = l.floor_a == trip.from_floor;
    l.traversals += 1;
    const double n = double(l.traversals);
    blend(l.pose_a, forward ? trip.from_pose : trip.to_pose, n);
    blend(l.pose_b, forward ? trip.to_pose : trip.from_pose, n);
    l.height_change_m += ((forward ? trip.height_change_m : -trip.height_change_m) - l.height_change_m) / n;
    l.last_t_end_s = std::max(l.last_t_end_s, trip.t_end_s);
    return {*best, true};
  }

  /// Puts back a link as it was saved (FloorMapSet::add_link checks it).
  void restore(const FloorLink& link) { links_.push_back(link); }

  /// Every link with an end on `floor`, that end first, in link order.
  [[nodiscard]] std::vector<FloorLinkEnd> ends_on(int floor) const {
    std::vector<FloorLinkEnd> ends;
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const FloorLink& l = links_[k];
      if (l.floor_a == floor) ends.push_back({k, l.pose_a, l.floor_b, l.pose_b, l.kind, l.traversals, l.height_change_m});
      if (l.floor_b == floor) ends.push_back({k, l.pose_b, l.floor_a, l.pose_a, l.kind, l.traversals, -l.height_change_m});
    }
    return ends;
  }

  [[nodiscard]] const std::vector<FloorLink>& links() const noexcept { return links_; }
  [[nodiscard]] std::size_t size() const noexcept { return links_.size(); }

 private:
  static void blend(Pose2& mean, const Pose2& sample, double n) noexcept {
    mean.x += (sample.x - mean.x) / n;
    mean.y += (sample.y - mean.y) / n;
    mean.yaw = wrap_to_pi(mean.yaw + wrap_to_pi(sample.yaw - mean.yaw) / n);
  }

  std::vector<FloorLink> links_;
};

}  // namespace travkit::mapping
