#pragma once
// One occupancy grid per floor, keyed by the barometric floor estimator's
// floor ids (paper 001, Sec. V-E: a unique number per floor is what is
// needed to associate maps as the building is travelled), with the
// staircases and elevators between floors as links.
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/floors/floor_estimate.hpp"
#include "travkit/floors/sample_guard.hpp"
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/floor_link.hpp"
#include "travkit/mapping/floor_map.hpp"
#include "travkit/mapping/floor_map_set_params.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/pose_history.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/writable_grid.hpp"

namespace travkit::mapping {

/// Counts since construction.
struct FloorMapSetStats {
  std::size_t samples = 0;               ///< accepted estimates fed to update()
  std::size_t samples_not_accepted = 0;  ///< estimates of rejected barometer samples: ignored
  std::size_t samples_without_pose = 0;  ///< accepted estimates fed without a pose
  std::size_t transitions = 0;           ///< changes of floor taken
  std::size_t links_created = 0;         ///< transitions that made a new link
  std::size_t links_merged = 0;          ///< transitions merged into an existing link
  std::size_t transitions_not_linked = 0;  ///< after or cut by a gap, or no pose near an end's time
  std::size_t floors_without_visit = 0;  ///< from-floors first met as a transition's start (fed mid-stream)
  std::size_t scans_inserted = 0, clouds_inserted = 0;
  std::size_t refused_on_stairs = 0;  ///< insertions refused between floors (FloorState::kOnStairs)
  std::size_t refused_unknown = 0;    ///< insertions refused with no floor known (warm-up, after a gap)
};

/// The floors of a building as the barometer tells them apart, each with
/// its own grid, and the links between them. Grid is any WritableGrid
/// (mapping/writable_grid.hpp), since scans and clouds are inserted into
/// it; FloorMapSet is the set of travkit's OccupancyGrid. A new floor's
/// grid comes from the FloorGridMaker given to the constructor, by default
/// the grid type's (width, height, resolution, origin, LogOddsParams)
/// constructor, and must have the params' geometry.
///
/// Feed update() every estimate of BarometricFloorEstimator with the time
/// the estimator was given and the robot's planar pose then. Poses are in
/// one map frame for all floors (odometry or SLAM that carries x, y over
/// the stairs), so a link's two ends are comparable and every floor's grid
/// has the same geometry (FloorMapSetParams). Insertion goes to the current
/// floor's grid; between floors (kOnStairs) and while no floor is known
/// (kUnknown, before the first update) it is refused: the call returns
/// nullopt and counts the refusal, since a stairwell swept on the way up
/// belongs to no floor's plane.
///
/// Floors: created on first sight with an empty grid. The first floor met
/// is at height 0; a floor first reached by a transition gets its from
/// floor's height plus height_change_m. A revisit keeps the first-known
/// height: the estimator re-measures a floor's height against drift on
/// every visit, but a map's height should not wander. A transition from a
/// floor the set has never seen (the set fed from mid-stream) creates that
/// floor with an empty grid at the height that fits the other end (0 when
/// the set is empty) and counts it in floors_without_visit.
///
/// Links: a transition is placed at the pose of the newest sample at or
/// before its t_departure_s (when the height began to change, the filter's
/// lag undone: see FloorTransition) and at or before its t_arrival_s (when
/// it stopped changing; the estimator reports the change later, once the
/// new level has held, when a walker may have left the landing), each at
/// most max_pose_age_s older. An end with no pose that close (poses come
/// with the barometer's samples, which a logger may take 24 s apart, and
/// these instants fall between samples) and a transition without those
/// times (made by other code) are placed at t_start_s and t_end_s instead:
/// the last sample on the old level's band and the first of the new
/// level's plateau, which trail the motion by the filter's lag and more.
/// Transitions after or cut by a gap (after_gap, ended_by_gap) change
/// floors but make no link: the way taken was not observed.
template <class Grid>
class BasicFloorMapSet {
  static_assert(is_writable_grid_v<Grid>,
                "the floor grid type needs the Grid concept and update_hit(i, j), update_miss(i, j); "
                "see travkit/mapping/writable_grid.hpp");

 public:
  using Map = BasicFloorMap<Grid>;

  /// With the grid type's own constructor making each new floor's grid.
  /// \throw travkit::Error when params fail validate().
  explicit BasicFloorMapSet(const FloorMapSetParams& params = {})
      : BasicFloorMapSet(params, default_floor_grid_maker<Grid>()) {}

  /// With `make_grid` making each new floor's grid.
  /// \throw travkit::Error when params fail validate() or make_grid is empty;
  ///        later, from update() or finish(), when a grid it made has
  ///        another geometry than the params' (the call then changes nothing).
  BasicFloorMapSet(const FloorMapSetParams& params, FloorGridMaker<Grid> make_grid)
      : params_((params.validate(), params)), make_grid_(std::move(make_grid)),
        history_(params.pose_history_s, params.max_history_poses), cloud_(params.cloud_band) {
    if (!make_grid_) travkit::detail::throw_error("FloorMapSet: the grid maker is empty");
  }

  /// One estimate, for the sample at t_s [s] (the time given to the
  /// estimator), and the robot's pose then, if known. Estimates of rejected
  /// samples (status not accepted) are counted and ignored.
  /// \throw travkit::Error for a non-finite pose; for an accepted estimate
  ///        whose t_s is not finite or not after the previous one's; for a
  ///        transition without a pose, with to_floor == from_floor (the
  ///        estimator never reports a return to the same floor), with
  ///        times out of order or after t_s, or from and to floors both
  ///        unseen while the set holds other floors (their heights cannot
  ///        be placed); for an on-floor estimate without a floor, with a
  ///        transition that ends elsewhere, or on a new floor that no
  ///        transition reached (an estimator reset would reuse ids).
  void update(double t_s, const floors::FloorEstimate& estimate, const std::optional<Pose2>& pose) {
    using travkit::detail::throw_error;
    if (pose && !is_finite(*pose)) throw_error("FloorMapSet::update: the pose at ", t_s, " s must be finite");
    if (!floors::is_accepted(estimate.status)) {
      ++stats_.samples_not_accepted;
      return;
    }
    if (!std::isfinite(t_s)) throw_error("FloorMapSet::update: time ", t_s, " s must be finite");
    if (last_t_s_ && !(t_s > *last_t_s_)) {
      throw_error("FloorMapSet::update: time ", t_s, " s is not after the previous sample's ", *last_t_s_, " s");
    }
    if (estimate.state == floors::FloorState::kOnFloor) {
      if (!estimate.floor) throw_error("FloorMapSet::update: an on-floor estimate at ", t_s, " s has no floor");
      if (estimate.transition && estimate.transition->to_floor != *estimate.floor) {
        throw_error("FloorMapSet::update: the transition at ", t_s, " s ends on floor ",
                    estimate.transition->to_floor, " but the estimate is on floor ", *estimate.floor);
      }
      if (!estimate.transition && !floors_.empty() && floors_.count(*estimate.floor) == 0) {
        throw_error("FloorMapSet::update: floor ", *estimate.floor, " appeared at ", t_s,
                    " s without a transition from a known floor (was the estimator reset?)");
      }
    }
    if (estimate.transition) {
      if (!pose) throw_error("FloorMapSet::update: the transition reported at ", t_s, " s comes without a pose");
      check_transition(*estimate.transition, t_s);
    }
    // Made (and checked) before anything changes: a failing maker leaves the set as it was.
    std::vector<std::pair<int, Grid>> made;
    if (estimate.transition) {
      make_missing(estimate.transition->from_floor, made);
      make_missing(estimate.transition->to_floor, made);
    }
    if (estimate.state == floors::FloorState::kOnFloor) make_missing(*estimate.floor, made);
    last_t_s_ = t_s;
    ++stats_.samples;
    if (pose) {
      history_.push(t_s, *pose);
    } else {
      ++stats_.samples_without_pose;
    }
    if (estimate.transition) take(*estimate.transition, made);
    state_ = estimate.state;
    current_.reset();
    if (state_ == floors::FloorState::kOnFloor) {
      if (floors_.count(*estimate.floor) == 0) add_made_floor(*estimate.floor, 0.0, made);  // the first floor
      current_ = estimate.floor;
    }
  }

  /// The transition BarometricFloorEstimator::finish() returned, if any,
  /// taken as update() takes one, at the last sample's time: the set is
  /// then on its to_floor. Tentative transitions are linked like others.
  /// \throw travkit::Error as update() for a bad transition, or when no
  ///        accepted sample came before.
  void finish(const std::optional<floors::FloorTransition>& last) {
    if (!last) return;
    if (!last_t_s_) travkit::detail::throw_error("FloorMapSet::finish: a transition before any sample");
    check_transition(*last, *last_t_s_);
    std::vector<std::pair<int, Grid>> made;
    make_missing(last->from_floor, made);
    make_missing(last->to_floor, made);
    take(*last, made);
    state_ = floors::FloorState::kOnFloor;
    current_ = last->to_floor;
  }

  /// Inserts a scan (insert_scan) into the current floor's grid; nullopt,
  /// counted, and nothing inserted when there is no current floor.
  /// \throw travkit::Error as insert_scan, and for a non-finite pose in any state.
  std::optional<InsertionStats> insert_scan(const LaserScan& scan, const Pose2& T_map_sensor,
                                            const InsertionParams& params = {}) {
    if (!is_finite(T_map_sensor)) travkit::detail::throw_error("FloorMapSet::insert_scan: T_map_sensor must be finite");
    Grid* grid = current_grid_or_refuse();
    if (!grid) return std::nullopt;
    ++stats_.scans_inserted;
    return mapping::insert_scan(*grid, scan, T_map_sensor, params);
  }

  /// Inserts a cloud's obstacle band (CloudBandInserter, any travkit cloud
  /// type) into the current floor's grid. T_map_sensor is in that floor's
  /// frame, z = 0 on its floor; nullopt as insert_scan.
  /// \throw travkit::Error for a non-finite pose in any state.
  template <class Cloud>
  std::optional<CloudInsertionStats> insert_cloud(const Cloud& cloud, const Pose3d& T_map_sensor) {
    if (!is_finite(T_map_sensor)) {
      travkit::detail::throw_error("FloorMapSet::insert_cloud: T_map_sensor has a non-finite entry");
    }
    Grid* grid = current_grid_or_refuse();
    if (!grid) return std::nullopt;
    ++stats_.clouds_inserted;
    return cloud_.insert(*grid, cloud, T_map_sensor);
  }

  /// A floor restored from files, with its grid.
  /// \throw travkit::Error when the id exists or the grid's geometry is
  ///        not the params' (resolution, size, origin), or height_m is not finite.
  void add_floor(int id, double height_m, Grid grid) {
    using travkit::detail::throw_error;
    if (floors_.count(id) != 0) throw_error("FloorMapSet::add_floor: floor ", id, " exists already");
    if (!std::isfinite(height_m)) throw_error("FloorMapSet::add_floor: floor ", id, " height must be finite");
    check_floor_geometry(grid, params_, id, "FloorMapSet::add_floor");
    floors_.emplace(id, Map{id, height_m, std::move(grid)});
  }

  /// A link restored from files.
  /// \throw travkit::Error when a floor is unknown, the floors are equal, a
  ///        pose or the height is not finite, or traversals is 0.
  void add_link(const FloorLink& link) {
    using travkit::detail::throw_error;
    if (floors_.count(link.floor_a) == 0 || floors_.count(link.floor_b) == 0) {
      throw_error("FloorMapSet::add_link: link ", link.floor_a, " - ", link.floor_b, " names an unknown floor");
    }
    if (link.floor_a == link.floor_b) throw_error("FloorMapSet::add_link: link from floor ", link.floor_a, " to itself");
    if (!is_finite(link.pose_a) || !is_finite(link.pose_b) || !std::isfinite(link.height_change_m)) {
      throw_error("FloorMapSet::add_link: link ", link.floor_a, " - ", link.floor_b, " has a non-finite value");
    }
    if (link.traversals == 0) throw_error("FloorMapSet::add_link: traversals must be >= 1");
    links_.restore(link);
  }

  /// The current floor: set while on a floor, none on stairs or unknown.
  [[nodiscard]] std::optional<int> current_floor() const noexcept { return current_; }
  [[nodiscard]] floors::FloorState state() const noexcept { return state_; }
  [[nodiscard]] const std::map<int, Map>& floors() const noexcept { return floors_; }
  /// The floor `id`, or nullptr when the set has not met it.
  [[nodiscard]] const Map* find_floor(int id) const noexcept {
    const auto it = floors_.find(id);
    return it == floors_.end() ? nullptr : &it->second;
  }
  [[nodiscard]] const std::vector<FloorLink>& links() const noexcept { return links_.links(); }
  /// Every link touching `floor`, with the end on it first.
  [[nodiscard]] std::vector<FloorLinkEnd> link_ends(int floor) const { return links_.ends_on(floor); }
  [[nodiscard]] const FloorMapSetParams& params() const noexcept { return params_; }
  [[nodiscard]] const FloorMapSetStats& stats() const noexcept { return stats_; }

 private:
  void check_transition(const floors::FloorTransition& e, double t_s) const {
    using travkit::detail::throw_error;
    if (e.to_floor == e.from_floor) {
      throw_error("FloorMapSet::update: the transition at ", t_s, " s goes from floor ", e.from_floor, " to itself");
    }
    if (!(std::isfinite(e.t_start_s) && e.t_start_s <= e.t_end_s && e.t_end_s <= t_s)) {
      throw_error("FloorMapSet::update: the transition reported at ", t_s, " s has t_start_s = ", e.t_start_s,
                  " and t_end_s = ", e.t_end_s, " (need t_start_s <= t_end_s <= the sample's time)");
    }
    const double departure = e.t_departure_s.value_or(e.t_start_s), arrival = e.t_arrival_s.value_or(e.t_end_s);
    if (!(std::isfinite(departure) && departure <= arrival && arrival <= e.t_end_s)) {
      throw_error("FloorMapSet::update: the transition reported at ", t_s, " s has t_departure_s = ", departure,
                  " and t_arrival_s = ", arrival, " (need t_departure_s <= t_arrival_s <= t_end_s)");
    }
    if (!std::isfinite(e.height_change_m)) throw_error("FloorMapSet::update: a transition's height must be finite");
    if (!floors_.empty() && floors_.count(e.from_floor) == 0 && floors_.count(e.to_floor) == 0) {
      throw_error("FloorMapSet::update: the transition at ", t_s, " s joins floors ", e.from_floor, " and ",
                  e.to_floor, ", neither of which the set has seen: their heights cannot be placed");
    }
  }

  void take(const floors::FloorTransition& e, std::vector<std::pair<int, Grid>>& made) {
    ++stats_.transitions;
    const Map* from = find_floor(e.from_floor);
    const Map* to = find_floor(e.to_floor);
    if (!from) {
      add_made_floor(e.from_floor, to ? to->height_m - e.height_change_m : 0.0, made);
      ++stats_.floors_without_visit;
      from = find_floor(e.from_floor);
    }
    if (!to) add_made_floor(e.to_floor, from->height_m + e.height_change_m, made);
    const std::optional<Pose2> left = pose_at(e.t_departure_s, e.t_start_s);
    const std::optional<Pose2> arrived = pose_at(e.t_arrival_s, e.t_end_s);
    if (e.after_gap || e.ended_by_gap || !left || !arrived) {
      ++stats_.transitions_not_linked;
      return;
    }
    const FloorTraversal trip{e.from_floor, e.to_floor, *left, *arrived, e.kind, e.t_start_s, e.t_end_s,
                              e.height_change_m};
    const FloorLinks::Added added = links_.add(trip, params_.link_merge_distance_m);
    ++(added.merged ? stats_.links_merged : stats_.links_created);
  }

  /// The pose at `instant`, else (no instant, or no pose within
  /// max_pose_age_s before it) at the sample time `sample_s`.
  [[nodiscard]] std::optional<Pose2> pose_at(const std::optional<double>& instant, double sample_s) const {
    if (instant) {
      if (std::optional<Pose2> pose = history_.at(*instant, params_.max_pose_age_s)) return pose;
    }
    return history_.at(sample_s, params_.max_pose_age_s);
  }

  /// Appends floor `id`'s new grid to `made` unless the set or `made` has it.
  void make_missing(int id, std::vector<std::pair<int, Grid>>& made) const {
    if (floors_.count(id) != 0) return;
    for (const auto& m : made) {
      if (m.first == id) return;
    }
    Grid grid = make_grid_(params_, id);
    check_floor_geometry(grid, params_, id, "FloorMapSet: the grid maker's");
    made.emplace_back(id, std::move(grid));
  }

  void add_made_floor(int id, double height_m, std::vector<std::pair<int, Grid>>& made) {
    for (auto& m : made) {
      if (m.first == id) {
        floors_.emplace(id, Map{id, height_m, std::move(m.second)});
        return;
      }
    }
  }

  Grid* current_grid_or_refuse() noexcept {
    if (!current_) {
      ++(state_ == floors::FloorState::kOnStairs ? stats_.refused_on_stairs : stats_.refused_unknown);
      return nullptr;
    }
    return &floors_.find(*current_)->second.grid;
  }

  FloorMapSetParams params_;
  FloorGridMaker<Grid> make_grid_;
  PoseHistory history_;
  CloudBandInserter cloud_;
  std::map<int, Map> floors_;
  FloorLinks links_;
  std::optional<int> current_;
  floors::FloorState state_ = floors::FloorState::kUnknown;
  std::optional<double> last_t_s_;
  FloorMapSetStats stats_;
};

/// The floor-map set of travkit's OccupancyGrid.
using FloorMapSet = BasicFloorMapSet<OccupancyGrid>;

}  // namespace travkit::mapping
