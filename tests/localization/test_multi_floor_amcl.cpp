#include "travkit/localization/multi_floor_amcl.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "amcl_test_world.hpp"
#include "count_grid.hpp"
#include "floor_events.hpp"
#include "travkit/mapping/floor_map_set.hpp"
#include "travkit/sim/path.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::floors::FloorEstimate;
using travkit::floors::FloorTransition;
using travkit::localization::AmclParams;
using travkit::localization::AmclStatus;
using travkit::localization::FloorEntry;
using travkit::localization::FloorPhase;
using travkit::localization::MultiFloorAmcl;
using travkit::localization::MultiFloorAmclParams;
using travkit::mapping::FloorLink;
using travkit::mapping::FloorMapSet;
using travkit::mapping::OccupancyGrid;
using Localiser = MultiFloorAmcl<FloorMapSet>;
using test_floors::on_floor;
using test_floors::on_stairs;

namespace {

constexpr double kPi = travkit::kPi<double>;

// Two floors of one 16 m x 12 m building, 5 cm cells, origin (0, 0): the
// same outer walls, different rooms and pillars. A staircase leaves floor 0
// at (14.5, 1.5) and arrives on floor 1 at (14.5, 2.0) facing -x; a lift
// joins both floors at (1.5, 10.5).
constexpr int kWidth = 320, kHeight = 240;
constexpr double kResolution = 0.05;
const Pose2 kStairsFloor0{14.5, 1.5, -kPi / 2.0};
const Pose2 kStairsFloor1{14.5, 2.0, kPi};
// The link's mean arrival end is not where this trip arrives: other trips
// were merged into it.
const Pose2 kStairsLinkEnd1{14.8, 1.75, kPi - 0.1};

void box(OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      const Eigen::Vector2d c = grid.cell_center(i, j);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid.set_probability(i, j, 1.0f);
    }
  }
}

OccupancyGrid floor_grid(int floor) {
  OccupancyGrid g(kWidth, kHeight, kResolution);
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) g.set_probability(i, j, 0.0f);
  }
  box(g, 0.0, 0.0, 16.0, 0.1);  // the outer walls
  box(g, 0.0, 11.9, 16.0, 12.0);
  box(g, 0.0, 0.0, 0.1, 12.0);
  box(g, 15.9, 0.0, 16.0, 12.0);
  if (floor == 0) {  // a wall at y = 6 with a door, one at x = 10 with a door, four pillars
    box(g, 0.0, 5.9, 4.0, 6.1);
    box(g, 5.5, 5.9, 10.0, 6.1);
    box(g, 9.9, 0.0, 10.1, 2.5);
    box(g, 9.9, 4.0, 10.1, 9.0);
    box(g, 2.0, 2.0, 2.4, 2.4);
    box(g, 7.0, 3.0, 7.6, 3.3);
    box(g, 3.0, 9.0, 4.0, 9.5);
    box(g, 12.5, 7.0, 13.0, 7.5);
  } else {  // a wall at x = 6 with a door, one at y = 4 with a door, other pillars
    box(g, 5.9, 0.0, 6.1, 7.0);
    box(g, 5.9, 8.5, 6.1, 12.0);
    box(g, 6.0, 3.9, 11.0, 4.1);
    box(g, 12.5, 3.9, 16.0, 4.1);
    box(g, 2.0, 5.0, 2.5, 5.5);
    box(g, 8.0, 6.0, 8.4, 6.8);
    box(g, 13.5, 6.0, 14.0, 6.3);
    box(g, 3.0, 1.0, 4.0, 1.3);
  }
  return g;
}

/// The building's maps; with `links`, the lift (link 0) and the stairs (link 1).
FloorMapSet building(bool links) {
  travkit::mapping::FloorMapSetParams p;
  p.width_cells = kWidth;
  p.height_cells = kHeight;
  p.resolution_m = kResolution;
  p.origin = Pose2{0.0, 0.0, 0.0};
  FloorMapSet set(p);
  set.add_floor(0, 0.0, floor_grid(0));
  set.add_floor(1, 3.2, floor_grid(1));
  if (links) {
    FloorLink lift;
    lift.floor_a = 0;
    lift.floor_b = 1;
    lift.pose_a = lift.pose_b = Pose2{1.5, 10.5, 0.0};
    lift.kind = travkit::floors::TransitionKind::kElevator;
    lift.height_change_m = 3.2;
    set.add_link(lift);
    FloorLink stairs;
    stairs.floor_a = 1;  // first climbed down: the ends are named from floor 1
    stairs.floor_b = 0;
    stairs.pose_a = kStairsLinkEnd1;
    stairs.pose_b = Pose2{14.4, 1.6, -kPi / 2.0};
    stairs.height_change_m = -3.2;
    set.add_link(stairs);
  }
  return set;
}

/// Poses every 0.1 m along waypoints that keep 0.3 m from every obstacle.
std::vector<Pose2> route(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& waypoints) {
  const amcl_test::Clearance clearance(grid);
  for (std::size_t k = 1; k < waypoints.size(); ++k) REQUIRE(clearance.along(waypoints[k - 1], waypoints[k]) >= 0.3);
  return travkit::sim::sample_path(waypoints, 0.1);
}

std::vector<Pose2> floor0_route(const OccupancyGrid& grid) {  // 25 m, ends at the stairs
  return route(grid, {{2.0, 4.0}, {4.75, 4.5}, {4.75, 8.0}, {8.0, 10.0}, {12.0, 10.5}, {14.5, 9.0}, {14.5, 1.5}});
}

std::vector<Pose2> floor1_route(const OccupancyGrid& grid) {  // 28 m from the stairs' landing
  return route(grid, {{14.5, 2.0}, {11.75, 2.0}, {11.75, 6.0}, {9.5, 7.75}, {4.0, 7.75}, {3.0, 10.0}, {4.5, 3.0},
                      {1.5, 2.5}});
}

/// The climb as the odometry sees it: the flight's footprint, from the
/// end on floor 0 to the landing on floor 1.
std::vector<Pose2> stairs() {
  std::vector<Pose2> poses;
  for (int k = 0; k <= 20; ++k) {
    const double s = k / 20.0;
    poses.push_back({kStairsFloor0.x + s * (kStairsFloor1.x - kStairsFloor0.x),
                     kStairsFloor0.y + s * (kStairsFloor1.y - kStairsFloor0.y),
                     travkit::wrap_to_pi(kStairsFloor0.yaw + s * (-kPi / 2.0))});
  }
  poses.back() = kStairsFloor1;
  return poses;
}

struct Errors {
  std::size_t updates = 0;
  double rms_m = 0.0, rms_deg = 0.0, max_m = 0.0;
  double good_since_m = -1.0;  ///< [m] driven before the estimate was within 0.2 m, 5 deg to the end; -1: never
  double rms_after_m = 0.0, rms_after_deg = 0.0;  ///< over the updates from good_since_m on
  std::size_t updates_after = 0;
};

/// The error measures of test_amcl.cpp over a run's updates.
class ErrorLog {
 public:
  void add(const Pose2& estimate, const Pose2& truth, double driven_m) {
    const double d = std::hypot(estimate.x - truth.x, estimate.y - truth.y);
    const double a = travkit::angle_difference(estimate.yaw, truth.yaw);
    samples_.push_back({d, a, driven_m});
  }
  [[nodiscard]] Errors summary() const {
    Errors e;
    e.updates = samples_.size();
    double se = 0.0, sa = 0.0;
    std::size_t first_good = samples_.size();
    for (std::size_t k = 0; k < samples_.size(); ++k) {
      const Sample& s = samples_[k];
      se += s.d * s.d;
      sa += s.a * s.a;
      e.max_m = std::max(e.max_m, s.d);
      const bool good = s.d < 0.2 && std::abs(s.a) < travkit::deg_to_rad(5.0);
      if (!good) first_good = samples_.size();
      if (good && first_good == samples_.size()) first_good = k;
    }
    if (e.updates == 0) return e;
    e.rms_m = std::sqrt(se / double(e.updates));
    e.rms_deg = travkit::rad_to_deg(std::sqrt(sa / double(e.updates)));
    if (first_good == samples_.size()) return e;
    e.good_since_m = samples_[first_good].driven;
    double se_after = 0.0, sa_after = 0.0;
    for (std::size_t k = first_good; k < samples_.size(); ++k) {
      se_after += samples_[k].d * samples_[k].d;
      sa_after += samples_[k].a * samples_[k].a;
    }
    e.updates_after = samples_.size() - first_good;
    e.rms_after_m = std::sqrt(se_after / double(e.updates_after));
    e.rms_after_deg = travkit::rad_to_deg(std::sqrt(sa_after / double(e.updates_after)));
    return e;
  }

 private:
  struct Sample {
    double d, a, driven;
  };
  std::vector<Sample> samples_;
};

struct Trip {
  Errors floor0, floor1;
};

FloorTransition climb(double t_start_s, double t_end_s) {
  FloorTransition t;
  t.t_start_s = t_start_s;
  t.t_end_s = t_end_s;
  t.from_floor = 0;
  t.to_floor = 1;
  t.height_change_m = 3.2;
  return t;
}

constexpr std::size_t kWalkBeforeEvent = 15;
constexpr std::size_t kGlobalParticles = 5000;  // 1.5 m on floor 1 before the estimator reports the climb

/// Floor 0's route, the stairs, floor 1's route; the estimator's events are
/// given to `loc` when `floor_events` (else it never hears of the climb).
/// Scans are ray-cast in the floor the robot is on (the stairwell's in
/// floor 1's grid), 0.1 s and 0.1 m apart.
Trip drive(Localiser& loc, const FloorMapSet& maps, bool floor_events, std::uint64_t seed) {
  const OccupancyGrid& grid0 = maps.find_floor(0)->grid;
  const OccupancyGrid& grid1 = maps.find_floor(1)->grid;
  const amcl_test::World world0 = amcl_test::grid_world(grid0), world1 = amcl_test::grid_world(grid1);
  const std::vector<Pose2> leg0 = floor0_route(grid0), climb_poses = stairs(), leg1 = floor1_route(grid1);
  amcl_test::OdometrySim odometry(seed);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, seed + 1);
  LaserScan scan;
  ErrorLog log0, log1;
  double t = 0.0, driven = 0.0, t_left = 0.0, t_arrived = 0.0;
  Pose2 previous = leg0.front();
  const auto step = [&](const Pose2& truth, const amcl_test::World& world) {
    const Pose2 odom = t == 0.0 ? odometry.pose() : odometry.step(previous, truth);
    driven += std::hypot(truth.x - previous.x, truth.y - previous.y);
    previous = truth;
    world.scan(truth, noise, scan);
    scan.stamp = t;
    const bool ran = loc.update(odom, scan, Pose2{});
    t += 0.1;
    return ran;
  };
  for (const Pose2& truth : leg0) {
    if (step(truth, world0)) log0.add(loc.pose(), truth, driven);
  }
  t_left = t - 0.1;
  if (floor_events) loc.update_floor(on_stairs());
  for (std::size_t k = 1; k < climb_poses.size(); ++k) step(climb_poses[k], world1);
  t_arrived = t - 0.1;  // the last stairs pose is the landing, the first on floor 1's level
  driven = 0.0;
  for (std::size_t k = 1; k < leg1.size(); ++k) {
    if (k == kWalkBeforeEvent && floor_events) {
      FloorEstimate arrived = on_floor(1);
      arrived.transition = climb(t_left, t_arrived);
      loc.update_floor(arrived);
    }
    const bool ran = step(leg1[k], world1);
    if (ran && k >= kWalkBeforeEvent) log1.add(loc.pose(), leg1[k], driven);
  }
  return {log0.summary(), log1.summary()};
}

AmclParams amcl_params(std::size_t max_particles) {
  AmclParams p;
  p.min_particles = 300;
  p.max_particles = max_particles;
  return p;
}

void print(const char* what, const Errors& e) {
  UNSCOPED_INFO(what << ": " << e.updates << " updates, RMS " << e.rms_m << " m " << e.rms_deg << " deg, max "
                     << e.max_m << " m; within 0.2 m, 5 deg from " << e.good_since_m << " m on, RMS then "
                     << e.rms_after_m << " m " << e.rms_after_deg << " deg over " << e.updates_after << " updates");
}

const Eigen::Matrix3d kStartCovariance = Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal();

// Seeds 1..last: a localiser with `particles` started at floor 0's first
// route pose, driven over the trip (with or without the floor events),
// its errors printed for a failing check, and check(loc, trip) run with
// the seed in its messages.
template <class Check>
void for_each_seeded_trip(const FloorMapSet& maps, std::size_t particles, const MultiFloorAmclParams& params,
                          bool floor_events, std::uint64_t last, Check&& check) {
  for (std::uint64_t seed = 1; seed <= last; ++seed) {
    Localiser loc(maps, amcl_params(particles), params, seed);
    loc.initialize(0, floor0_route(maps.find_floor(0)->grid).front(), kStartCovariance);
    const Trip trip = drive(loc, maps, floor_events, seed);
    print("floor 0", trip.floor0);
    print("floor 1", trip.floor1);
    INFO("seed " << seed);
    check(loc, trip);
  }
}

}  // namespace

TEST_CASE("MultiFloorAmcl switches to floor 1's map at the stairs' landing and tracks there",
          "[localization][amcl][floors]") {
  const FloorMapSet maps = building(true);
  for_each_seeded_trip(maps, 2000, MultiFloorAmclParams{}, true, 3, [&](const Localiser& loc, const Trip& trip) {
    // Floor 0: the tracking of test_amcl.cpp.
    REQUIRE(trip.floor0.rms_m <= 0.10);
    REQUIRE(trip.floor0.rms_deg <= 3.0);
    // The switch, at the stairs (link 1, not the lift), started at the
    // landing and caught up through the scans of the 1.5 m walked since.
    REQUIRE(loc.current_floor() == 1);
    REQUIRE(loc.status().phase == FloorPhase::kOnFloor);
    REQUIRE(loc.status().floor == 1);
    REQUIRE(loc.status().entry == FloorEntry::kAtLink);
    REQUIRE(loc.status().link == std::size_t(1));
    REQUIRE(loc.stats().inits_at_link == 1);
    REQUIRE(loc.stats().arrivals_replayed == 1);
    REQUIRE(loc.stats().scans_replayed == kWalkBeforeEvent);  // the landing's scan and the 14 after it
    REQUIRE(loc.stats().arrivals_moved_by_odometry == 0);
    REQUIRE(loc.stats().scans_between_floors == 20 + kWalkBeforeEvent - 1);
    REQUIRE(loc.stats().floor_maps_built == 2);
    // Floor 1: within 0.2 m and 5 deg from its first update after the event
    // on (1.5 m past the landing; the replay left the filter at the scan
    // before the event, so that update comes at most one motion threshold,
    // 0.2 m, later), and the tracking of test_amcl.cpp over all its updates.
    REQUIRE(trip.floor1.good_since_m >= 0.1 * kWalkBeforeEvent - 1e-9);
    REQUIRE(trip.floor1.good_since_m <= 0.1 * kWalkBeforeEvent + 0.2 + 1e-9);
    REQUIRE(trip.floor1.updates > 100);
    REQUIRE(trip.floor1.rms_m <= 0.10);
    REQUIRE(trip.floor1.rms_deg <= 3.0);
  });
}

TEST_CASE("MultiFloorAmcl that is not told of the climb is lost on floor 1", "[localization][amcl][floors]") {
  // The control of the case above: the same trips, the floor events withheld,
  // so floor 0's map is matched to floor 1's scans.
  const FloorMapSet maps = building(true);
  for_each_seeded_trip(maps, 2000, MultiFloorAmclParams{}, false, 3, [&](const Localiser& loc, const Trip& trip) {
    REQUIRE(trip.floor0.rms_m <= 0.10);
    REQUIRE(loc.current_floor() == 0);
    REQUIRE(trip.floor1.rms_m > 0.10);
  });
}

TEST_CASE("MultiFloorAmcl without replay moves the link's end on by the odometry since the landing",
          "[localization][amcl][floors]") {
  const FloorMapSet maps = building(true);
  MultiFloorAmclParams params;
  params.max_replay_scans = 0;
  for_each_seeded_trip(maps, 2000, params, true, 3, [&](const Localiser& loc, const Trip& trip) {
    REQUIRE(loc.status().entry == FloorEntry::kAtLink);
    REQUIRE(loc.stats().arrivals_moved_by_odometry == 1);
    REQUIRE(loc.stats().arrivals_replayed == 0);
    REQUIRE(loc.stats().scans_replayed == 0);
    // 1.5 m of dead reckoning is well inside the arrival's spread.
    REQUIRE(trip.floor1.rms_m <= 0.10);
    REQUIRE(trip.floor1.rms_deg <= 3.0);
  });
}

TEST_CASE("MultiFloorAmcl starts globally on floor 1 when no link is known", "[localization][amcl][floors]") {
  const FloorMapSet maps = building(false);
  const auto converged = [&](const Localiser& loc, const Trip& trip) {
    REQUIRE(loc.status().entry == FloorEntry::kGlobalNoLink);
    REQUIRE(loc.status().floor == 1);
    REQUIRE_FALSE(loc.status().link);
    REQUIRE(loc.stats().inits_global == 1);
    REQUIRE(loc.stats().inits_at_link == 0);
    // Converged as test_amcl.cpp's global trials are (within 0.2 m and 5 deg
    // at every update to the end), within 6 m of the event (measured: at the
    // first update on 3 seeds of 10, at most 3.8 m on), with AMCL's default
    // 5,000 particles; then the tracking limits of test_amcl.cpp.
    REQUIRE(trip.floor1.good_since_m >= 0.0);
    REQUIRE(trip.floor1.good_since_m <= 0.1 * kWalkBeforeEvent + 6.0);
    REQUIRE(trip.floor1.updates_after > 80);
    REQUIRE(trip.floor1.rms_after_m <= 0.10);
    REQUIRE(trip.floor1.rms_after_deg <= 3.0);
  };
  for_each_seeded_trip(maps, kGlobalParticles, MultiFloorAmclParams{}, true, 10, converged);
}

namespace {

/// A scan of nothing but a wall 2 m ahead, enough for AMCL to run.
LaserScan small_scan(double stamp) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.range_min = 0.1f;
  scan.range_max = 25.0f;
  scan.angle_min = -0.5f;
  scan.angle_increment = 0.01f;
  scan.angle_max = -0.5f + 0.01f * 99.0f;
  scan.ranges.assign(100, 2.0f);
  return scan;
}

FloorTransition transition(int from, int to) {
  FloorTransition t;
  t.from_floor = from;
  t.to_floor = to;
  return t;
}

}  // namespace

TEST_CASE("MultiFloorAmcl floor events, states and bad input", "[localization][amcl][floors]") {
  FloorMapSet maps = building(true);
  maps.add_floor(3, 9.6, OccupancyGrid(kWidth, kHeight, kResolution));  // mapped nothing yet: no free cell
  Localiser loc(maps, amcl_params(1000), {}, 7);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const LaserScan scan = small_scan(1.0);

  // Before any start nothing runs; a start needs a floor with a map.
  REQUIRE_FALSE(loc.update(Pose2{}, scan, Pose2{}));
  REQUIRE(loc.phase() == FloorPhase::kNotInitialized);
  REQUIRE_THROWS_AS(loc.initialize(7, Pose2{2.0, 4.0, 0.0}, kStartCovariance), travkit::Error);
  REQUIRE_THROWS_AS(loc.initialize_global(3), travkit::Error);
  loc.initialize(0, Pose2{2.0, 4.0, 0.0}, kStartCovariance);
  REQUIRE(loc.status().phase == FloorPhase::kOnFloor);
  REQUIRE(loc.status().entry == FloorEntry::kGivenPose);
  REQUIRE(loc.current_floor() == 0);
  REQUIRE(loc.filter() == loc.floor_filter(0));
  REQUIRE(loc.update(Pose2{10.0, 0.0, 0.0}, scan, Pose2{}));
  REQUIRE(loc.status().updates_on_floor == 1);

  // Bad events throw and change nothing.
  REQUIRE_THROWS_AS(loc.take_transition(transition(0, 0)), travkit::Error);
  FloorEstimate mismatched = on_floor(0);
  mismatched.transition = transition(0, 1);
  REQUIRE_THROWS_AS(loc.update_floor(mismatched), travkit::Error);
  REQUIRE(loc.current_floor() == 0);
  REQUIRE(loc.status().entry == FloorEntry::kGivenPose);
  REQUIRE(loc.stats().transitions == 0);
  FloorEstimate rejected = on_floor(1);
  rejected.status = travkit::floors::SampleStatus::kRejectedNotFinite;
  loc.update_floor(rejected);
  REQUIRE(loc.current_floor() == 0);
  REQUIRE(loc.stats().floor_estimates_ignored == 1);

  // Non-finite odometry on a floor: AMCL's status, its state kept.
  REQUIRE_FALSE(loc.update(Pose2{nan, 0.0, 0.0}, small_scan(2.0), Pose2{}));
  REQUIRE(loc.status().amcl == AmclStatus::kOdometryRejected);
  REQUIRE(loc.filter()->rejected_updates() == 1);
  REQUIRE(travkit::is_finite(loc.pose()));

  // Stairs, and back onto the floor left: the same filter carries on.
  loc.update_floor(on_stairs());
  REQUIRE(loc.phase() == FloorPhase::kBetweenFloors);
  REQUIRE(loc.status().floor == 0);  // the floor left
  REQUIRE_FALSE(loc.current_floor());
  REQUIRE(loc.filter() == nullptr);
  const Pose2 before = loc.pose();
  REQUIRE_FALSE(loc.update(Pose2{11.0, 0.0, 0.0}, small_scan(3.0), Pose2{}));  // 1 m ahead, not fused
  REQUIRE_FALSE(loc.update(Pose2{nan, 0.0, 0.0}, small_scan(4.0), Pose2{}));   // ignored
  REQUIRE(loc.stats().scans_between_floors == 2);
  const Pose2 reckoned = before.inverse() * loc.pose();
  REQUIRE(reckoned.x == Approx(1.0).margin(1e-9));
  REQUIRE(reckoned.y == Approx(0.0).margin(1e-9));
  loc.update_floor(on_floor(0));
  REQUIRE(loc.phase() == FloorPhase::kOnFloor);
  REQUIRE(loc.status().entry == FloorEntry::kGivenPose);
  REQUIRE(loc.stats().returns_to_same_floor == 1);
  REQUIRE(loc.stats().transitions == 0);

  // A floor without a map: a documented state, nothing fused, dead reckoning.
  loc.take_transition(transition(0, 5));
  REQUIRE(loc.phase() == FloorPhase::kNoMap);
  REQUIRE(loc.current_floor() == 5);
  REQUIRE(loc.status().entry == FloorEntry::kNone);
  REQUIRE(loc.stats().arrivals_without_map == 1);
  REQUIRE_FALSE(loc.update(Pose2{12.0, 0.0, 0.0}, small_scan(5.0), Pose2{}));
  REQUIRE(loc.stats().scans_without_map == 1);
  // A floor whose grid has no free cell is one without a map too, and its
  // filter is not kept (the grid may be mapped by the next visit).
  loc.take_transition(transition(5, 3));
  REQUIRE(loc.phase() == FloorPhase::kNoMap);
  REQUIRE(loc.stats().arrivals_without_map == 2);
  REQUIRE(loc.floor_filter(3) == nullptr);
  // Off it, to a mapped floor with no known link from it: global.
  loc.take_transition(transition(3, 1));
  REQUIRE(loc.phase() == FloorPhase::kOnFloor);
  REQUIRE(loc.status().entry == FloorEntry::kGlobalNoLink);
  REQUIRE(loc.filter()->particles().size() == 1000);

  // An on-floor estimate of another floor with no transition: global there.
  loc.update_floor(on_floor(0));
  REQUIRE(loc.current_floor() == 0);
  REQUIRE(loc.status().entry == FloorEntry::kGlobalNoLink);
  REQUIRE(loc.stats().floor_changes_without_transition == 1);

  // A transition from another floor than the filter is on, and one after a
  // gap, start globally even where a link is known.
  loc.take_transition(transition(1, 0));
  REQUIRE(loc.status().entry == FloorEntry::kGlobalNoLink);
  REQUIRE(loc.stats().transitions_from_other_floor == 1);
  loc.initialize(0, kStairsFloor0, kStartCovariance);
  FloorTransition after_gap = transition(0, 1);
  after_gap.after_gap = true;
  loc.take_transition(after_gap);
  REQUIRE(loc.status().entry == FloorEntry::kGlobalNoLink);
  REQUIRE(loc.stats().transitions_after_gap == 1);

  // Floors 0 and 1 were each built once however often the robot came back.
  REQUIRE(loc.stats().floor_maps_built == 4);  // 0, 1 and twice floor 3, never kept
  REQUIRE(loc.stats().inits_at_link == 0);
}

TEST_CASE("MultiFloorAmcl takes the nearest link, within max_link_distance_m", "[localization][amcl][floors]") {
  const FloorMapSet maps = building(true);
  const auto arrive_from = [&maps](const Pose2& left_from) {
    Localiser loc(maps, amcl_params(1000), {}, 3);
    loc.initialize(0, left_from, Eigen::Matrix3d::Identity() * 1e-6);
    loc.update_floor(on_stairs());
    FloorEstimate arrived = on_floor(1);
    arrived.transition = climb(0.0, 0.0);
    loc.update_floor(arrived);
    return std::make_pair(loc.status(), loc.filter()->estimate().pose);
  };
  // From beside the lift: the lift (link 0), its end on floor 1.
  const auto [lift, lift_pose] = arrive_from(Pose2{2.0, 10.0, 0.0});
  REQUIRE(lift.entry == FloorEntry::kAtLink);
  REQUIRE(lift.link == std::size_t(0));
  REQUIRE(std::hypot(lift_pose.x - 1.5, lift_pose.y - 10.5) < 0.1);
  // From the foot of the stairs: the stairs (link 1), its mean end on floor 1.
  const auto [flight, flight_pose] = arrive_from(Pose2{14.0, 2.0, 0.0});
  REQUIRE(flight.link == std::size_t(1));
  REQUIRE(std::hypot(flight_pose.x - kStairsLinkEnd1.x, flight_pose.y - kStairsLinkEnd1.y) < 0.1);
  // From the middle of the floor, more than 5 m from either: no known way, global.
  const auto [far, far_pose] = arrive_from(Pose2{8.0, 8.0, 0.0});
  REQUIRE(far.entry == FloorEntry::kGlobalNoLink);
  REQUIRE_FALSE(far.link);
}

namespace {

/// A map source of the user's own, without links: every arrival is global.
struct OneFloorEach {
  struct Floor {
    OccupancyGrid grid;
  };
  std::vector<Floor> floors;
  [[nodiscard]] const Floor* find_floor(int id) const {
    return id >= 0 && std::size_t(id) < floors.size() ? &floors[std::size_t(id)] : nullptr;
  }
};

}  // namespace

TEST_CASE("MultiFloorAmcl over a user's map source without links", "[localization][amcl][floors]") {
  using travkit::localization::has_link_ends_v;
  using travkit::localization::is_floor_map_source_v;
  STATIC_REQUIRE(is_floor_map_source_v<FloorMapSet>);
  STATIC_REQUIRE(has_link_ends_v<FloorMapSet>);
  STATIC_REQUIRE(is_floor_map_source_v<travkit::mapping::BasicFloorMapSet<test_grids::CountGrid>>);
  STATIC_REQUIRE(has_link_ends_v<travkit::mapping::BasicFloorMapSet<test_grids::CountGrid>>);
  STATIC_REQUIRE(is_floor_map_source_v<OneFloorEach>);
  STATIC_REQUIRE_FALSE(has_link_ends_v<OneFloorEach>);
  STATIC_REQUIRE_FALSE(is_floor_map_source_v<OccupancyGrid>);
  const OneFloorEach maps{{{floor_grid(0)}, {floor_grid(1)}}};
  MultiFloorAmcl<OneFloorEach> loc(maps, amcl_params(1000), {}, 5);
  loc.initialize(0, kStairsFloor0, kStartCovariance);
  loc.update_floor(on_stairs());
  FloorEstimate arrived = on_floor(1);
  arrived.transition = climb(0.0, 0.0);
  loc.update_floor(arrived);
  REQUIRE(loc.status().entry == FloorEntry::kGlobalNoLink);
  REQUIRE(loc.current_floor() == 1);
}

TEST_CASE("MultiFloorAmclParams validation names the field", "[localization][amcl][floors]") {
  const auto rejects = [](void (*change)(MultiFloorAmclParams&), const char* field) {
    MultiFloorAmclParams p;
    change(p);
    REQUIRE_THROWS_WITH(p.validate(), Catch::Contains(field));
  };
  rejects([](MultiFloorAmclParams& p) { p.link_std_xy_m = 0.0; }, "link_std_xy_m");
  rejects([](MultiFloorAmclParams& p) { p.link_std_yaw_rad = std::nan(""); }, "link_std_yaw_rad");
  rejects([](MultiFloorAmclParams& p) { p.max_link_distance_m = -1.0; }, "max_link_distance_m");
  rejects([](MultiFloorAmclParams& p) { p.max_odometry_age_s = -0.1; }, "max_odometry_age_s");
  rejects([](MultiFloorAmclParams& p) { p.odometry_history_s = 0.0; }, "odometry_history_s");
  rejects([](MultiFloorAmclParams& p) { p.max_odometry_poses = 0; }, "max_odometry_poses");
  REQUIRE_NOTHROW(MultiFloorAmclParams{}.validate());
  const FloorMapSet maps = building(false);
  MultiFloorAmclParams bad;
  bad.link_std_xy_m = 0.0;
  REQUIRE_THROWS_AS(Localiser(maps, amcl_params(1000), bad, 1), travkit::Error);
}
