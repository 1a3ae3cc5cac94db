// t_departure_s and t_arrival_s of BarometricFloorEstimator (the model of
// FloorTransition): on synthetic ramps between two levels whose true start
// and end are known, at 1 and 25 Hz, without and with noise, they land
// within a sample period plus half a second (plus what noise and a pulse
// can move a band crossing by) where t_start_s and t_end_s trail by
// seconds; on real logs they keep their order and leave every other output
// as it was.
#include "travkit/floors/barometric_floor_estimator.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/sim/noise.hpp"

using travkit::floors::BarometricFloorEstimator;
using travkit::floors::FloorEstimatorParams;
using travkit::floors::FloorTransition;
using travkit::floors::TransitionKind;

namespace {

/// One change of level: still, a ramp of dp_pa at speed_pa_per_s, still.
struct Ramp {
  double rate_hz = 25.0;
  double sigma_pa = 0.0;  ///< white noise; 0: a 0.05 Pa alternation (a constant input reads as a stuck sensor)
  double dp_pa = -41.3;   ///< 3.5 m up
  double speed_pa_per_s = 0.25 * 11.8;  ///< 0.25 m/s of height
  double pulse_pa = 0.0;  ///< a 1 s pulse this far beyond the new level, 5 s after the ramp's end
  std::uint64_t seed = 1;
};

struct Run {
  double t0_s = 0.0, t1_s = 0.0;  ///< the ramp's true start and end
  std::vector<FloorTransition> events;
  double band_pa = 0.0;  ///< the estimator's level band at the end
};

constexpr double kPulseWidthS = 1.0;

Run run(const Ramp& r) {
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise::none(), r.seed);
  Run out;
  // A start between samples, different per seed.
  out.t0_s = 180.0 + noise.uniform();
  out.t1_s = out.t0_s + std::abs(r.dp_pa) / r.speed_pa_per_s;
  const double p0 = 100000.0, t_stop = out.t1_s + 120.0;
  BarometricFloorEstimator estimator;
  for (int k = 0;; ++k) {
    const double t = k / r.rate_hz;
    if (t > t_stop) break;
    double p = p0 + r.dp_pa * std::clamp((t - out.t0_s) / (out.t1_s - out.t0_s), 0.0, 1.0);
    if (t > out.t1_s + 5.0 && t < out.t1_s + 5.0 + kPulseWidthS) p += std::copysign(r.pulse_pa, r.dp_pa);
    p += r.sigma_pa > 0.0 ? r.sigma_pa * noise.standard_normal() : (k % 2 == 0 ? 0.05 : -0.05);
    if (const auto e = estimator.update(t, p); e.transition) out.events.push_back(*e.transition);
  }
  if (const auto last = estimator.finish()) out.events.push_back(*last);
  out.band_pa = estimator.level_band_pa();
  return out;
}

/// [s] the tolerance: a sample period and half a second, plus three sigmas
/// of how far the low-passed noise moves a band crossing (its sigma over the
/// slowest slope at a crossing, band / tau: the settling's), plus how far a
/// pulse of `pulse_pa` for kPulseWidthS moves the plateau's mean, and so
/// the settled moment, over the shortest stairs plateau.
double tolerance_s(const Ramp& r, double band_pa) {
  const FloorEstimatorParams p;
  const double tau = 1.0 / (2.0 * travkit::kPi<double> * p.low_pass_cutoff_hz), dt = 1.0 / r.rate_hz;
  const double alpha = -std::expm1(-dt / tau);
  const double filtered_sigma = r.sigma_pa * std::sqrt(alpha / (2.0 - alpha));
  const double bias = r.pulse_pa * kPulseWidthS / p.stairs_stop_min_s;
  return dt + 0.5 + 3.0 * filtered_sigma * tau / band_pa + tau * std::log(band_pa / (band_pa - bias));
}

struct Errors {
  double worst_departure_s = 0.0, worst_arrival_s = 0.0;  ///< |estimate - truth|
  double mean_departure_s = 0.0, mean_start_lag_s = 0.0;  ///< |t_departure_s - t0|, t_start_s - t0
  double least_start_lag_s = 1e9, least_end_lag_s = 1e9;  ///< t_start_s - t0, t_end_s - t1
  double tolerance_s = 0.0;
};

Errors over_seeds(Ramp r, int seeds) {
  Errors e;
  for (int s = 1; s <= seeds; ++s) {
    r.seed = std::uint64_t(s);
    const Run x = run(r);
    INFO("seed " << s);
    REQUIRE(x.events.size() == 1);
    const FloorTransition& tr = x.events[0];
    REQUIRE(tr.t_departure_s.has_value());
    REQUIRE(tr.t_arrival_s.has_value());
    CHECK(tr.kind == TransitionKind::kStairs);
    CHECK_FALSE(tr.tentative);
    e.tolerance_s = std::max(e.tolerance_s, tolerance_s(r, x.band_pa));
    const double dep = std::abs(*tr.t_departure_s - x.t0_s), arr = std::abs(*tr.t_arrival_s - x.t1_s);
    e.worst_departure_s = std::max(e.worst_departure_s, dep);
    e.worst_arrival_s = std::max(e.worst_arrival_s, arr);
    e.mean_departure_s += dep / seeds;
    e.mean_start_lag_s += (tr.t_start_s - x.t0_s) / seeds;
    e.least_start_lag_s = std::min(e.least_start_lag_s, tr.t_start_s - x.t0_s);
    e.least_end_lag_s = std::min(e.least_end_lag_s, tr.t_end_s - x.t1_s);
  }
  return e;
}

}  // namespace

TEST_CASE("transition instants: a ramp's start and end within a sample period and the noise's reach, at 1 and 25 Hz",
          "[floors][instants]") {
  struct Case {
    double rate_hz, sigma_pa, dp_pa;
  };
  const Case c = GENERATE(Case{1.0, 0.0, -41.3}, Case{1.0, 0.0, 41.3}, Case{1.0, 1.0, -41.3}, Case{1.0, 1.0, 41.3},
                          Case{25.0, 0.0, -41.3}, Case{25.0, 0.0, 41.3}, Case{25.0, 3.0, -41.3}, Case{25.0, 3.0, 41.3});
  Ramp r;
  r.rate_hz = c.rate_hz;
  r.sigma_pa = c.sigma_pa;
  r.dp_pa = c.dp_pa;
  r.speed_pa_per_s = (c.dp_pa < 0.0 ? 0.25 : 0.30) * 11.8;  // up at 0.25 m/s, down at 0.3 m/s
  const Errors e = over_seeds(r, 10);
  INFO(c.rate_hz << " Hz, " << c.sigma_pa << " Pa, " << c.dp_pa << " Pa: worst departure " << e.worst_departure_s
                 << " s, arrival " << e.worst_arrival_s << " s off (tolerance " << e.tolerance_s
                 << " s); t_start_s " << e.least_start_lag_s << " s late at least, " << e.mean_start_lag_s
                 << " on average (the departure " << e.mean_departure_s << " s off); t_end_s "
                 << e.least_end_lag_s << " s late at least");
  CHECK(e.worst_departure_s <= e.tolerance_s);
  CHECK(e.worst_arrival_s <= e.tolerance_s);
  // The correction matters: t_start_s trails by the filter's exit delay.
  if (c.rate_hz >= 25.0) {
    CHECK(e.least_start_lag_s > e.tolerance_s);
  } else {
    // At 1 Hz a sample period hides part of it, but not on average.
    CHECK(e.mean_start_lag_s > e.mean_departure_s + 0.5);
  }
}

TEST_CASE("transition instants: a pulse that restarts the arrival plateau leaves the arrival where it was",
          "[floors][instants]") {
  Ramp r;
  r.rate_hz = GENERATE(10.0, 25.0);
  r.sigma_pa = GENERATE(0.0, 1.0);
  r.dp_pa = GENERATE(-41.3, 41.3);
  r.speed_pa_per_s = (r.dp_pa < 0.0 ? 0.25 : 0.30) * 11.8;
  // 10.7 Pa for 1 s lifts the low-pass by 5 Pa: out of the plateau's range
  // (2 bands, 6 Pa, with the approach's last Pa), inside 2 bands of the level.
  r.pulse_pa = 10.7;
  const Errors e = over_seeds(r, 10);
  INFO(r.rate_hz << " Hz, " << r.sigma_pa << " Pa, " << r.dp_pa << " Pa: arrival " << e.worst_arrival_s
                 << " s off at worst (tolerance " << e.tolerance_s << " s), t_end_s " << e.least_end_lag_s
                 << " s late at least");
  CHECK(e.least_end_lag_s > 4.0);  // the plateau began at the pulse
  CHECK(e.worst_arrival_s <= e.tolerance_s);
  CHECK(e.worst_departure_s <= e.tolerance_s);
}

TEST_CASE("transition instants: an elevator ride ended on the fast plateau is dated on the fast low-pass",
          "[floors][instants]") {
  Ramp r;
  r.rate_hz = 25.0;
  r.sigma_pa = GENERATE(0.0, 1.0);
  r.dp_pa = -118.0;                     // 10 m up
  r.speed_pa_per_s = 1.6 * 11.8;        // at 1.6 m/s
  const FloorEstimatorParams p;
  const double tau_fast = 1.0 / (2.0 * travkit::kPi<double> * p.fast_cutoff_hz);
  for (int s = 1; s <= 10; ++s) {
    r.seed = std::uint64_t(s);
    const Run x = run(r);
    INFO("seed " << s);
    REQUIRE(x.events.size() == 1);
    const FloorTransition& tr = x.events[0];
    REQUIRE(tr.kind == TransitionKind::kElevator);
    INFO("departure " << *tr.t_departure_s - x.t0_s << " s, arrival " << *tr.t_arrival_s - x.t1_s << " s, t_start_s "
                      << tr.t_start_s - x.t0_s << " s, t_end_s " << tr.t_end_s - x.t1_s << " s off");
    // The fast low-pass (tau 0.16 s) leaves its band within a fraction of a
    // second; the slow one's t_start_s trails by about a second.
    const double tolerance = 1.0 / r.rate_hz + 0.5 * tau_fast + 0.1;
    CHECK(std::abs(*tr.t_departure_s - x.t0_s) <= tolerance);
    CHECK(tr.t_start_s - x.t0_s > 2.0 * tolerance);
    CHECK(std::abs(*tr.t_arrival_s - x.t1_s) <= 1.0 / r.rate_hz + 0.5);
  }
}

namespace {

/// Every event of a log of tests/data/baro/pa/ (time_s,pressure_pa), finish()'s included.
std::vector<FloorTransition> events_of_log(const std::string& name, BarometricFloorEstimator& estimator) {
  std::ifstream in(std::string(TRAVKIT_TEST_DATA_DIR) + "/baro/pa/" + name);
  REQUIRE(in.good());
  std::vector<FloorTransition> events;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    double t = 0.0, p = 0.0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &t, &p) != 2) continue;
    if (const auto e = estimator.update(t, p); e.transition) events.push_back(*e.transition);
  }
  if (const auto last = estimator.finish()) events.push_back(*last);
  return events;
}

/// t_departure_s after the previous arrival and by t_start_s; t_arrival_s from t_start_s to t_end_s.
void check_order(const std::vector<FloorTransition>& events) {
  double previous_arrival = -1e300;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const FloorTransition& e = events[k];
    INFO("event " << k << ": t_start_s " << e.t_start_s << ", t_end_s " << e.t_end_s);
    REQUIRE(e.t_departure_s.has_value());
    REQUIRE(e.t_arrival_s.has_value());
    CHECK(*e.t_departure_s >= previous_arrival);
    CHECK(*e.t_departure_s <= e.t_start_s);
    CHECK(*e.t_arrival_s >= e.t_start_s);
    CHECK(*e.t_arrival_s <= e.t_end_s);
    previous_arrival = *e.t_arrival_s;
  }
}

}  // namespace

// The expected values are the estimator's own before t_departure_s and
// t_arrival_s were added: the new fields must not move anything else.
TEST_CASE("transition instants on real logs: in order, and every other output as before", "[floors][instants][real]") {
  SECTION("a phone: two short climbs and a ride (falcon gsb b 1-8)") {
    BarometricFloorEstimator estimator;
    const std::vector<FloorTransition> events = events_of_log("falcon_gsb_b_1_8.csv", estimator);
    REQUIRE(events.size() == 3);
    const double t_start[] = {1486226277.625, 1486226433.6240001, 1486226476.6240001};
    const double t_end[] = {1486226327.625, 1486226451.6229999, 1486226497.6240001};
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(events[k].t_start_s == Approx(t_start[k]).margin(1e-6));
      CHECK(events[k].t_end_s == Approx(t_end[k]).margin(1e-6));
      CHECK(events[k].from_floor == int(k));
      CHECK(events[k].to_floor == int(k) + 1);
    }
    CHECK(events[2].kind == TransitionKind::kElevator);
    CHECK(estimator.stats().accepted == 252);
    CHECK(estimator.stats().transitions == 3);
    CHECK(estimator.mixture().floors().size() == 4);
    check_order(events);
    // The phone's stairs start seconds before the band was left (measured 2.95 and 2.49 s).
    CHECK(*events[0].t_departure_s < events[0].t_start_s - 1.0);
    CHECK(*events[1].t_departure_s < events[1].t_start_s - 1.0);
  }
  SECTION("a badge logging every 24 s: 33 climbs and 33 rides (everest)") {
    BarometricFloorEstimator estimator;
    const std::vector<FloorTransition> events = events_of_log("everest_stairs.csv", estimator);
    REQUIRE(events.size() == 66);
    double spans = 0.0;
    std::size_t rides = 0;
    for (const FloorTransition& e : events) {
      spans += e.t_end_s - e.t_start_s;
      rides += e.kind == TransitionKind::kElevator;
    }
    CHECK(spans == Approx(24089.0).margin(1e-3));
    CHECK(rides == 33);
    CHECK(events.front().t_start_s == Approx(1516449710.0).margin(1e-6));
    CHECK(events.back().t_end_s == Approx(1516486120.0).margin(1e-6));
    const auto& st = estimator.stats();
    CHECK(st.accepted == 1518);
    CHECK(st.returns_to_same_floor == 15);
    CHECK(st.slow_changes == 4);
    CHECK(estimator.mixture().floors().size() == 2);
    check_order(events);
  }
}
