#pragma once
// Floor estimates as BarometricFloorEstimator reports them, built by hand
// for the tests of the blocks that consume them (floor-map set, its files,
// multi-floor AMCL, floor frontiers).
#include "travkit/floors/floor_estimate.hpp"

namespace test_floors {

inline travkit::floors::FloorEstimate on_floor(int floor) {
  travkit::floors::FloorEstimate e;
  e.state = travkit::floors::FloorState::kOnFloor;
  e.floor = floor;
  return e;
}

inline travkit::floors::FloorEstimate on_stairs() {
  travkit::floors::FloorEstimate e;
  e.state = travkit::floors::FloorState::kOnStairs;
  return e;
}

/// The estimate of the sample that ends a change of floor, as the estimator
/// reports it: already on the new floor, carrying the transition.
inline travkit::floors::FloorEstimate arrival(
    int from, int to, double t_start_s, double t_end_s, double height_m,
    travkit::floors::TransitionKind kind = travkit::floors::TransitionKind::kStairs) {
  travkit::floors::FloorEstimate e = on_floor(to);
  travkit::floors::FloorTransition tr;
  tr.from_floor = from;
  tr.to_floor = to;
  tr.t_start_s = t_start_s;
  tr.t_end_s = t_end_s;
  tr.height_change_m = height_m;
  tr.kind = kind;
  e.transition = tr;
  return e;
}

}  // namespace test_floors
