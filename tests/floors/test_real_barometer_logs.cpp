// The floor estimator on the bundled real barometer logs (tests/data/baro/,
// converted to time_s,pressure_pa in tests/data/baro/pa/ by convert.py):
// three phone elevator rides, two stationary phones, and a stair racer's
// badge logging every 24 s through 33 climbs of 42 floors, each followed by
// a ride down. Expected heights come from the files' own descriptions
// (tests/data/README.md), not from this estimator.
#include "travkit/floors/barometric_floor_estimator.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "pressure_log.hpp"

using travkit::floors::BarometricFloorEstimator;
using travkit::floors::FloorTransition;
using travkit::floors::TransitionKind;

namespace {

using Sample = test_data::PressureSample;

std::vector<Sample> read_pa_csv(const std::string& name) { return test_data::read_pressure_log(name); }

/// Every event of the log, finish()'s included.
std::vector<FloorTransition> events_of(const std::string& name, BarometricFloorEstimator& estimator) {
  std::vector<FloorTransition> events;
  for (const Sample& s : read_pa_csv(name))
    if (const auto e = estimator.update(s.t_s, s.pressure_pa); e.transition) events.push_back(*e.transition);
  if (const auto last = estimator.finish()) events.push_back(*last);
  return events;
}

std::vector<FloorTransition> events_of(const std::string& name) {
  BarometricFloorEstimator estimator;
  return events_of(name, estimator);
}

std::vector<FloorTransition> rides(const std::vector<FloorTransition>& events) {
  std::vector<FloorTransition> out;
  for (const auto& e : events)
    if (e.kind == TransitionKind::kElevator) out.push_back(e);
  return out;
}

}  // namespace

TEST_CASE("real phone: the ride from floor 1 to floor 11 (about 41 m) is one elevator event", "[floors][real]") {
  const auto events = events_of("falcon_ssw_a_1_11.csv");
  REQUIRE(events.size() == 1);
  CHECK(events[0].kind == TransitionKind::kElevator);
  CHECK(events[0].height_change_m == Approx(41.1).epsilon(0.1));
  CHECK(events[0].peak_speed_mps > 1.0);
}

TEST_CASE("real phone: the ride from floor 4 to floor 11 (about 24.6 m) is one elevator event", "[floors][real]") {
  const auto events = events_of("falcon_mudd_a_4_11.csv");
  REQUIRE(events.size() == 1);
  CHECK(events[0].kind == TransitionKind::kElevator);
  CHECK(events[0].height_change_m == Approx(24.6).epsilon(0.1));
}

TEST_CASE("real phone: after a walk outdoors, the ride from floor 1 to floor 8 (about 27 m) is an elevator event",
          "[floors][real]") {
  // The outdoor walk before it changes height too (the source's relative
  // altitude rises about 5 m): those are reported as stairs, not rides.
  const auto events = events_of("falcon_gsb_b_1_8.csv");
  const auto r = rides(events);
  REQUIRE(r.size() == 1);
  CHECK(r[0].height_change_m == Approx(27.0).epsilon(0.1));
  CHECK(events.back().kind == TransitionKind::kElevator);  // the ride is the last change of floor
}

TEST_CASE("real phones lying still for 20 and 95 minutes report no change of floor", "[floors][real]") {
  // The 95-minute log, from the evening the Hunga Tonga pressure wave
  // crossed Europe, wanders over 104 Pa (9 m) with a smooth rise of 59 Pa
  // in its first 150 s.
  const std::string name = GENERATE(std::string("s9plus_stationary_20min.csv"),
                                    std::string("s9plus_stationary_tonga_wave.csv"));
  CAPTURE(name);
  BarometricFloorEstimator estimator;
  CHECK(events_of(name, estimator).empty());
  CHECK(estimator.mixture().floors().size() == 1);
}

TEST_CASE("real stair racer: 33 climbs of 42 floors and 33 rides down, logged every 24 s", "[floors][real]") {
  BarometricFloorEstimator estimator;
  const auto events = events_of("everest_stairs.csv", estimator);
  std::vector<FloorTransition> climbs, descents;
  for (const auto& e : events) {
    if (e.height_change_m > 100.0) climbs.push_back(e);
    if (e.height_change_m < -100.0) descents.push_back(e);
  }
  // 42 floors of the Marriott Warsaw, 136.5 m by the author's README
  // (tests/data/README.md): 1,566 Pa between bottom and top.
  REQUIRE(climbs.size() == 33);
  REQUIRE(descents.size() == 33);
  std::map<int, int> tops, bottoms;
  for (const auto& c : climbs) {
    CHECK(c.kind == TransitionKind::kStairs);
    CHECK(c.height_change_m == Approx(136.5).epsilon(0.1));
    ++tops[c.to_floor];
  }
  for (const auto& d : descents) {
    CHECK(d.kind == TransitionKind::kElevator);
    CHECK(d.height_change_m == Approx(-136.5).epsilon(0.1));
    ++bottoms[d.to_floor];
  }
  // Every climb ends on one top floor and every ride on one bottom floor:
  // the top-to-bottom difference of the rides varies from 1,528 to 1,563 Pa
  // over the ten hours, and a fixed match radius took the top for a second
  // floor 4.9 m higher, the bottom for a second floor 4.3 m higher
  // (FloorEstimatorParams::height_scale_sigma).
  CHECK(events.size() == climbs.size() + descents.size());
  CHECK(tops.size() == 1);
  CHECK(bottoms.size() == 1);
  CHECK(estimator.mixture().floors().size() == 2);
  // With the scale term off, the old split comes back: the test can fail.
  travkit::floors::FloorEstimatorParams fixed_radius;
  fixed_radius.height_scale_sigma = 0.0;
  BarometricFloorEstimator split(fixed_radius);
  events_of("everest_stairs.csv", split);
  CHECK(split.mixture().floors().size() > 2);
}
