// FloorMapSet on real barometer logs (tests/data/baro/pa/, described in
// tests/data/README.md): a stair racer's 33 climbs of 42 floors, each with
// an elevator ride back down, and a phone's elevator ride from floor 1 to
// 11. The planar pose is synthetic: it walks a loop on each floor and, while
// the estimator says the height was changing (from its t_departure_s to its
// t_arrival_s, known from a first pass over the log, where FloorMapSet
// places a link's ends), it is on a flight of stairs or in an elevator at
// fixed places (from a sample before), and it waits at the stairs' head or
// in the car until the estimator's t_end_s. So the links must come out at those places, and the
// heights as the estimator measured them.
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/mapping/floor_map_set.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pressure_log.hpp"

using travkit::Pose2;
using travkit::floors::BarometricFloorEstimator;
using travkit::floors::FloorState;
using travkit::floors::FloorTransition;
using travkit::floors::TransitionKind;
using travkit::mapping::FloorLink;
using travkit::mapping::FloorMapSet;
using travkit::mapping::FloorMapSetParams;
using travkit::mapping::planar_distance;

namespace {

using Sample = test_data::PressureSample;

std::vector<Sample> read_pa_csv(const std::string& name) { return test_data::read_pressure_log(name); }

// The synthetic building, in the map frame all floors share.
const Pose2 kStairsLow{2.0, 3.0, 0.0};   // where the flight leaves the lower floor
const Pose2 kStairsHigh{4.0, 3.0, 0.0};  // where it reaches the upper one, 2 m on
const Pose2 kElevator{-5.0, 8.0, 1.0};

Pose2 synthetic_pose(double t_s, const std::vector<FloorTransition>& events) {
  // The set takes the pose of the newest sample at or before an instant,
  // and the phone samples once a second: the walker stands at the stairs'
  // foot or in the car from 1.5 s before the departure.
  constexpr double kLeadS = 1.5;
  for (const FloorTransition& e : events) {
    const double t0 = *e.t_departure_s, t1 = *e.t_arrival_s;
    if (t_s < t0 - kLeadS || t_s > e.t_end_s) continue;
    if (e.kind == TransitionKind::kElevator) return kElevator;
    const double f = t1 > t0 ? std::clamp((t_s - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
    const Pose2& from = e.height_change_m > 0.0 ? kStairsLow : kStairsHigh;
    const Pose2& to = e.height_change_m > 0.0 ? kStairsHigh : kStairsLow;
    return {from.x + f * (to.x - from.x), from.y + f * (to.y - from.y), 0.0};
  }
  // A loop of 3 m radius around (10, 10), once every two minutes: never near the stairs or the lift.
  const double a = 2.0 * 3.14159265358979 * std::fmod(t_s, 120.0) / 120.0;
  return {10.0 + 3.0 * std::cos(a), 10.0 + 3.0 * std::sin(a), a};
}

struct Run {
  std::vector<FloorTransition> events;  ///< the estimator's, first pass
  BarometricFloorEstimator estimator;   ///< second pass, run beside the set
  FloorMapSet set;
  std::size_t refused = 0;              ///< samples off any floor, where the scan was refused
  explicit Run(const FloorMapSetParams& p) : set(p) {}
};

void run_log(const std::string& name, Run& run) {
  const std::vector<Sample> samples = read_pa_csv(name);
  BarometricFloorEstimator first;
  for (const Sample& s : samples)
    if (const auto e = first.update(s.t_s, s.pressure_pa); e.transition) run.events.push_back(*e.transition);
  if (const auto last = first.finish()) run.events.push_back(*last);

  travkit::LaserScan scan;  // a wall 2 m around, inserted on whatever floor the set is on
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.angle_min = -3.14159f;
  scan.angle_increment = 0.05f;
  scan.ranges.assign(126, 2.0f);
  for (const Sample& s : samples) {
    const auto estimate = run.estimator.update(s.t_s, s.pressure_pa);
    const Pose2 pose = synthetic_pose(s.t_s, run.events);
    run.set.update(s.t_s, estimate, pose);
    if (!run.set.insert_scan(scan, pose)) ++run.refused;
  }
  run.set.finish(run.estimator.finish());
}

FloorMapSetParams building() {
  FloorMapSetParams p;
  p.width_cells = p.height_cells = 400;
  p.resolution_m = 0.1;
  p.origin = {-10.0, -10.0, 0.0};
  return p;
}

const FloorLink* link_of_kind(const FloorMapSet& set, TransitionKind kind) {
  for (const FloorLink& l : set.links())
    if (l.kind == kind) return &l;
  return nullptr;
}

}  // namespace

TEST_CASE("real stair racer log: two floors, one staircase link and one elevator link at their places",
          "[mapping][floor_map_set][real]") {
  Run run(building());
  run_log("everest_stairs.csv", run);
  // The badge logs every 19-67 s: six times the racer left the lift and
  // reached the stairs between two samples, so the estimator's last sample
  // before the climb (t_start_s) is the ride's first on the bottom floor
  // (its t_end_s), where the synthetic walker stands in the lift. The set
  // places such a climb's start there, as the data says: those climbs are a
  // link of their own, from the lift to the head of the stairs.
  std::size_t climbs = 0, rides = 0, from_lift = 0;
  for (std::size_t k = 0; k < run.events.size(); ++k) {
    const FloorTransition& e = run.events[k];
    climbs += e.kind == TransitionKind::kStairs ? 1 : 0;
    rides += e.kind == TransitionKind::kElevator ? 1 : 0;
    from_lift += k > 0 && e.kind == TransitionKind::kStairs && e.t_start_s == run.events[k - 1].t_end_s &&
                         run.events[k - 1].kind == TransitionKind::kElevator
                     ? 1
                     : 0;
  }
  REQUIRE(climbs > 0);
  REQUIRE(rides > 0);
  const FloorMapSet& set = run.set;
  CHECK(set.floors().size() == run.estimator.mixture().floors().size());
  CHECK(set.floors().size() == 2);
  CHECK(set.stats().transitions == run.events.size());
  CHECK(set.stats().transitions_not_linked == 0);

  // Each kind of trip always went the same way: one link each, every trip
  // merged into it, and the climbs that started at the lift.
  REQUIRE(set.links().size() == (from_lift > 0 ? 3u : 2u));
  const FloorLink* stairs = link_of_kind(set, TransitionKind::kStairs);
  const FloorLink* lift = link_of_kind(set, TransitionKind::kElevator);
  REQUIRE(stairs);
  REQUIRE(lift);
  CHECK(stairs->traversals == climbs - from_lift);
  CHECK(lift->traversals == rides);
  // The climbs go up: the stairs link starts on the lower floor at the
  // flight's foot and ends on the upper one at its head.
  CHECK(planar_distance(stairs->pose_a, kStairsLow) < 1.0);
  CHECK(planar_distance(stairs->pose_b, kStairsHigh) < 1.0);
  CHECK(planar_distance(lift->pose_a, kElevator) < 1.0);
  CHECK(planar_distance(lift->pose_b, kElevator) < 1.0);
  CHECK(lift->floor_a == stairs->floor_b);  // the rides go down from where the climbs end
  CHECK(lift->floor_b == stairs->floor_a);
  if (from_lift > 0) {
    const FloorLink& other = set.links()[2];
    CHECK(other.kind == TransitionKind::kStairs);
    CHECK(other.traversals == from_lift);
    CHECK(planar_distance(other.pose_a, kElevator) < 1.0);
    CHECK(planar_distance(other.pose_b, kStairsHigh) < 1.0);
  }

  // Heights: 42 floors, 136.5 m by the author's README, up from the foot.
  const double low = set.find_floor(stairs->floor_a)->height_m, high = set.find_floor(stairs->floor_b)->height_m;
  CHECK(high - low == Approx(136.5).epsilon(0.1));
  CHECK(stairs->height_change_m == Approx(136.5).epsilon(0.1));
  CHECK(lift->height_change_m == Approx(-136.5).epsilon(0.1));
  // The set keeps the first climb's height; the estimator's own heights now,
  // after ten hours of drift tracking, agree within the spread of the rides
  // (1,528 to 1,563 Pa, 3 m: tests/floors/test_real_barometer_logs.cpp).
  for (const auto& [id, floor] : set.floors()) {
    CAPTURE(id);
    CHECK(std::abs(floor.height_m - run.estimator.height_above_first_m(id)) < 4.0);
  }
  // Scans were refused exactly while the set was on no floor: warm-up and the trips.
  CHECK(set.stats().refused_on_stairs + set.stats().refused_unknown == run.refused);
  CHECK(set.stats().refused_on_stairs > 0);
  CHECK(set.stats().scans_inserted > 0);
}

TEST_CASE("real phone log: the ride from floor 1 to floor 11 is one elevator link at the lift",
          "[mapping][floor_map_set][real]") {
  Run run(building());
  run_log("falcon_ssw_a_1_11.csv", run);
  REQUIRE(run.events.size() == 1);
  const FloorMapSet& set = run.set;
  CHECK(set.floors().size() == 2);
  REQUIRE(set.links().size() == 1);
  const FloorLink& ride = set.links()[0];
  CHECK(ride.kind == TransitionKind::kElevator);
  CHECK(ride.traversals == 1);
  CHECK(planar_distance(ride.pose_a, kElevator) < 1.0);
  CHECK(planar_distance(ride.pose_b, kElevator) < 1.0);
  // About 41 m up by the phone's own relative altitude (tests/data/README.md).
  CHECK(set.find_floor(ride.floor_b)->height_m - set.find_floor(ride.floor_a)->height_m ==
        Approx(41.1).epsilon(0.1));
  CHECK(set.find_floor(ride.floor_b)->height_m == Approx(run.events[0].height_change_m));
  const auto ends = set.link_ends(ride.floor_b);
  REQUIRE(ends.size() == 1);
  CHECK(ends[0].other_floor == ride.floor_a);
  CHECK(ends[0].height_change_m < 0.0);
  CHECK(set.current_floor() == ride.floor_b);
}
