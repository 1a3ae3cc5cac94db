#include "travkit/floors/barometric_floor_estimator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "travkit/sim/floors_paper_traces.hpp"
#include "travkit/sim/floors_trace_scoring.hpp"

using travkit::floors::BarometricFloorEstimator;
using travkit::floors::FloorEstimatorParams;
using travkit::floors::FloorState;
using travkit::floors::FloorTransition;
using travkit::floors::SampleStatus;
using travkit::sim::FloorTransitionScore;
using travkit::sim::FloorTruth;
using travkit::sim::MoveKind;
using travkit::sim::TimedValue;

namespace {

/// Runs `estimator` over the trace's pressure and keeps every transition.
std::vector<FloorTransition> run(BarometricFloorEstimator& estimator, const std::vector<TimedValue>& pressure) {
  std::vector<FloorTransition> events;
  for (const TimedValue& sample : pressure) {
    const auto estimate = estimator.update(sample.t_s, sample.value);
    if (estimate.transition) events.push_back(*estimate.transition);
  }
  return events;
}

/// The stairs of a trace against the estimator's events (the traces here
/// have no elevator).
FloorTransitionScore score_stairs(const travkit::sim::FloorsTrace& trace, const std::vector<FloorTransition>& events,
                           double late_s = 30.0) {
  return travkit::sim::score_floor_transitions(trace, events, FloorTruth::kStairsOnly, late_s);
}

travkit::sim::FloorsTrace simulate(travkit::sim::FloorsTraceSpec spec) {
  spec.imu_rate_hz = 0.0;  // the barometer alone
  return travkit::sim::simulate_floors_trace(spec);
}

/// Share of samples, a window and more after arriving on a floor, whose
/// reported floor is the id the scoring bound to the true level.
double identification_rate(const travkit::sim::FloorsTrace& trace, const FloorTransitionScore& score) {
  BarometricFloorEstimator estimator;
  std::size_t steady = 0, right = 0;
  for (const TimedValue& sample : trace.pressure) {
    const auto estimate = estimator.update(sample.t_s, sample.value);
    const int level = trace.level_at(sample.t_s);
    if (level < 0 || trace.level_at(sample.t_s - 25.0) != level) continue;
    ++steady;
    const auto it = score.id_of_level.find(level);
    if (it != score.id_of_level.end() && estimate.floor == it->second) ++right;
  }
  return steady == 0 ? 0.0 : double(right) / double(steady);
}

/// Long stays, so a gap or a stuck run of minutes hides one transition at most.
travkit::sim::FloorsTraceSpec long_stays_spec() {
  travkit::sim::FloorsTraceSpec spec;
  spec.drift_pa_per_hour = 100.0;
  spec.moves = {{MoveKind::kWalk, 200.0, 0}, {MoveKind::kStairs, 0.0, 1}, {MoveKind::kWalk, 400.0, 0},
                {MoveKind::kStairs, 0.0, 2}, {MoveKind::kWalk, 400.0, 0}, {MoveKind::kStairs, 0.0, 1},
                {MoveKind::kWalk, 400.0, 0}, {MoveKind::kStairs, 0.0, 0}, {MoveKind::kWalk, 200.0, 0}};
  return spec;
}

bool same_events(const std::vector<FloorTransition>& a, const std::vector<FloorTransition>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].t_end_s != b[k].t_end_s || a[k].from_floor != b[k].from_floor || a[k].to_floor != b[k].to_floor) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("paper 001's 31-minute trace: all 18 staircase traversals found, revisits keep their ids", "[floors][estimator]") {
  const double noise_pa = GENERATE(1.0, 3.0, 10.0);
  const double drift_pa_per_hour = GENERATE(-100.0, 0.0, 100.0);
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  CAPTURE(noise_pa, drift_pa_per_hour, seed);
  const auto trace = simulate(travkit::sim::paper31_trace_spec(seed, noise_pa, drift_pa_per_hour));
  BarometricFloorEstimator estimator;
  const auto events = run(estimator, trace.pressure);
  const FloorTransitionScore s = score_stairs(trace, events);
  REQUIRE(s.truth == 18);
  CHECK(s.missed == 0);
  // The issue allows one spurious transition per hour; docs/floors.md claims none here.
  CHECK(s.spurious == 0);
  CHECK(s.ids_consistent);
  CHECK(estimator.mixture().floors().size() == 3);
  CHECK(s.max_height_error_m < 1.0);
  CHECK(identification_rate(trace, s) > 0.97);
}

TEST_CASE("elevator rides are changes of floor to the barometer too", "[floors][estimator]") {
  // The estimator sees any change of height, however fast: floor_log pairs
  // these transitions with the accelerometer's rides.
  const double noise_pa = GENERATE(1.0, 3.0, 10.0);
  const std::uint64_t seed = GENERATE(1u, 2u);
  CAPTURE(noise_pa, seed);
  const auto trace = simulate(travkit::sim::elevator10_trace_spec(seed, noise_pa, 100.0));
  BarometricFloorEstimator estimator;
  const auto events = run(estimator, trace.pressure);
  const FloorTransitionScore s = travkit::sim::score_floor_transitions(trace, events, FloorTruth::kStairsAndElevator);
  REQUIRE(s.truth == 7);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.ids_consistent);
  CHECK(estimator.mixture().floors().size() == 7);  // levels 1, 5, 9, 3, 0, 7, 2
  CHECK(s.max_height_error_m < 1.0);
  // Scored on stairs alone, each of them would be spurious.
  CHECK(score_stairs(trace, events).spurious == 7);
}

TEST_CASE("an hour of walking one floor reports no transition", "[floors][estimator]") {
  const double noise_pa = GENERATE(1.0, 3.0, 10.0);
  const double drift_pa_per_hour = GENERATE(-100.0, 100.0);
  const std::uint64_t seed = GENERATE(1u, 2u);
  CAPTURE(noise_pa, drift_pa_per_hour, seed);
  const auto trace = simulate(travkit::sim::flat_walk_trace_spec(seed, noise_pa, drift_pa_per_hour));
  REQUIRE(trace.duration_s >= 3600.0);
  BarometricFloorEstimator estimator;
  const auto events = run(estimator, trace.pressure);
  CHECK(events.empty());
  CHECK(estimator.mixture().floors().size() == 1);
  // The drift offset followed the weather (100 Pa in the hour) to within a few pascals.
  const double true_drift = drift_pa_per_hour * trace.pressure.back().t_s / 3600.0;
  CHECK(estimator.drift_pa() == Approx(true_drift).margin(5.0));
  // The measured noise (quantisation of 1 Pa adds 1/12 Pa^2).
  CHECK(estimator.noise_sigma_pa() == Approx(std::sqrt(noise_pa * noise_pa + 1.0 / 12.0)).epsilon(0.2));
}

TEST_CASE("a floor revisited an hour later under 1 hPa/h drift keeps its id", "[floors][estimator][drift]") {
  const double drift_pa_per_hour = GENERATE(-100.0, 100.0);
  const double noise_pa = GENERATE(1.0, 10.0);
  CAPTURE(drift_pa_per_hour, noise_pa);
  travkit::sim::FloorsTraceSpec spec;
  spec.pressure_noise_pa = noise_pa;
  spec.drift_pa_per_hour = drift_pa_per_hour;
  spec.moves = {{MoveKind::kWalk, 300.0, 0}, {MoveKind::kStairs, 0.0, 1}, {MoveKind::kWalk, 1800.0, 0},
                {MoveKind::kStand, 600.0, 0}, {MoveKind::kWalk, 1200.0, 0}, {MoveKind::kStairs, 0.0, 0},
                {MoveKind::kWalk, 300.0, 0}};
  const auto trace = simulate(spec);
  // Not trivial: level 0 now reads more than two storeys (2 x 41 Pa) away from where it started.
  const double storey_pa = travkit::floors::pressure_gradient_pa_per_m() * 3.5;
  REQUIRE(std::abs(drift_pa_per_hour * trace.duration_s / 3600.0) > 2.0 * storey_pa);
  BarometricFloorEstimator estimator;
  const auto events = run(estimator, trace.pressure);
  REQUIRE(events.size() == 2);
  CHECK(events[0].new_floor);
  CHECK(events[1].to_floor == 0);
  CHECK_FALSE(events[1].new_floor);
  CHECK(events[1].height_change_m == Approx(-3.5).margin(0.5));
  CHECK(estimator.mixture().floors().size() == 2);
  CHECK(estimator.floor() == 0);
}

TEST_CASE("irregular timestamps at 1 to 20 Hz give the same detections", "[floors][estimator]") {
  const double rate_hz = GENERATE(1.0, 4.0, 20.0);
  CAPTURE(rate_hz);
  auto spec = travkit::sim::paper31_trace_spec(5, 2.0, 100.0);
  spec.pressure_rate_hz = rate_hz;
  spec.timestamp_jitter = 0.9;  // intervals from 0.1 to 1.9 periods
  const auto trace = simulate(spec);
  BarometricFloorEstimator estimator;
  const FloorTransitionScore s = score_stairs(trace, run(estimator, trace.pressure));
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.ids_consistent);
}

TEST_CASE("NaN, infinite and impossible pressures are ignored without a trace", "[floors][estimator][bad-input]") {
  const auto trace = simulate(travkit::sim::paper31_trace_spec(2, 3.0, 50.0));
  BarometricFloorEstimator clean, dirty;
  const auto expected = run(clean, trace.pressure);
  std::vector<FloorTransition> events;
  std::size_t injected = 0;
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(), -1.0, 0.0, 2e5, 5e3};
  for (std::size_t k = 0; k < trace.pressure.size(); ++k) {
    const TimedValue& sample = trace.pressure[k];
    if (k % 37 == 5) {
      const double value = bad[(k / 37) % 6];
      const auto rejected = dirty.update(sample.t_s - 0.01, value);
      ++injected;
      REQUIRE((rejected.status == SampleStatus::kRejectedNotFinite || rejected.status == SampleStatus::kRejectedOutOfRange));
      REQUIRE(std::isfinite(rejected.filtered_pa));
    }
    const auto estimate = dirty.update(sample.t_s, sample.value);
    if (estimate.transition) events.push_back(*estimate.transition);
  }
  REQUIRE(dirty.update(trace.duration_s + 1.0, std::nan("")).status == SampleStatus::kRejectedNotFinite);
  REQUIRE(dirty.update(std::nan(""), 101000.0).status == SampleStatus::kRejectedNotFinite);
  CHECK(same_events(events, expected));
  CHECK(dirty.drift_pa() == clean.drift_pa());
  CHECK(dirty.stats().rejected_not_finite + dirty.stats().rejected_out_of_range == injected + 2);
}

TEST_CASE("duplicated and backward timestamps are rejected", "[floors][estimator][bad-input]") {
  const auto trace = simulate(travkit::sim::paper31_trace_spec(3, 3.0, 0.0));
  BarometricFloorEstimator clean, dirty;
  const auto expected = run(clean, trace.pressure);
  std::vector<FloorTransition> events;
  std::size_t injected = 0;
  for (std::size_t k = 0; k < trace.pressure.size(); ++k) {
    const auto estimate = dirty.update(trace.pressure[k].t_s, trace.pressure[k].value);
    if (estimate.transition) events.push_back(*estimate.transition);
    if (k % 50 == 10) {
      injected += 2;
      REQUIRE(dirty.update(trace.pressure[k].t_s, 90000.0).status == SampleStatus::kRejectedTime);   // duplicate
      REQUIRE(dirty.update(trace.pressure[k].t_s - 30.0, 90000.0).status == SampleStatus::kRejectedTime);  // backwards
    }
  }
  CHECK(same_events(events, expected));
  CHECK(dirty.stats().rejected_time == injected);
}

TEST_CASE("a gap of minutes restarts the window and re-identifies the floor", "[floors][estimator][bad-input]") {
  const auto trace = simulate(long_stays_spec());
  const auto& crossing = trace.transitions[2];  // a revisit: 2 -> 1
  const bool over_transition = GENERATE(true, false);
  CAPTURE(over_transition);
  // Four minutes missing: across the stairs, or inside the stay that follows them.
  const double gap_from = over_transition ? crossing.t_start_s - 60.0 : crossing.t_end_s + 20.0;
  const double gap_to = gap_from + 240.0;
  BarometricFloorEstimator estimator;
  std::vector<FloorTransition> events;
  bool first_after = true, saw_unknown = false;
  for (const TimedValue& sample : trace.pressure) {
    if (sample.t_s > gap_from && sample.t_s < gap_to) continue;
    const auto estimate = estimator.update(sample.t_s, sample.value);
    if (sample.t_s >= gap_to) {
      if (first_after) CHECK(estimate.status == SampleStatus::kAcceptedAfterGap);
      first_after = false;
      if (sample.t_s < gap_to + 1.0) saw_unknown = saw_unknown || estimate.state == FloorState::kUnknown;
    }
    if (estimate.transition) events.push_back(*estimate.transition);
  }
  CHECK(saw_unknown);
  CHECK(estimator.stats().gaps == 1);
  const FloorTransitionScore s = score_stairs(trace, events, over_transition ? 250.0 : 30.0);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.ids_consistent);
  int after_gap = 0;
  for (const auto& e : events) after_gap += e.after_gap ? 1 : 0;
  CHECK(after_gap == (over_transition ? 1 : 0));
}

TEST_CASE("a stuck sensor is reported, held, and re-identified when it moves again", "[floors][estimator][bad-input]") {
  auto trace = simulate(long_stays_spec());
  const auto& crossing = trace.transitions[2];  // 2 -> 1
  const double stuck_from = crossing.t_start_s - 100.0, stuck_to = crossing.t_end_s + 100.0;
  double frozen = 0.0;
  for (TimedValue& sample : trace.pressure) {
    if (sample.t_s < stuck_from) frozen = sample.value;
    if (sample.t_s >= stuck_from && sample.t_s < stuck_to) sample.value = frozen;
  }
  BarometricFloorEstimator estimator;
  std::vector<FloorTransition> events;
  std::size_t stuck = 0;
  for (const TimedValue& sample : trace.pressure) {
    const auto estimate = estimator.update(sample.t_s, sample.value);
    REQUIRE(std::isfinite(estimate.filtered_pa));
    REQUIRE(std::isfinite(estimate.variance_pa2));
    if (estimate.status == SampleStatus::kSensorStuck) {
      ++stuck;
      // The run starts with the last sample before stuck_from, which holds the frozen value.
      CHECK(sample.t_s >= stuck_from - 1.0 + estimator.params().stuck_after_s);
    }
    if (estimate.transition) events.push_back(*estimate.transition);
  }
  CHECK(stuck > 0);
  CHECK(estimator.stats().gaps == 1);
  const FloorTransitionScore s = score_stairs(trace, events, 200.0);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.ids_consistent);
}

TEST_CASE("memory stays bounded: window capacity and floor count", "[floors][estimator]") {
  FloorEstimatorParams params;
  params.max_floors = 2;
  BarometricFloorEstimator estimator(params);
  const auto* floors_data = estimator.mixture().floors().data();
  const auto trace = simulate(travkit::sim::paper31_trace_spec(1, 3.0, 0.0));
  for (const TimedValue& sample : trace.pressure) (void)estimator.update(sample.t_s, sample.value);
  CHECK(estimator.mixture().floors().size() == 2);
  CHECK(estimator.stats().floors_refused >= 1);
  CHECK(estimator.mixture().floors().capacity() == 2);
  CHECK((floors_data == nullptr || estimator.mixture().floors().data() == floors_data));
  // A 200 Hz stream for 20 minutes: p_hist is thinned to 20 Hz and never grows.
  BarometricFloorEstimator fast;
  for (int k = 0; k < 200 * 1200; ++k) (void)fast.update(k / 200.0, 101325.0 + 2.0 * std::sin(k * 0.7));
  CHECK(fast.state() == FloorState::kOnFloor);
  CHECK(fast.stats().accepted == 200u * 1200u);
}

TEST_CASE("reset forgets floors, drift and counts", "[floors][estimator]") {
  const auto trace = simulate(travkit::sim::paper31_trace_spec(1, 3.0, 100.0));
  BarometricFloorEstimator estimator;
  const auto first = run(estimator, trace.pressure);
  estimator.reset();
  CHECK(estimator.mixture().floors().empty());
  CHECK(estimator.state() == FloorState::kUnknown);
  CHECK(estimator.stats().accepted == 0);
  CHECK(same_events(run(estimator, trace.pressure), first));
}

TEST_CASE("the estimator rejects invalid parameters", "[floors][estimator]") {
  FloorEstimatorParams params;
  params.window_s = 0.0;
  REQUIRE_THROWS_AS(BarometricFloorEstimator(params), travkit::Error);
}
