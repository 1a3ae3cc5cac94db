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
///
/// Two pairs of times. t_start_s and t_end_s are what the estimator's
/// rules saw: the last sample whose 0.1 Hz low-passed pressure was on the
/// old level, and the first of the plateau that ended the change. Both
/// trail the motion: the low-pass lags, its output needs a while to leave
/// a band and to settle into the next, and a plateau that restarts (one
/// sample outside its range) starts late. t_departure_s and t_arrival_s
/// undo that with a model of the filter, for placing the change in space.
///
/// The model: the height changes at a constant speed v from t0 to t1 (a
/// pressure ramp; v is the change between the two levels over t1 - t0,
/// found by a few fixed-point steps from t_end_s - t_start_s). A first-order
/// low-pass of time constant tau (1 / (2 pi cutoff)) leaves a band b around
/// the old level D after t0, D - tau (1 - exp(-D / tau)) = b / v, and
/// settles within b of the new one tau ln(v tau / b) after t1 (at once when
/// v tau <= b); see ramp_response.hpp. So t0 is the first sample off the
/// old level's band minus D, and t1 is the moment the filtered pressure
/// came within b of the new level to stay within 2 b, minus the settling
/// delay. The first off-band sample, not t_start_s, because the filter
/// takes each sample as held since the one before and so runs half a
/// sample ahead of the continuous model, while the first sample beyond the
/// band comes on average half a sample after the crossing: the two cancel.
/// For the same reason the settled moment is a sample's time, not
/// interpolated. Filter and band are those of the rule that ended the
/// change: the fast low-pass and its band for a ride ended on the fast
/// plateau, else the slow ones (the level band of the estimator's step).
/// Nothing in the model depends on the sample rate or the noise, which
/// only widen the band; the times are good to about a sample period plus
/// the band's width over the speed. A climb with landings is a ramp at its
/// mean speed, so the flights' own speed is underestimated (D a little too
/// long, the settling a little too short).
///
/// Fallbacks and bounds: after a gap (after_gap) they are t_start_s and
/// t_end_s (the motion was not seen; the filters restarted after the gap,
/// so there is no lag to undo). A turn (a change of direction between
/// floors, arrived at its extreme) arrives at t_end_s, the extreme, since
/// the pressure did not settle there. When the settling began before the
/// oldest low-passed sample the estimator kept (TransitionHistory, the last
/// 2 * stairs_stop_max_s at 10 Hz), t_arrival_s is t_end_s minus the
/// settling delay. The departure is then clamped to no earlier than the
/// arrival on the old floor and no later than t_start_s, the arrival to no
/// earlier than t_start_s (a ramp shorter than D is a step to the filter,
/// and its end cannot be resolved) and no later than t_end_s.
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
  // Last, so brace-initialisers of the fields above stay valid.
  /// [s] when the height began to change (see above): in [the arrival on
  /// the old floor, t_start_s]. Always set by BarometricFloorEstimator; a
  /// transition made elsewhere may leave it empty (FloorMapSet then uses
  /// t_start_s).
  std::optional<double> t_departure_s = std::nullopt;
  /// [s] when the height stopped changing: in [t_start_s, t_end_s]. Set and
  /// used as t_departure_s (FloorMapSet falls back to t_end_s).
  std::optional<double> t_arrival_s = std::nullopt;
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
