// The estimator's rules beyond Algorithm 1 (docs/floors.md, "Departures
// from Algorithm 1"), each on the simulated trace that needs it: slow
// walkers, weather, the end of the data, elevators told from stairs by
// speed, short stops between rides, gaps, sparse loggers.
#include "travkit/floors/barometric_floor_estimator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/sim/floors_trace_sim.hpp"

using travkit::floors::BarometricFloorEstimator;
using travkit::floors::FloorState;
using travkit::floors::FloorTransition;
using travkit::floors::TransitionKind;
using travkit::sim::FloorsTraceSpec;
using travkit::sim::MoveKind;
using travkit::sim::TimedValue;

namespace {

struct Run {
  std::vector<FloorTransition> events;  ///< from update(), then finish()'s, if any
  std::optional<FloorTransition> last;  ///< what finish() returned
};

Run run(const std::vector<TimedValue>& pressure) {
  BarometricFloorEstimator estimator;
  Run r;
  for (const TimedValue& s : pressure)
    if (const auto e = estimator.update(s.t_s, s.value); e.transition) r.events.push_back(*e.transition);
  r.last = estimator.finish();
  if (r.last) r.events.push_back(*r.last);
  return r;
}

travkit::sim::FloorsTrace simulate(FloorsTraceSpec spec) {
  spec.imu_rate_hz = 0.0;
  return travkit::sim::simulate_floors_trace(spec);
}

/// A building of `levels` storeys of `storey_m`.
FloorsTraceSpec building(int levels, double storey_m) {
  FloorsTraceSpec spec;
  spec.level_heights_m.clear();
  for (int k = 0; k < levels; ++k) spec.level_heights_m.push_back(storey_m * k);
  return spec;
}

double sum_heights(const std::vector<FloorTransition>& events) {
  double h = 0.0;
  for (const auto& e : events) h += e.height_change_m;
  return h;
}

}  // namespace

TEST_CASE("a slow walk down 39 m at 0.1 m/s of height is one transition, not drift", "[floors][transitions]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  CAPTURE(seed);
  FloorsTraceSpec spec = building(12, 3.25);  // 11 storeys: 35.75 m
  spec.start_level = 11;
  spec.pressure_rate_hz = 1.0;
  spec.pressure_noise_pa = 3.0;
  spec.descent_rate_mps = 0.11;  // 0.096 m/s on average with the landings
  spec.seed = seed;
  spec.moves = {{MoveKind::kStand, 120.0, 0}, {MoveKind::kStairs, 0.0, 0}, {MoveKind::kStand, 120.0, 0}};
  const auto trace = simulate(spec);
  const Run r = run(trace.pressure);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == TransitionKind::kStairs);
  CHECK_FALSE(r.events[0].tentative);
  CHECK(r.events[0].height_change_m == Approx(-35.75).epsilon(0.05));
}

TEST_CASE("slow walkers of 0.05-0.15 m/s are found at every rate from 1 to 50 Hz", "[floors][transitions]") {
  const double rate_hz = GENERATE(1.0, 10.0, 50.0);
  const double climb_mps = GENERATE(0.06, 0.1, 0.15);
  CAPTURE(rate_hz, climb_mps);
  FloorsTraceSpec spec = building(4, 3.5);
  spec.pressure_rate_hz = rate_hz;
  spec.climb_rate_mps = spec.descent_rate_mps = climb_mps;
  spec.moves = {{MoveKind::kWalk, 100.0, 0}, {MoveKind::kStairs, 0.0, 1}, {MoveKind::kWalk, 100.0, 0},
                {MoveKind::kStairs, 0.0, 3}, {MoveKind::kWalk, 100.0, 0}, {MoveKind::kStairs, 0.0, 0},
                {MoveKind::kWalk, 100.0, 0}};
  const Run r = run(simulate(spec).pressure);
  REQUIRE(r.events.size() == 3);
  CHECK(r.events[0].height_change_m == Approx(3.5).margin(0.5));
  CHECK(r.events[1].height_change_m == Approx(7.0).margin(0.7));
  CHECK(r.events[2].height_change_m == Approx(-10.5).margin(1.05));
  CHECK(r.events[2].to_floor == r.events[0].from_floor);  // back on the first floor, under its id
}

TEST_CASE("weather of 100 Pa/h over two hours on one floor is drift, not a transition", "[floors][transitions][drift]") {
  const double drift = GENERATE(-100.0, 100.0);
  CAPTURE(drift);
  FloorsTraceSpec spec;
  spec.pressure_rate_hz = 5.0;
  spec.drift_pa_per_hour = drift;
  spec.moves = {{MoveKind::kWalk, 7200.0, 0}};
  BarometricFloorEstimator estimator;
  std::size_t events = 0;
  for (const TimedValue& s : simulate(spec).pressure) events += estimator.update(s.t_s, s.value).transition ? 1 : 0;
  CHECK(events == 0);
  CHECK_FALSE(estimator.finish());
  CHECK(estimator.stats().slow_changes == 0);  // followed by the tracker, never a jump
  CHECK(estimator.drift_pa() == Approx(2.0 * drift).margin(15.0));
}

TEST_CASE("finish() reports a log that ends mid-climb, and one that ends just after the arrival", "[floors][transitions][end]") {
  FloorsTraceSpec spec = building(6, 3.5);
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kStairs, 0.0, 5}, {MoveKind::kStand, 60.0, 0}};
  const auto full = simulate(spec);
  REQUIRE(full.transitions.size() == 1);
  const auto& climb = full.transitions[0];

  SECTION("mid-climb: tentative, as far as the climb had got") {
    spec.end_s = climb.t_start_s + 0.6 * (climb.t_end_s - climb.t_start_s);
    const auto trace = simulate(spec);
    REQUIRE(trace.transitions.size() == 1);
    REQUIRE(trace.transitions[0].cut);
    const Run r = run(trace.pressure);
    REQUIRE(r.events.size() == 1);
    REQUIRE(r.last);
    CHECK(r.last->tentative);
    CHECK_FALSE(r.last->ended_by_gap);
    CHECK(r.last->new_floor);
    CHECK(r.last->height_change_m == Approx(trace.transitions[0].height_m).margin(1.0));
  }
  SECTION("1.5 s after the arrival: the whole climb, tentative") {
    spec.end_s = climb.t_end_s + 1.5;
    const Run r = run(simulate(spec).pressure);
    REQUIRE(r.events.size() == 1);
    REQUIRE(r.last);
    CHECK(r.last->tentative);
    CHECK(r.last->height_change_m == Approx(17.5).margin(0.8));
  }
  SECTION("a minute after the arrival: reported by update(), finish() has nothing") {
    const Run r = run(full.pressure);
    REQUIRE(r.events.size() == 1);
    CHECK_FALSE(r.last);
    CHECK_FALSE(r.events[0].tentative);
  }
}

TEST_CASE("finish() leaves the estimator on the new floor, ready for more samples", "[floors][transitions][end]") {
  FloorsTraceSpec spec = building(3, 3.5);
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kStairs, 0.0, 2}, {MoveKind::kStand, 60.0, 0}};
  const auto trace = simulate(spec);
  BarometricFloorEstimator estimator;
  const double cut = trace.transitions[0].t_end_s + 1.0;
  for (const TimedValue& s : trace.pressure)
    if (s.t_s < cut) (void)estimator.update(s.t_s, s.value);
  const auto last = estimator.finish();
  REQUIRE(last);
  CHECK(estimator.state() == FloorState::kOnFloor);
  CHECK(estimator.floor() == last->to_floor);
  CHECK_FALSE(estimator.finish());  // nothing in progress any more
  std::size_t more = 0;
  for (const TimedValue& s : trace.pressure)
    if (s.t_s >= cut) more += estimator.update(s.t_s, s.value).transition ? 1 : 0;
  CHECK(more == 0);  // the rest of the stay is the floor finish() arrived on
  CHECK(estimator.floor() == last->to_floor);
}

TEST_CASE("elevators are told from stairs by the barometer's vertical speed alone", "[floors][transitions][elevator]") {
  const double speed = GENERATE(1.0, 2.7, 6.0);
  CAPTURE(speed);
  FloorsTraceSpec spec = building(22, 3.5);  // 73.5 m
  spec.elevator_speed_mps = speed;
  spec.pressure_rate_hz = 1.0;
  spec.pressure_noise_pa = 1.0;
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kElevator, 0.0, 21}, {MoveKind::kStand, 60.0, 0},
                {MoveKind::kStairs, 0.0, 19}, {MoveKind::kStand, 60.0, 0}, {MoveKind::kElevator, 0.0, 1},
                {MoveKind::kStand, 60.0, 0}};
  const Run r = run(simulate(spec).pressure);
  REQUIRE(r.events.size() == 3);
  CHECK(r.events[0].kind == TransitionKind::kElevator);
  CHECK(r.events[0].peak_speed_mps > 0.7);
  CHECK(r.events[0].height_change_m == Approx(73.5).epsilon(0.05));
  CHECK(r.events[1].kind == TransitionKind::kStairs);
  CHECK(r.events[1].peak_speed_mps < 0.5);
  CHECK(r.events[2].kind == TransitionKind::kElevator);
  CHECK(r.events[2].height_change_m == Approx(-63.0).epsilon(0.05));
}

TEST_CASE("a one-floor ride is a ride", "[floors][transitions][elevator]") {
  const double rate_hz = GENERATE(1.0, 10.0, 50.0);
  CAPTURE(rate_hz);
  FloorsTraceSpec spec = building(3, 3.5);
  spec.pressure_rate_hz = rate_hz;
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kElevator, 0.0, 1}, {MoveKind::kStand, 60.0, 0},
                {MoveKind::kElevator, 0.0, 0}, {MoveKind::kStand, 60.0, 0}};
  const Run r = run(simulate(spec).pressure);
  REQUIRE(r.events.size() == 2);
  CHECK(r.events[0].kind == TransitionKind::kElevator);
  CHECK(r.events[1].kind == TransitionKind::kElevator);
}

TEST_CASE("two rides with a stop of 3 to 20 s between them are two events", "[floors][transitions][elevator]") {
  const double stop_s = GENERATE(3.0, 10.0, 20.0);
  const double rate_hz = GENERATE(1.0, 25.0);
  CAPTURE(stop_s, rate_hz);
  FloorsTraceSpec spec = building(12, 3.5);
  spec.pressure_rate_hz = rate_hz;
  spec.door_wait_s = stop_s / 2.0;  // waits after one ride and before the next
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kElevator, 0.0, 5}, {MoveKind::kElevator, 0.0, 11},
                {MoveKind::kStand, 60.0, 0}};
  const Run r = run(simulate(spec).pressure);
  REQUIRE(r.events.size() == 2);
  CHECK(r.events[0].kind == TransitionKind::kElevator);
  CHECK(r.events[1].kind == TransitionKind::kElevator);
  CHECK(r.events[0].height_change_m == Approx(17.5).margin(1.0));
  CHECK(r.events[1].height_change_m == Approx(21.0).margin(1.0));
  CHECK(r.events[1].from_floor == r.events[0].to_floor);
}

TEST_CASE("a pressure step during a climb (a stairwell door) does not make it a ride", "[floors][transitions][elevator]") {
  FloorsTraceSpec spec = building(6, 3.5);
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kStairs, 0.0, 5}, {MoveKind::kStand, 60.0, 0}};
  auto trace = simulate(spec);
  // The stairwell is kept 25 Pa above the floors against smoke: the phone
  // sees the step as the user walks in and out.
  const double in = trace.transitions[0].t_start_s, out = trace.transitions[0].t_end_s;
  for (TimedValue& s : trace.pressure)
    if (s.t_s >= in && s.t_s < out) s.value += 25.0;
  const Run r = run(trace.pressure);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == TransitionKind::kStairs);
  CHECK(r.events[0].height_change_m == Approx(17.5).margin(1.0));
}

TEST_CASE("ten missing samples in a 40 m climb do not split it; a long gap ends it and says so", "[floors][transitions][gaps]") {
  FloorsTraceSpec spec = building(12, 3.6);
  spec.pressure_rate_hz = 1.0;
  spec.moves = {{MoveKind::kStand, 60.0, 0}, {MoveKind::kStairs, 0.0, 11}, {MoveKind::kStand, 90.0, 0}};
  const auto full = simulate(spec);
  const double mid = 0.5 * (full.transitions[0].t_start_s + full.transitions[0].t_end_s);

  SECTION("10 s of NaN samples: one event") {
    spec.nan_runs = {{mid, 10.0}};
    const Run r = run(simulate(spec).pressure);
    REQUIRE(r.events.size() == 1);
    CHECK(r.events[0].height_change_m == Approx(39.6).epsilon(0.05));
    CHECK(r.events[0].longest_gap_s >= 10.0);
    CHECK_FALSE(r.events[0].after_gap);
  }
  SECTION("a silence longer than max_gap_s: the climb so far, ended by the gap, then the rest after it") {
    const double gap = BarometricFloorEstimator().params().max_gap_s + 30.0;
    std::vector<TimedValue> cut;
    for (const TimedValue& s : full.pressure)
      if (s.t_s < mid || s.t_s >= mid + gap) cut.push_back(s);
    const Run r = run(cut);
    REQUIRE(r.events.size() == 2);
    CHECK(r.events[0].tentative);
    CHECK(r.events[0].ended_by_gap);
    CHECK(r.events[1].after_gap);
    CHECK_FALSE(r.events[1].tentative);
    CHECK(sum_heights(r.events) == Approx(39.6).epsilon(0.08));
  }
}

TEST_CASE("a logger sampling every 24 s sees stair climbs and elevator rides", "[floors][transitions][sparse]") {
  // A stair racer's badge: 40 storeys up the stairs, down by elevator, twice.
  FloorsTraceSpec spec = building(41, 3.3);
  spec.pressure_rate_hz = 1.0 / 24.0;
  spec.timestamp_jitter = 0.3;
  spec.pressure_noise_pa = 3.0;
  spec.climb_rate_mps = 0.3;
  spec.elevator_speed_mps = 2.5;
  spec.door_wait_s = 10.0;
  const auto check_kinds = [](const Run& r) {
    REQUIRE(r.events.size() == 4);
    for (std::size_t k = 0; k < 4; ++k) {
      CAPTURE(k);
      const bool up = k % 2 == 0;
      CHECK(r.events[k].kind == (up ? TransitionKind::kStairs : TransitionKind::kElevator));
      CHECK(r.events[k].height_change_m == Approx(up ? 132.0 : -132.0).epsilon(0.1));
    }
  };
  SECTION("a minute at the bottom between the ride and the next climb: the floors keep their ids") {
    spec.moves = {{MoveKind::kStand, 120.0, 0}, {MoveKind::kStairs, 0.0, 40}, {MoveKind::kStand, 300.0, 0},
                  {MoveKind::kElevator, 0.0, 0}, {MoveKind::kStand, 60.0, 0}, {MoveKind::kStairs, 0.0, 40},
                  {MoveKind::kStand, 300.0, 0}, {MoveKind::kElevator, 0.0, 0}, {MoveKind::kStand, 120.0, 0}};
    const Run r = run(simulate(spec).pressure);
    check_kinds(r);
    CHECK(r.events[2].from_floor == r.events[0].from_floor);
    CHECK(r.events[2].to_floor == r.events[0].to_floor);
  }
  SECTION("straight from the ride into the next climb: the turn at the bottom ends the ride") {
    spec.moves = {{MoveKind::kStand, 120.0, 0}, {MoveKind::kStairs, 0.0, 40}, {MoveKind::kStand, 300.0, 0},
                  {MoveKind::kElevator, 0.0, 0}, {MoveKind::kStairs, 0.0, 40}, {MoveKind::kStand, 300.0, 0},
                  {MoveKind::kElevator, 0.0, 0}, {MoveKind::kStand, 120.0, 0}};
    check_kinds(run(simulate(spec).pressure));
  }
}
