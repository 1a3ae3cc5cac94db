#pragma once
// Scores what the floor detectors report against a simulated trace's ground
// truth: which true changes of floor were found, which reports are
// spurious, how far off the heights are, and whether the barometric floor
// ids stayed tied to the levels. Tests and soak runs share these rules, so a
// figure means the same thing in both.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

#include "travkit/floors/elevator_ride.hpp"
#include "travkit/floors/floor_estimate.hpp"
#include "travkit/sim/floors_trace_sim.hpp"

namespace travkit::sim {

/// Which true changes of floor the barometric estimator answers for. It
/// sees every change of height, so an elevator ride is a transition to it
/// too; scoring it on stairs alone counts those as spurious.
enum class FloorTruth { kStairsOnly, kStairsAndElevator };

struct FloorTransitionScore {
  int truth = 0, found = 0, missed = 0, spurious = 0;
  /// Over the found transitions, level -> id and id -> level are both functions.
  bool ids_consistent = true;
  double max_height_error_m = 0.0;  ///< [m] over found transitions
  std::map<int, int> id_of_level;   ///< the floor id first bound to each true level
  /// For each truth transition (in order, all of them), the index of the
  /// event that matched it, or -1 (missed, or not asked for).
  std::vector<int> event_of_truth;
};

struct ElevatorRideScore {
  int truth = 0, found = 0, missed = 0, spurious = 0;
  double max_height_error_m = 0.0;      ///< [m] over found rides
  double max_height_error_ratio = 0.0;  ///< |height error| / |true height|, over found rides
  double max_time_error_s = 0.0;        ///< [s] the larger of the start and end errors, over found rides
};

/// A reported transition matches a true one when it ends between the true
/// start and `late_s` [s] after the true end: the estimator's 10 s window,
/// its low-pass and the quiet time it waits for make it late, never early.
/// Truths are taken in order, each gets the first unused event that fits,
/// and an event serves one truth at most.
[[nodiscard]] inline FloorTransitionScore score_floor_transitions(const std::vector<TruthTransition>& truth,
                                                                  const std::vector<floors::FloorTransition>& events,
                                                                  FloorTruth which = FloorTruth::kStairsOnly,
                                                                  double late_s = 30.0) {
  FloorTransitionScore s;
  std::vector<bool> used(events.size(), false);
  std::map<int, int> level_of_id;
  const auto bind = [&](int level, int id) {
    const auto [it, fresh] = s.id_of_level.emplace(level, id);
    if (!fresh && it->second != id) s.ids_consistent = false;
    const auto [jt, fresh_id] = level_of_id.emplace(id, level);
    if (!fresh_id && jt->second != level) s.ids_consistent = false;
  };
  s.event_of_truth.assign(truth.size(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const TruthTransition& t = truth[i];
    if (t.kind == MoveKind::kElevator && which == FloorTruth::kStairsOnly) continue;
    ++s.truth;
    bool found = false;
    for (std::size_t k = 0; k < events.size() && !found; ++k) {
      if (used[k] || events[k].t_end_s < t.t_start_s || events[k].t_end_s > t.t_end_s + late_s) continue;
      used[k] = found = true;
      s.event_of_truth[i] = static_cast<int>(k);
      bind(t.from_level, events[k].from_floor);
      bind(t.to_level, events[k].to_floor);
      s.max_height_error_m = std::max(s.max_height_error_m, std::abs(events[k].height_change_m - t.height_m));
    }
    ++(found ? s.found : s.missed);
  }
  s.spurious = static_cast<int>(std::count(used.begin(), used.end(), false));
  return s;
}

[[nodiscard]] inline FloorTransitionScore score_floor_transitions(const FloorsTrace& trace,
                                                                  const std::vector<floors::FloorTransition>& events,
                                                                  FloorTruth which = FloorTruth::kStairsOnly,
                                                                  double late_s = 30.0) {
  return score_floor_transitions(trace.transitions, events, which, late_s);
}

/// A ride matches a true elevator ride when their time spans overlap,
/// each widened by `slack_s` [s]; truths in order, first unused ride, one
/// truth per ride. A ride over stairs or a floor is spurious.
[[nodiscard]] inline ElevatorRideScore score_elevator_rides(const std::vector<TruthTransition>& truth,
                                                            const std::vector<floors::ElevatorRide>& rides,
                                                            double slack_s = 0.0) {
  ElevatorRideScore s;
  std::vector<bool> used(rides.size(), false);
  for (const TruthTransition& t : truth) {
    if (t.kind != MoveKind::kElevator) continue;
    ++s.truth;
    bool found = false;
    for (std::size_t k = 0; k < rides.size() && !found; ++k) {
      const floors::ElevatorRide& r = rides[k];
      if (used[k] || r.t_end_s < t.t_start_s - slack_s || r.t_start_s > t.t_end_s + slack_s) continue;
      used[k] = found = true;
      const double error = std::abs(r.height_m - t.height_m);
      s.max_height_error_m = std::max(s.max_height_error_m, error);
      s.max_height_error_ratio = std::max(s.max_height_error_ratio, error / std::abs(t.height_m));
      s.max_time_error_s =
          std::max({s.max_time_error_s, std::abs(r.t_start_s - t.t_start_s), std::abs(r.t_end_s - t.t_end_s)});
    }
    ++(found ? s.found : s.missed);
  }
  s.spurious = static_cast<int>(std::count(used.begin(), used.end(), false));
  return s;
}

[[nodiscard]] inline ElevatorRideScore score_elevator_rides(const FloorsTrace& trace,
                                                            const std::vector<floors::ElevatorRide>& rides,
                                                            double slack_s = 0.0) {
  return score_elevator_rides(trace.transitions, rides, slack_s);
}

}  // namespace travkit::sim
