#include "experiments/building_floors.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

#include "experiments/building_floors_scoring.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_route.hpp"

using travkit::experiments::BuildingFloorsRun;
using travkit::experiments::FloorScore;
using travkit::experiments::TransitionCheck;
using travkit::sim::MoveKind;

namespace {

// The paper-like route (18 changes of floor, 31 minutes) is mapped once per
// test binary: about 3 s at -O2.
struct Fixture {
  travkit::sim::Building building = travkit::sim::make_building();
  travkit::sim::BuildingRoute route = travkit::sim::make_building_route(building);
  BuildingFloorsRun run = travkit::experiments::run_building_floors(building, route);
  std::map<int, int> levels = travkit::experiments::levels_of_floors(run.maps, building, 0);
  std::vector<FloorScore> scores = travkit::experiments::score_floors(run.maps, building, 0);
  std::vector<travkit::mapping::OccupancyGrid> truths = travkit::experiments::building_truths(
      building, run.single_grid, travkit::experiments::BuildingScoreOptions{}.truth_band);
  std::vector<TransitionCheck> checks =
      travkit::experiments::check_transitions(run.maps, run.reported, route, levels);
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

FloorScore score_as(const travkit::mapping::OccupancyGrid& map, int level) {
  travkit::mapping::TraversableAreaSolver solver;
  return travkit::experiments::score_floor_map(map, fixture().truths, level, {}, solver);
}

// Table IV's bound on a floor map's traversable area: within 8 % of its
// level's truth. A floor's own map must meet it; the controls must not.
constexpr double kTraversableTolerance = 0.08;

double planar(const travkit::Pose2& p, const Eigen::Vector2d& q) { return std::hypot(p.x - q.x(), p.y - q.y()); }

}  // namespace

TEST_CASE("building floors: one floor id per level, at the level's height", "[experiments][building]") {
  const Fixture& f = fixture();
  REQUIRE(f.run.maps.floors().size() == f.building.floors.size());
  std::set<int> levels;
  for (const auto& [id, level] : f.levels) {
    INFO("floor id " << id << " height " << f.run.maps.find_floor(id)->height_m << " m");
    CHECK(level >= 0);
    levels.insert(level);
  }
  CHECK(levels.size() == f.building.floors.size());
  REQUIRE(f.scores.size() == 3);
  for (const FloorScore& s : f.scores) {
    INFO("level " << s.level << ": " << s.height_m << " m, truth " << s.true_height_m << " m");
    CHECK(std::abs(s.height_m - s.true_height_m) < 0.3);  // measured -0.09 and -0.19 m (seed 1)
  }
  // Every scan reached a floor's grid or was refused between floors or in the estimator's warm-up.
  const auto& st = f.run.maps.stats();
  CHECK(st.scans_inserted + st.refused_on_stairs + st.refused_unknown == f.run.scans);
  CHECK(st.refused_on_stairs > 300);
}

TEST_CASE("building floors: each floor's map against its level's truth by Table IV's measures", "[experiments][building]") {
  for (const FloorScore& s : fixture().scores) {
    const auto& m = s.table4;
    INFO("level " << s.level << ": traversable " << m.traversable_m2 << " m^2, truth " << m.ground_truth_m2
                  << " m^2, wrongly traversable " << m.wrongly_traversable_m2 << " m^2, other floors' walls "
                  << s.other_floor_walls_m2 << " m^2");
    CHECK(m.ground_truth_m2 > 250.0);
    // Measured -3.5, -4.2, -5.2%: the parts no tour looked into.
    CHECK(std::abs(m.traversable_m2 - m.ground_truth_m2) < kTraversableTolerance * m.ground_truth_m2);
    // Measured 0.47, 0.93, 0 m^2: steps seen from above in the first
    // seconds of a climb, before the barometer tells the climb started.
    CHECK(m.wrongly_traversable_m2 < 1.5);
    CHECK(s.other_floor_walls_m2 < 0.05);  // measured 0
  }
}

TEST_CASE("building floors: a floor's map scored as another level's, and one grid for all, fail the same measures",
          "[experiments][building]") {
  const Fixture& f = fixture();
  for (const FloorScore& own : f.scores) {
    const travkit::mapping::OccupancyGrid& map = f.run.maps.find_floor(own.floor_id)->grid;
    for (int level = 0; level < 3; ++level) {
      if (level == own.level) continue;
      const FloorScore other = score_as(map, level);
      INFO("level " << own.level << "'s map as level " << level << "'s: wrongly traversable "
                    << other.table4.wrongly_traversable_m2 << " m^2, walls " << other.other_floor_walls_m2 << " m^2");
      CHECK(other.table4.wrongly_traversable_m2 > 5.0);  // measured 8.4 to 16.9
      CHECK(other.table4.wrongly_traversable_m2 > 4.0 * own.table4.wrongly_traversable_m2);
      CHECK(other.other_floor_walls_m2 > 1.0);  // measured 2.3 to 4.7
    }
  }
  // All floors' scans in one grid: other levels' walls cut the rooms off.
  for (int level = 0; level < 3; ++level) {
    const FloorScore one = score_as(f.run.single_grid, level);
    INFO("one grid as level " << level << ": traversable " << one.table4.traversable_m2 << " of "
                              << one.table4.ground_truth_m2 << " m^2, other floors' walls " << one.other_floor_walls_m2);
    // Measured 85-87 % (seeds 1, 3, 4, 5) and 88-90 % (seed 2, where one room
    // more stays joined): short of the bound a floor's own map meets.
    CHECK(one.table4.traversable_m2 < (1.0 - kTraversableTolerance) * one.table4.ground_truth_m2);
    CHECK(one.other_floor_walls_m2 > 1.0);                                 // measured 1.5 to 2.6 m^2
    CHECK(one.table4.wrongly_traversable_m2 > 2.0);                        // measured 3.3 to 13.1 m^2
  }
}

TEST_CASE("building floors: every change of floor reported between the right levels, by the right way",
          "[experiments][building]") {
  const Fixture& f = fixture();
  REQUIRE(f.checks.size() == 18);
  CHECK(f.run.reported.size() == 18);
  CHECK(f.run.maps.stats().transitions == 18);
  CHECK(f.run.maps.stats().transitions_not_linked == 0);
  for (const TransitionCheck& c : f.checks) {
    INFO((c.truth.kind == MoveKind::kStairs ? "stairs " : "lift ") << c.truth.from_level << " -> " << c.truth.to_level
                                                                   << " at " << c.truth.t_start_s << " s");
    CHECK(c.report.has_value());
    CHECK(c.kind_ok);
    if (c.truth.kind == MoveKind::kElevator) {
      // The rider stands in the car before and after the ride.
      CHECK(c.trip_from_error_m < 0.1);
      CHECK(c.trip_to_error_m < 0.1);
    } else {
      // Placed at t_departure_s and t_arrival_s, the low-pass's lags undone
      // (at t_start_s the trips started 0.66-1.13 m up the flight, and one
      // in ten ended 3-4 m out in the corridor, seeds 1-3). Measured at
      // most 0.53 m at the start and 0.68 m at the end (seeds 1-3).
      CHECK(c.trip_from_error_m < 1.0);
      CHECK(c.trip_to_error_m < 1.0);
    }
  }
}

TEST_CASE("building floors: the links lie at the stairs and the lift, within 1 m of the true places",
          "[experiments][building]") {
  const Fixture& f = fixture();
  // Six ways: stairs and lift between each pair of the three levels.
  std::set<std::pair<std::pair<int, int>, bool>> ways;
  for (const TransitionCheck& c : f.checks) {
    ways.insert({{std::min(c.truth.from_level, c.truth.to_level), std::max(c.truth.from_level, c.truth.to_level)},
                 c.truth.kind == MoveKind::kElevator});
    INFO((c.truth.kind == MoveKind::kStairs ? "stairs " : "lift ") << c.truth.from_level << " -> " << c.truth.to_level
                                                                   << " at " << c.truth.t_start_s << " s: link ends "
                                                                   << c.link_from_error_m << " and "
                                                                   << c.link_to_error_m << " m off");
    REQUIRE(c.link.has_value());
    // Measured at most 0.25, 0.42 and 0.32 m (seeds 1-3); the lift's 0.
    CHECK(c.link_from_error_m < 1.0);
    CHECK(c.link_to_error_m < 1.0);
  }
  CHECK(ways.size() == 6);
  // Every link is one of those ways at its places.
  std::size_t misplaced = 0;
  for (std::size_t k = 0; k < f.run.maps.links().size(); ++k) {
    const travkit::mapping::FloorLink& l = f.run.maps.links()[k];
    const int a = f.levels.at(l.floor_a), b = f.levels.at(l.floor_b);
    const MoveKind kind = l.kind == travkit::floors::TransitionKind::kElevator ? MoveKind::kElevator : MoveKind::kStairs;
    const auto places = travkit::sim::transition_places(kind, a, b);
    const double error = std::max(planar(l.pose_a, places.first), planar(l.pose_b, places.second));
    INFO("link " << k << " levels " << a << " - " << b << ", " << l.traversals << " trips, " << error << " m off");
    CHECK(error < 1.0);
    misplaced += error < 1.0 ? 0 : 1;
  }
  // A late plateau (seed 1: level 1 to 0 at 487 s, whose t_end_s came 12.5 s
  // after the walker reached the floor) no longer makes a trip a link of its
  // own in the corridor: the arrival is dated where the low-pass settled.
  CHECK(misplaced == 0);
  CHECK(f.run.maps.links().size() == ways.size());
}
