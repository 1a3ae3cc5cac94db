#include "travkit/sim/floors_trace_scoring.hpp"

#include <catch2/catch.hpp>

#include <vector>

using travkit::floors::ElevatorRide;
using travkit::floors::FloorTransition;
using travkit::sim::FloorTruth;
using travkit::sim::MoveKind;
using travkit::sim::score_elevator_rides;
using travkit::sim::score_floor_transitions;
using travkit::sim::TruthTransition;

namespace {

/// Stairs 0 -> 1 over [100, 130] s, an elevator 1 -> 3 over [300, 310] s,
/// stairs 3 -> 0 over [500, 560] s; 3.5 m storeys.
std::vector<TruthTransition> truth() {
  return {{100.0, 130.0, MoveKind::kStairs, 0, 1, 3.5},
          {300.0, 310.0, MoveKind::kElevator, 1, 3, 7.0},
          {500.0, 560.0, MoveKind::kStairs, 3, 0, -10.5}};
}

FloorTransition event(double t_start_s, double t_end_s, int from, int to, double height_m) {
  return {t_start_s, t_end_s, from, to, false, false, height_m};
}

ElevatorRide ride(double t_start_s, double t_end_s, double height_m) { return {t_start_s, t_end_s, height_m, {}}; }

}  // namespace

TEST_CASE("floor scoring: events inside their windows are found, with their height error", "[sim][floors][scoring]") {
  const std::vector<FloorTransition> events = {event(104.0, 140.0, 0, 1, 3.8), event(502.0, 575.0, 2, 0, -10.0)};
  const auto s = score_floor_transitions(truth(), events);
  CHECK(s.truth == 2);  // stairs only: the elevator is not asked for
  CHECK(s.found == 2);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.max_height_error_m == Approx(0.5));
  CHECK(s.ids_consistent);
  CHECK(s.id_of_level.at(0) == 0);
  CHECK(s.id_of_level.at(3) == 2);
}

TEST_CASE("floor scoring: a late event counts up to late_s after the true end, not beyond", "[sim][floors][scoring]") {
  const std::vector<FloorTransition> late = {event(120.0, 159.0, 0, 1, 3.5)};  // 29 s after the end
  CHECK(score_floor_transitions(truth(), late).found == 1);
  const auto beyond = score_floor_transitions(truth(), {event(120.0, 161.0, 0, 1, 3.5)});
  CHECK(beyond.found == 0);
  CHECK(beyond.missed == 2);
  CHECK(beyond.spurious == 1);
  // A wider window takes it.
  CHECK(score_floor_transitions(truth(), {event(120.0, 161.0, 0, 1, 3.5)}, FloorTruth::kStairsOnly, 40.0).found == 1);
}

TEST_CASE("floor scoring: an event that ends before the truth starts is not matched", "[sim][floors][scoring]") {
  const auto s = score_floor_transitions(truth(), {event(80.0, 99.0, 0, 1, 3.5)});
  CHECK(s.found == 0);
  CHECK(s.missed == 2);
  CHECK(s.spurious == 1);
  CHECK(s.id_of_level.empty());
}

TEST_CASE("floor scoring: a second event for one truth is spurious", "[sim][floors][scoring]") {
  const std::vector<FloorTransition> events = {event(101.0, 125.0, 0, 1, 3.5), event(126.0, 150.0, 1, 2, 3.5),
                                               event(505.0, 570.0, 2, 0, -10.5)};
  const auto s = score_floor_transitions(truth(), events);
  CHECK(s.found == 2);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 1);
  CHECK(s.max_height_error_m == Approx(0.0));
}

TEST_CASE("floor scoring: one event serves one truth at most", "[sim][floors][scoring]") {
  // Two quick climbs whose windows overlap, and a single event inside both.
  const std::vector<TruthTransition> climbs = {{100.0, 120.0, MoveKind::kStairs, 0, 1, 3.5},
                                               {130.0, 150.0, MoveKind::kStairs, 1, 2, 3.5}};
  const auto s = score_floor_transitions(climbs, {event(101.0, 140.0, 0, 1, 3.5)});
  CHECK(s.found == 1);
  CHECK(s.missed == 1);
  CHECK(s.spurious == 0);
}

TEST_CASE("floor scoring: a truth without an event is missed", "[sim][floors][scoring]") {
  const auto s = score_floor_transitions(truth(), {event(101.0, 140.0, 0, 1, 3.5)});
  CHECK(s.truth == 2);
  CHECK(s.found == 1);
  CHECK(s.missed == 1);
  CHECK(s.spurious == 0);
  const auto none = score_floor_transitions(truth(), {});
  CHECK(none.missed == 2);
  CHECK(none.spurious == 0);
}

TEST_CASE("floor scoring: one level under two ids, or two levels under one id, is inconsistent", "[sim][floors][scoring]") {
  // Level 0 is id 0 going up and id 3 coming back down.
  const auto split = score_floor_transitions(truth(), {event(101.0, 140.0, 0, 1, 3.5), event(505.0, 570.0, 2, 3, -10.5)});
  CHECK(split.found == 2);
  CHECK_FALSE(split.ids_consistent);
  // Levels 1 and 3 both reported as id 1.
  const auto merged = score_floor_transitions(truth(), {event(101.0, 140.0, 0, 1, 3.5), event(505.0, 570.0, 1, 0, -10.5)});
  CHECK_FALSE(merged.ids_consistent);
  const auto right = score_floor_transitions(truth(), {event(101.0, 140.0, 0, 1, 3.5), event(505.0, 570.0, 2, 0, -10.5)});
  CHECK(right.ids_consistent);
}

TEST_CASE("floor scoring: elevator truth is asked for only when chosen", "[sim][floors][scoring]") {
  const std::vector<FloorTransition> events = {event(101.0, 140.0, 0, 1, 3.5), event(302.0, 323.0, 1, 2, 7.4),
                                               event(505.0, 570.0, 2, 0, -10.5)};
  const auto stairs = score_floor_transitions(truth(), events, FloorTruth::kStairsOnly);
  CHECK(stairs.truth == 2);
  CHECK(stairs.found == 2);
  CHECK(stairs.spurious == 1);  // the ride, seen by a barometer
  CHECK(stairs.ids_consistent);  // the ride's ids are not looked at
  const auto all = score_floor_transitions(truth(), events, FloorTruth::kStairsAndElevator);
  CHECK(all.truth == 3);
  CHECK(all.found == 3);
  CHECK(all.spurious == 0);
  CHECK(all.max_height_error_m == Approx(0.4));
  CHECK(all.ids_consistent);
  CHECK(all.id_of_level.at(3) == 2);
}

TEST_CASE("ride scoring: an overlapping ride is found with its height and time errors", "[sim][floors][scoring]") {
  const auto s = score_elevator_rides(truth(), {ride(299.0, 311.5, 6.3)});
  CHECK(s.truth == 1);
  CHECK(s.found == 1);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.max_height_error_m == Approx(0.7));
  CHECK(s.max_height_error_ratio == Approx(0.1));
  CHECK(s.max_time_error_s == Approx(1.5));
}

TEST_CASE("ride scoring: rides outside the ride, over stairs or doubled are spurious", "[sim][floors][scoring]") {
  // Ends a second before the car moves: no overlap, unless the slack allows it.
  const auto early = score_elevator_rides(truth(), {ride(290.0, 299.0, 7.0)});
  CHECK(early.found == 0);
  CHECK(early.missed == 1);
  CHECK(early.spurious == 1);
  CHECK(score_elevator_rides(truth(), {ride(290.0, 299.0, 7.0)}, 2.0).found == 1);
  // On the stairs: no elevator truth there.
  const auto stairs = score_elevator_rides(truth(), {ride(105.0, 115.0, 3.5), ride(300.5, 309.5, 7.1)});
  CHECK(stairs.found == 1);
  CHECK(stairs.spurious == 1);
  // Two rides reported for one: the first serves, the second is left over.
  const auto doubled = score_elevator_rides(truth(), {ride(300.0, 304.0, 3.0), ride(305.0, 310.0, 4.0)});
  CHECK(doubled.found == 1);
  CHECK(doubled.spurious == 1);
  CHECK(doubled.max_height_error_m == Approx(4.0));
  // One ride across two rides in a row serves the first only.
  const std::vector<TruthTransition> two = {{300.0, 310.0, MoveKind::kElevator, 1, 3, 7.0},
                                            {312.0, 320.0, MoveKind::kElevator, 3, 1, -7.0}};
  const auto across = score_elevator_rides(two, {ride(305.0, 315.0, 7.0)});
  CHECK(across.found == 1);
  CHECK(across.missed == 1);
  const auto missed = score_elevator_rides(truth(), {});
  CHECK(missed.truth == 1);
  CHECK(missed.missed == 1);
  CHECK(missed.spurious == 0);
}
