#pragma once
// AMCL across the floors of a building: one filter per floor's map, the
// floor events of the barometric floor estimator switching between them,
// and each arrival started around the end of the link the robot came
// through (or globally on the new floor when no link is known).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/floors/floor_estimate.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/amcl_params.hpp"
#include "travkit/localization/floor_localization_status.hpp"
#include "travkit/localization/floor_map_source.hpp"
#include "travkit/localization/multi_floor_amcl_params.hpp"
#include "travkit/mapping/pose_history.hpp"

namespace travkit::localization {

/// Localisation on the floor the barometer says the robot is on.
///
/// One BasicAmcl per floor, built from that floor's grid the first time the
/// robot is on it and kept: the likelihood field and the list of free cells
/// cost a distance transform of the whole grid (12 ns a cell, 8 ms for
/// FloorMapSet's 800 x 800 cells), which an arrival should not pay again,
/// and AMCL has no way to change its map. The floor's grid is read then and
/// not later: a grid still being mapped is seen as it was at the first visit.
///
/// Feed update() odometry and scans as Amcl::update, and update_floor()
/// every FloorEstimate of BarometricFloorEstimator (or take_transition() a
/// FloorTransition alone):
/// - kOnStairs: between floors. Scans are not fused (a stairwell is in no
///   floor's map); odometry keeps being read, so pose() is dead reckoning
///   from the last estimate and the walk since the arrival can be added;
/// - a transition from F to G (F != G): the filter of G's map takes over.
///   If the source has a link between F and G whose end on F lies within
///   max_link_distance_m of the pose the robot left F from (the nearest
///   such), G's particles are drawn around that link's end on G (the pose
///   at the transition's t_arrival_s) with the covariance of
///   MultiFloorAmclParams, and the scans kept since then are replayed
///   through G's filter (without any, the end is moved on by the odometry
///   since then): FloorEntry::kAtLink. Otherwise (no link, a
///   transition after or cut by a gap, one from another floor than the
///   filter was on, or the first floor event before any initialisation)
///   they are spread over G's free space: FloorEntry::kGlobalNoLink;
/// - a floor with no map (find_floor gives none, or its grid has no free
///   cell) is FloorPhase::kNoMap: nothing is fused, pose() dead-reckons,
///   and the next transition off it starts as above;
/// - on-floor estimates on the floor left again (the estimator reports no
///   event for a climb that returned): the filter there continues, the
///   motion between floors applied as one odometry increment; on another
///   floor without a transition: a global start there; kUnknown: no change.
///
/// `FloorMaps` meets the FloorMapSource concept (floor_map_source.hpp); the
/// localiser keeps a reference to it, so it must outlive the localiser.
template <class FloorMaps, class Engine = std::mt19937_64>
class BasicMultiFloorAmcl {
  static_assert(is_floor_map_source_v<FloorMaps>,
                "FloorMaps must have find_floor(int) giving a pointer to a floor with a Grid `grid`");

 public:
  using Filter = BasicAmcl<Engine>;

  /// Each floor's filter is seeded from `seed` and the floor id.
  /// \throw travkit::Error when amcl or params fail validate().
  BasicMultiFloorAmcl(const FloorMaps& maps, const AmclParams& amcl, const MultiFloorAmclParams& params,
                      std::uint64_t seed)
      : maps_(maps), amcl_((amcl.validate(), amcl)), params_((params.validate(), params)), seed_(seed),
        odometry_(params.odometry_history_s, params.max_odometry_poses) {}

  /// Starts on `floor` from N(mean, covariance) (Amcl::initialize).
  /// \throw travkit::Error when the floor has no usable map, or as Amcl::initialize.
  void initialize(int floor, const Pose2& mean, const Eigen::Matrix3d& covariance) {
    require_filter(floor, "MultiFloorAmcl::initialize").initialize(mean, covariance);
    enter(floor, FloorEntry::kGivenPose, std::nullopt);
  }

  /// Starts over the free space of `floor` (Amcl::initialize_global).
  /// \throw travkit::Error when the floor has no usable map.
  void initialize_global(int floor) {
    require_filter(floor, "MultiFloorAmcl::initialize_global").initialize_global();
    enter(floor, FloorEntry::kGivenGlobal, std::nullopt);
  }

  /// One estimate of the floor estimator; estimates of rejected samples are
  /// counted and ignored.
  /// \throw travkit::Error as take_transition() for its transition, or when
  ///        the estimate's floor is not its transition's to_floor.
  void update_floor(const floors::FloorEstimate& estimate) {
    if (!floors::is_accepted(estimate.status)) {
      ++stats_.floor_estimates_ignored;
      return;
    }
    if (estimate.transition) {
      if (estimate.floor && *estimate.floor != estimate.transition->to_floor) {
        travkit::detail::throw_error("MultiFloorAmcl::update_floor: the transition ends on floor ",
                                     estimate.transition->to_floor, " but the estimate is on floor ", *estimate.floor);
      }
      take_transition(*estimate.transition);
    } else if (estimate.state == floors::FloorState::kOnStairs) {
      leave_floor();
    } else if (estimate.state == floors::FloorState::kOnFloor && estimate.floor) {
      on_floor(*estimate.floor);
    }
    ++stats_.floor_estimates;
  }

  /// A change of floor, as in update_floor().
  /// \throw travkit::Error when to_floor == from_floor (the estimator never
  ///        reports one; nothing is changed), or as Amcl::initialize for a
  ///        link end more than a map size off the floor's map (a broken
  ///        map source).
  void take_transition(const floors::FloorTransition& transition) {
    if (transition.to_floor == transition.from_floor) {
      travkit::detail::throw_error("MultiFloorAmcl::take_transition: a transition from floor ", transition.from_floor,
                                   " to itself");
    }
    if (phase_ == FloorPhase::kOnFloor || phase_ == FloorPhase::kNoMap) leave_floor();
    const bool from_here = phase_ == FloorPhase::kBetweenFloors && floor_ == transition.from_floor;
    const bool gap = transition.after_gap || transition.ended_by_gap;
    std::optional<LinkArrival> link;
    if (from_here && !gap) {
      link = nearest_link_arrival(maps_, transition.from_floor, transition.to_floor, left_from_,
                                  params_.max_link_distance_m);
    }
    if (phase_ != FloorPhase::kNotInitialized && !from_here) ++stats_.transitions_from_other_floor;
    if (gap) ++stats_.transitions_after_gap;
    // The link's arrival end is FloorMapSet's pose at the estimated end of
    // the climb (t_arrival_s), so the replay starts there.
    arrive(transition.to_floor, link, transition.t_arrival_s.value_or(transition.t_end_s));
  }

  /// One odometry pose and scan (Amcl::update). On a floor with a map they
  /// go to its filter; between floors and on a floor without a map the
  /// scan is counted and dropped and a finite odometry pose kept.
  /// Returns true when the filter ran; never throws for its data.
  bool update(const Pose2& odometry, const LaserScan& scan, const Pose2& T_base_sensor) {
    const bool finite = is_finite(odometry);
    if (phase_ != FloorPhase::kOnFloor) {
      if (phase_ == FloorPhase::kBetweenFloors) ++stats_.scans_between_floors;
      if (phase_ == FloorPhase::kNoMap) ++stats_.scans_without_map;
      if (!finite) return false;
      if (phase_ == FloorPhase::kBetweenFloors && std::isfinite(scan.stamp) &&
          (odometry_.empty() || scan.stamp > last_odometry_stamp_)) {
        odometry_.push(scan.stamp, odometry);
        last_odometry_stamp_ = scan.stamp;
        keep_for_replay(odometry, scan, T_base_sensor);
      }
      note_odometry(odometry);
      return false;
    }
    Filter& filter = *current_;
    const bool ran = filter.update(odometry, scan, T_base_sensor);
    status_.amcl = filter.last_status();
    status_.state = filter.state();
    if (finite && filter.last_status() != AmclStatus::kOdometryRejected) note_odometry(odometry);
    if (ran || filter.last_status() == AmclStatus::kOdometryJump) estimate_odometry_ = odometry;
    if (ran) ++status_.updates_on_floor;
    return ran;
  }

  /// The best planar pose in the shared map frame: the current filter's
  /// estimate moved on by the odometry since its last run; between floors
  /// and without a map, the last estimate moved on by the odometry since
  /// (from the origin when the first event put the robot on a floor
  /// without a map, before any initialisation).
  [[nodiscard]] Pose2 pose() const noexcept {
    const Pose2& estimate = phase_ == FloorPhase::kOnFloor ? current_->estimate().pose : estimate_.pose;
    if (!estimate_odometry_ || !last_odometry_) return estimate;
    return estimate * (estimate_odometry_->inverse() * *last_odometry_);
  }

  [[nodiscard]] const FloorLocalizationStatus& status() const noexcept { return status_; }
  [[nodiscard]] FloorPhase phase() const noexcept { return phase_; }
  /// The floor the robot is on (FloorPhase kOnFloor or kNoMap); none between floors.
  [[nodiscard]] std::optional<int> current_floor() const noexcept {
    return phase_ == FloorPhase::kOnFloor || phase_ == FloorPhase::kNoMap ? floor_ : std::nullopt;
  }
  /// The filter in use (FloorPhase::kOnFloor), else nullptr.
  [[nodiscard]] const Filter* filter() const noexcept { return phase_ == FloorPhase::kOnFloor ? current_ : nullptr; }
  /// The filter built for `floor`, nullptr when none was.
  [[nodiscard]] const Filter* floor_filter(int floor) const noexcept {
    const auto it = filters_.find(floor);
    return it == filters_.end() ? nullptr : &it->second;
  }
  [[nodiscard]] const MultiFloorAmclStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const MultiFloorAmclParams& params() const noexcept { return params_; }

 private:
  /// The filter of `floor`, built on first use; nullptr when the floor has
  /// no map or its grid no free cell (not kept: a later visit looks again).
  Filter* filter_for(int floor) {
    const auto it = filters_.find(floor);
    if (it != filters_.end()) return &it->second;
    const auto found = maps_.find_floor(floor);
    if (!found) return nullptr;
    const std::uint64_t seed = seed_ ^ (0x9E3779B97F4A7C15ull * (std::uint64_t(std::uint32_t(floor)) + 1));
    const auto built = filters_.try_emplace(floor, found->grid, amcl_, seed).first;
    ++stats_.floor_maps_built;
    if (built->second.free_cell_count() == 0) {
      filters_.erase(built);
      return nullptr;
    }
    return &built->second;
  }

  Filter& require_filter(int floor, const char* who) {
    Filter* filter = filter_for(floor);
    if (!filter) travkit::detail::throw_error(who, ": floor ", floor, " has no map with a free cell");
    return *filter;
  }

  /// The filter of `floor` has just been started.
  void enter(int floor, FloorEntry entry, std::optional<std::size_t> link) {
    current_ = &filters_.find(floor)->second;
    phase_ = FloorPhase::kOnFloor;
    floor_ = floor;
    estimate_ = current_->estimate();
    estimate_odometry_ = last_odometry_;  // the particles are where the robot is now
    status_ = {phase_, floor, entry, link, 0, AmclStatus::kNotInitialized, current_->state()};
    odometry_.clear();
    clear_replay();
  }

  void leave_floor() {
    if (phase_ != FloorPhase::kOnFloor && phase_ != FloorPhase::kNoMap) return;
    if (phase_ == FloorPhase::kOnFloor) estimate_ = current_->estimate();
    left_from_ = pose();
    status_before_ = status_;
    phase_ = FloorPhase::kBetweenFloors;
    status_ = {phase_, floor_, FloorEntry::kNone, std::nullopt, 0, status_.amcl, LocalizationState::kNotInitialized};
    odometry_.clear();
    clear_replay();
  }

  void on_floor(int floor) {
    if (phase_ == FloorPhase::kNotInitialized) return;
    if (floor_ != floor) {
      ++stats_.floor_changes_without_transition;
      if (phase_ != FloorPhase::kBetweenFloors) leave_floor();
      arrive(floor, std::nullopt, 0.0);
      return;
    }
    if (phase_ != FloorPhase::kBetweenFloors) return;
    ++stats_.returns_to_same_floor;  // the filter there carries on, the motion since as one increment
    status_ = status_before_;
    phase_ = status_.phase;
  }

  void arrive(int floor, const std::optional<LinkArrival>& link, double t_arrival_s) {
    ++stats_.transitions;
    Filter* filter = filter_for(floor);
    if (!filter) {
      ++stats_.arrivals_without_map;
      estimate_.pose = pose();  // dead reckoning goes on from here
      estimate_odometry_ = last_odometry_;
      phase_ = FloorPhase::kNoMap;
      floor_ = floor;
      status_ = {phase_, floor, FloorEntry::kNone, std::nullopt, 0, status_.amcl, LocalizationState::kNotInitialized};
      odometry_.clear();
      clear_replay();
      return;
    }
    if (link) {
      const double xy = params_.link_std_xy_m * params_.link_std_xy_m;
      const double yaw = params_.link_std_yaw_rad * params_.link_std_yaw_rad;
      const Eigen::Matrix3d spread = Eigen::Vector3d(xy, xy, yaw).asDiagonal();
      if (!replay_from(*filter, link->arrival, spread, t_arrival_s)) {
        Pose2 mean = link->arrival;
        const std::optional<Pose2> then = odometry_.at(t_arrival_s, params_.max_odometry_age_s);
        if (then && last_odometry_) {
          mean = mean * (then->inverse() * *last_odometry_);
          ++stats_.arrivals_moved_by_odometry;
        }
        filter->initialize(mean, spread);
      }
      ++stats_.inits_at_link;
      enter(floor, FloorEntry::kAtLink, link->link);
    } else {
      filter->initialize_global();
      ++stats_.inits_global;
      enter(floor, FloorEntry::kGlobalNoLink, std::nullopt);
    }
  }

  void note_odometry(const Pose2& odometry) noexcept { last_odometry_ = odometry; }

  /// One scan between floors into the replay ring (the oldest overwritten).
  void keep_for_replay(const Pose2& odometry, const LaserScan& scan, const Pose2& T_base_sensor) {
    const std::size_t capacity = params_.max_replay_scans;
    if (capacity == 0) return;
    if (replay_.size() < capacity) replay_.emplace_back();
    ReplayScan& slot = replay_[(replay_first_ + replay_count_) % replay_.size()];
    slot.odometry = odometry;
    slot.T_base_sensor = T_base_sensor;
    slot.scan = scan;  // reuses the slot's buffers once it has held a scan
    if (replay_count_ < replay_.size()) {
      ++replay_count_;
    } else {
      replay_first_ = (replay_first_ + 1) % replay_.size();  // full: the oldest goes
    }
  }

  /// Starts `filter` around `arrival` (the pose at t_arrival_s) and replays
  /// the scans kept since then through it, so it has tracked the walk since
  /// the landing with the new floor's map by the time the event came.
  /// False, with the filter untouched, when none was kept from then on.
  bool replay_from(Filter& filter, const Pose2& arrival, const Eigen::Matrix3d& spread, double t_arrival_s) {
    std::size_t first = 0;
    while (first < replay_count_ && !(replay_at(first).scan.stamp >= t_arrival_s)) ++first;
    const bool usable = first < replay_count_ &&
                        replay_at(first).scan.stamp - t_arrival_s <= std::max(params_.max_odometry_age_s, 0.0) + 1.0;
    if (!usable) return false;
    filter.initialize(arrival, spread);  // the first replayed odometry is the particles' reference
    for (std::size_t k = first; k < replay_count_; ++k) {
      const ReplayScan& r = replay_at(k);
      filter.update(r.odometry, r.scan, r.T_base_sensor);
    }
    stats_.scans_replayed += replay_count_ - first;
    ++stats_.arrivals_replayed;
    return true;
  }

  const auto& replay_at(std::size_t k) const noexcept { return replay_[(replay_first_ + k) % replay_.size()]; }
  void clear_replay() noexcept { replay_first_ = replay_count_ = 0; }

  const FloorMaps& maps_;
  AmclParams amcl_;
  MultiFloorAmclParams params_;
  std::uint64_t seed_;
  std::map<int, Filter> filters_;
  Filter* current_ = nullptr;
  FloorPhase phase_ = FloorPhase::kNotInitialized;
  std::optional<int> floor_;
  Pose2Estimate estimate_{0.0, Pose2{}, Eigen::Matrix3d::Zero()};  ///< the last estimate of the floor left
  std::optional<Pose2> estimate_odometry_;  ///< the odometry pose estimate_ belongs to
  std::optional<Pose2> last_odometry_;      ///< the last finite odometry pose given
  Pose2 left_from_;                         ///< pose() when the robot left its floor
  mapping::PoseHistory odometry_;           ///< odometry by scan stamp, between floors
  double last_odometry_stamp_ = 0.0;
  /// Scans between floors, for replay_from(): a ring of max_replay_scans.
  struct ReplayScan {
    Pose2 odometry, T_base_sensor;
    LaserScan scan;
  };
  std::vector<ReplayScan> replay_;
  std::size_t replay_first_ = 0, replay_count_ = 0;
  FloorLocalizationStatus status_;
  FloorLocalizationStatus status_before_;  ///< status_ when the robot left its floor
  MultiFloorAmclStats stats_;
};

/// The multi-floor localiser over a FloorMapSet (or any FloorMapSource)
/// with AMCL's seeded std::mt19937_64.
template <class FloorMaps>
using MultiFloorAmcl = BasicMultiFloorAmcl<FloorMaps, std::mt19937_64>;

}  // namespace travkit::localization
