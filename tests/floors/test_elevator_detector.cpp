#include "travkit/floors/elevator_detector.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "travkit/sim/floors_paper_traces.hpp"
#include "travkit/sim/floors_trace_scoring.hpp"

using travkit::floors::ElevatorDetector;
using travkit::floors::ElevatorParams;
using travkit::floors::ElevatorRide;
using travkit::floors::RidePhase;
using travkit::floors::SampleStatus;
using travkit::sim::MoveKind;
using travkit::sim::TimedValue;

namespace {

std::vector<ElevatorRide> run(ElevatorDetector& detector, const std::vector<TimedValue>& acc) {
  std::vector<ElevatorRide> rides;
  for (const TimedValue& sample : acc) {
    const auto estimate = detector.update(sample.t_s, sample.value);
    if (estimate.ride) rides.push_back(*estimate.ride);
  }
  return rides;
}

/// Every true ride has one detected ride overlapping it, of height within
/// `tolerance` (relative) and start and end within 2 s, and no ride is left over.
void check_rides(const travkit::sim::FloorsTrace& trace, const std::vector<ElevatorRide>& rides, double tolerance) {
  const travkit::sim::ElevatorRideScore s = travkit::sim::score_elevator_rides(trace, rides);
  CAPTURE(s.truth, s.found, s.missed, s.spurious, s.max_height_error_m, s.max_height_error_ratio, s.max_time_error_s);
  CHECK(s.truth > 0);
  CHECK(s.missed == 0);
  CHECK(s.spurious == 0);
  CHECK(s.max_height_error_ratio <= tolerance);
  CHECK(s.max_time_error_s <= 2.0);
}

/// Both streams in time order on one clock, as a logger interleaves them.
std::vector<ElevatorRide> run_with_pressure(ElevatorDetector& detector, const std::vector<TimedValue>& acc,
                                            const std::vector<TimedValue>& pressure) {
  std::vector<ElevatorRide> rides;
  std::size_t p = 0;
  for (const TimedValue& sample : acc) {
    for (; p < pressure.size() && pressure[p].t_s <= sample.t_s; ++p)
      (void)detector.update_pressure(pressure[p].t_s, pressure[p].value);
    const auto estimate = detector.update(sample.t_s, sample.value);
    if (estimate.ride) rides.push_back(*estimate.ride);
  }
  return rides;
}

std::size_t elevator_rides(const travkit::sim::FloorsTrace& trace) {
  std::size_t n = 0;
  for (const auto& t : trace.transitions) n += t.kind == MoveKind::kElevator ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("the 10-floor elevator trace: every ride found, heights within 10 percent", "[floors][elevator]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  const double imu_noise = GENERATE(0.01, 0.05);
  const bool gravity = GENERATE(true, false);
  CAPTURE(seed, imu_noise, gravity);
  auto spec = travkit::sim::elevator10_trace_spec(seed);
  spec.imu_noise_mps2 = imu_noise;
  spec.imu_includes_gravity = gravity;
  spec.imu_bias_mps2 = 0.05 * (double(seed) - 2.0);
  const auto trace = travkit::sim::simulate_floors_trace(spec);
  ElevatorDetector detector;
  const auto rides = run(detector, trace.acc_z);
  check_rides(trace, rides, 0.10);
  CHECK(detector.stats().dropped_moving == 0);
}

TEST_CASE("walking, stairs and standing never make a ride", "[floors][elevator]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  const double step_amplitude = GENERATE(0.8, 2.0, 3.5);
  CAPTURE(seed, step_amplitude);
  for (bool stairs : {false, true}) {
    auto spec = stairs ? travkit::sim::paper31_trace_spec(seed) : travkit::sim::flat_walk_trace_spec(seed);
    spec.step_amplitude_mps2 = step_amplitude;
    spec.step_frequency_hz = 1.4 + 0.3 * double(seed);
    spec.imu_noise_mps2 = 0.05;
    const auto trace = travkit::sim::simulate_floors_trace(spec);
    ElevatorDetector detector;
    CHECK(run(detector, trace.acc_z).empty());
  }
}

TEST_CASE("sitting down and standing up are not rides", "[floors][elevator]") {
  // One sine period of acceleration (down then brake, and back up later),
  // 1.2 to 3 s long, a dozen times, at rest between.
  const double duration_s = GENERATE(1.2, 2.0, 3.0);
  CAPTURE(duration_s);
  std::vector<TimedValue> acc;
  for (int k = 0; k < 100 * 600; ++k) {
    const double t = k / 100.0, phase = std::fmod(t, 50.0);
    double a = 0.0;
    for (double start : {20.0, 35.0}) {
      const double u = phase - start;
      if (u >= 0.0 && u < duration_s)
        a = (start == 20.0 ? -1.0 : 1.0) * 2.18 * std::sin(2.0 * travkit::kPi<double> * u / duration_s);
    }
    acc.push_back({t, 9.81 + a + 0.01 * std::sin(37.0 * t)});
  }
  ElevatorDetector detector;
  CHECK(run(detector, acc).empty());
  const auto& st = detector.stats();
  // The slower motions look like pulses at first and are refused later.
  if (duration_s > 1.5) CHECK(st.dropped_shape + st.dropped_moving + st.dropped_low >= 20);
}

TEST_CASE("elevator detector: bad samples are ignored, gaps drop the ride in progress", "[floors][elevator][bad-input]") {
  auto spec = travkit::sim::elevator10_trace_spec(1);
  const auto trace = travkit::sim::simulate_floors_trace(spec);
  ElevatorDetector clean, dirty;
  const auto expected = run(clean, trace.acc_z);
  std::vector<ElevatorRide> rides;
  for (std::size_t k = 0; k < trace.acc_z.size(); ++k) {
    const TimedValue& s = trace.acc_z[k];
    if (k % 97 == 3) {
      CHECK(dirty.update(s.t_s, std::nan("")).status == SampleStatus::kRejectedNotFinite);
      CHECK(dirty.update(s.t_s, 1e4).status == SampleStatus::kRejectedOutOfRange);
    }
    const auto e = dirty.update(s.t_s, s.value);
    if (k % 97 == 3) CHECK(dirty.update(s.t_s, s.value + 1.0).status == SampleStatus::kRejectedTime);
    if (e.ride) rides.push_back(*e.ride);
  }
  REQUIRE(rides.size() == expected.size());
  for (std::size_t k = 0; k < rides.size(); ++k) CHECK(rides[k].height_m == expected[k].height_m);

  // A one-minute gap in the middle of the second ride: that ride is dropped, the rest are found.
  const auto& second = trace.transitions[1];
  const double mid = 0.5 * (second.t_start_s + second.t_end_s);
  ElevatorDetector gapped;
  std::vector<TimedValue> holed;
  for (const TimedValue& s : trace.acc_z)
    if (s.t_s < mid || s.t_s > mid + 60.0) holed.push_back(s);
  const auto after_gap = run(gapped, holed);
  CHECK(gapped.stats().gaps == 1);
  CHECK(after_gap.size() == expected.size() - 1);
  for (const auto& r : after_gap) CHECK((r.t_end_s < second.t_start_s || r.t_start_s > second.t_end_s));
}

TEST_CASE("elevator detector: a stuck accelerometer is reported and never makes a ride", "[floors][elevator][bad-input]") {
  ElevatorDetector detector;
  std::size_t stuck = 0;
  for (int k = 0; k < 100 * 120; ++k) {
    const double t = k / 100.0;
    const double value = t < 30.0 ? 9.81 + 0.02 * std::sin(11.0 * t) : 9.93;  // frozen at an offset after 30 s
    const auto e = detector.update(t, value);
    if (e.status == SampleStatus::kSensorStuck) ++stuck;
    CHECK_FALSE(e.ride);
    REQUIRE(std::isfinite(e.smoothed_mps2));
  }
  CHECK(stuck > 100 * 80);
}

TEST_CASE("elevator detector rejects invalid parameters and resets", "[floors][elevator]") {
  ElevatorParams params;
  params.min_pulse_s = 20.0;
  REQUIRE_THROWS_AS(ElevatorDetector(params), travkit::Error);
  ElevatorDetector detector;
  (void)detector.update(0.0, 9.8);
  detector.reset();
  CHECK(detector.stats().accepted == 0);
  CHECK(detector.phase() == RidePhase::kIdle);
}

TEST_CASE("the barometer confirms every true ride and refuses rides it did not feel", "[floors][elevator][barometer]") {
  const double noise_pa = GENERATE(1.0, 3.0, 10.0);
  const std::uint64_t seed = GENERATE(1u, 2u);
  CAPTURE(noise_pa, seed);
  const auto trace = travkit::sim::simulate_floors_trace(travkit::sim::elevator10_trace_spec(seed, noise_pa, 100.0));
  REQUIRE(elevator_rides(trace) == 7);
  ElevatorDetector checked;
  const auto rides = run_with_pressure(checked, trace.acc_z, trace.pressure);
  check_rides(trace, rides, 0.10);
  CHECK(checked.stats().dropped_barometer == 0);
  for (const ElevatorRide& r : rides) {
    REQUIRE(r.barometric_height_m);
    CHECK(std::abs(*r.barometric_height_m - r.height_m) <= 1.0 + 0.25 * std::abs(r.height_m));
  }
  // The same accelerometer with the pressure of a user who never left the
  // floor (a phone moved up and down in the hand): every candidate refused.
  auto flat_spec = travkit::sim::flat_walk_trace_spec(seed, noise_pa, 100.0, trace.duration_s + 60.0);
  flat_spec.imu_rate_hz = 0.0;
  const auto flat = travkit::sim::simulate_floors_trace(flat_spec);
  ElevatorDetector contradicted;
  CHECK(run_with_pressure(contradicted, trace.acc_z, flat.pressure).empty());
  CHECK(contradicted.stats().dropped_barometer == 7);
}

TEST_CASE("without fresh pressure the rides are reported unchecked", "[floors][elevator][barometer]") {
  const auto trace = travkit::sim::simulate_floors_trace(travkit::sim::elevator10_trace_spec(3));
  ElevatorDetector alone;
  const auto expected = run(alone, trace.acc_z);
  REQUIRE(expected.size() == 7);
  // The whole pressure log first, then the accelerometer: never fresh at a ride.
  ElevatorDetector misfed;
  for (const TimedValue& p : trace.pressure) (void)misfed.update_pressure(p.t_s, p.value);
  const auto rides = run(misfed, trace.acc_z);
  REQUIRE(rides.size() == expected.size());
  for (std::size_t k = 0; k < rides.size(); ++k) {
    CHECK_FALSE(rides[k].barometric_height_m);
    CHECK(rides[k].height_m == expected[k].height_m);
  }
  CHECK(misfed.update_pressure(trace.duration_s + 1.0, std::nan("")) == SampleStatus::kRejectedNotFinite);
  CHECK(misfed.update_pressure(trace.duration_s + 2.0, 5.0) == SampleStatus::kRejectedOutOfRange);
  CHECK(misfed.update_pressure(0.0, 101000.0) == SampleStatus::kRejectedTime);
}
