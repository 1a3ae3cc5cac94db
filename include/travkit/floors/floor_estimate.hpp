#pragma once
// What the barometric floor estimator reports per sample: its state, the
// current floor, the changes of floor it found, and its counts. Kept apart
// from the estimator so consumers of floor events need not see how they are
// found.
#include <cstddef>
#include <optional>

#include "travkit/floors/sample_guard.hpp"

namespace travkit::floors {

/// The state of Algorithm 1, plus the warm-up before it can tell.
enum class FloorState {
  kUnknown,   ///< no level held long enough yet (start, or after a long gap or a stuck sensor): no floor
  kOnFloor,   ///< on a floor, `floor` is set
  kOnStairs,  ///< between floors (stairs or an elevator: the kind is known when the transition ends), no floor
};

/// How a change of floor was made, from the barometer's vertical speed.
enum class TransitionKind {
  kStairs,    ///< slower than an elevator ride (see FloorEstimatorParams::ride_speed_mps)
  kElevator,  ///< fast and sustained: an elevator ride
};

/// A change of floor, reported on the sample that ends it (or by finish()).
struct FloorTransition {
  double t_start_s = 0.0;        ///< [s] the last sample on the old floor's level (after a gap: the last before it)
  double t_end_s = 0.0;          ///< [s] the first sample on the new floor's level
  int from_floor = 0;            ///< floor id before
  int to_floor = 0;              ///< floor id after; never equal to from_floor
  bool new_floor = false;        ///< true: to_floor was created by this transition (NewGM); false: a revisit
  bool after_gap = false;        ///< the data had a gap or a stuck sensor in between: the cause is unknown
  double height_change_m = 0.0;  ///< [m] up is positive: hypsometric height between the two floors' means
  TransitionKind kind = TransitionKind::kStairs;
  double peak_speed_mps = 0.0;     ///< [m/s] fastest vertical speed over FloorEstimatorParams::speed_span_s
  double average_speed_mps = 0.0;  ///< [m/s] |height_change_m| / (t_end_s - t_start_s)
  /// The data ended (finish()) or broke off (a gap longer than max_gap_s)
  /// before the new level had held for the stop time: to_floor and the
  /// height are where the pressure was last, and the user may still have
  /// been moving.
  bool tentative = false;
  bool ended_by_gap = false;   ///< tentative because a gap longer than max_gap_s cut it off
  double longest_gap_s = 0.0;  ///< [s] the longest silence bridged inside the transition
};

/// The estimator's answer for one sample.
struct FloorEstimate {
  SampleStatus status = SampleStatus::kAccepted;  ///< what was done with the sample (see SampleStatus)
  FloorState state = FloorState::kUnknown;        ///< after this sample
  std::optional<int> floor;                       ///< current floor id; none on stairs or while unknown
  double filtered_pa = 0.0;                       ///< [Pa] p_filt, the low-passed pressure; NaN before any sample
  double variance_pa2 = 0.0;                      ///< [Pa^2] variance of the 10 s window
  std::optional<FloorTransition> transition;      ///< set on the sample that ends a change of floor
};

/// Counts since construction or reset().
struct FloorEstimatorStats {
  std::size_t accepted = 0, rejected_not_finite = 0, rejected_out_of_range = 0, rejected_time = 0, stuck = 0;
  std::size_t gaps = 0;                   ///< restarts after a gap or a stuck sensor
  std::size_t transitions = 0;            ///< FloorTransition events reported
  std::size_t returns_to_same_floor = 0;  ///< stairs episodes that ended on the floor they began on (no event)
  std::size_t slow_changes = 0;           ///< level changes slower than min_transition_speed_mps, taken as drift
  std::size_t floors_refused = 0;         ///< new floors not created because max_floors were kept
};

}  // namespace travkit::floors
