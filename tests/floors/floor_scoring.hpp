#pragma once
// Scores floor transitions against a simulated trace's ground truth: which
// true transitions were found, which reported ones are spurious, and whether
// every level kept one floor id (and every id one level).
#include <cmath>
#include <map>
#include <vector>

#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/sim/floors_trace_sim.hpp"

namespace floors_test {

struct Score {
  int truth = 0, found = 0, missed = 0, spurious = 0;
  bool ids_consistent = true;          ///< level -> id and id -> level are both functions
  double max_height_error_m = 0.0;     ///< over found transitions
  std::map<int, int> id_of_level;
};

/// A reported transition matches a true one when it ends between the true
/// start and `late_s` after the true end (the 10 s window and the LPF make
/// the detector late, never early), each truth matched at most once.
inline Score score(const travkit::sim::FloorsTrace& trace, const std::vector<travkit::floors::FloorTransition>& events,
                   double late_s = 30.0) {
  Score s;
  std::vector<bool> used(events.size(), false);
  std::map<int, int> level_of_id;
  const auto bind = [&](int level, int id) {
    const auto [it, fresh] = s.id_of_level.emplace(level, id);
    if (!fresh && it->second != id) s.ids_consistent = false;
    const auto [jt, fresh_id] = level_of_id.emplace(id, level);
    if (!fresh_id && jt->second != level) s.ids_consistent = false;
  };
  for (const auto& truth : trace.transitions) {
    if (truth.kind != travkit::sim::MoveKind::kStairs) continue;
    ++s.truth;
    bool found = false;
    for (std::size_t k = 0; k < events.size() && !found; ++k) {
      if (used[k] || events[k].t_end_s < truth.t_start_s || events[k].t_end_s > truth.t_end_s + late_s) continue;
      used[k] = found = true;
      bind(truth.from_level, events[k].from_floor);
      bind(truth.to_level, events[k].to_floor);
      s.max_height_error_m = std::max(s.max_height_error_m, std::abs(events[k].height_change_m - truth.height_m));
    }
    ++(found ? s.found : s.missed);
  }
  for (bool u : used) s.spurious += u ? 0 : 1;
  return s;
}

/// Runs `estimator` over the trace's pressure and keeps every transition.
inline std::vector<travkit::floors::FloorTransition> run(travkit::floors::BarometricFloorEstimator& estimator,
                                                         const std::vector<travkit::sim::TimedValue>& pressure) {
  std::vector<travkit::floors::FloorTransition> events;
  for (const auto& sample : pressure) {
    const auto estimate = estimator.update(sample.t_s, sample.value);
    if (estimate.transition) events.push_back(*estimate.transition);
  }
  return events;
}

}  // namespace floors_test
