#include "travkit/sim/building_route.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <set>
#include <vector>

#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_plan.hpp"
#include "travkit/sim/ground_truth_grid.hpp"

using travkit::sim::Building;
using travkit::sim::BuildingPlan;
using travkit::sim::BuildingRoute;
using travkit::sim::MoveKind;

namespace {

const Building& building() {
  static const Building b = travkit::sim::make_building();
  return b;
}
const BuildingRoute& route() {
  static const BuildingRoute r = travkit::sim::make_building_route(building());
  return r;
}

// What the 2D LiDAR plane (0.25 m) meets on `level`, on a 5 cm grid.
travkit::mapping::OccupancyGrid lidar_truth(int level) {
  travkit::mapping::OccupancyGrid grid = travkit::sim::grid_covering(BuildingPlan::interior(), 0.05, 0.5);
  travkit::sim::fill_floor_truth(building(), level, {0.25, 0.25, false, 1}, grid);
  return grid;
}

bool blocked_near(const travkit::sim::Scene& scene, double x, double y, double radius) {
  if (scene.column_blocked(x, y, 0.05, 2.0)) return true;
  for (double a = 0.0; a < 6.28; a += 0.3) {
    if (scene.column_blocked(x + radius * std::cos(a), y + radius * std::sin(a), 0.05, 2.0)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("building: floors stacked a storey apart, stairs and lift at the same places on every floor", "[sim][building]") {
  const Building& b = building();
  REQUIRE(b.floors.size() == 3);
  CHECK(b.level_heights_m() == std::vector<double>{0.0, 3.5, 7.0});
  const Eigen::Vector2d before_foot = BuildingPlan::stairs_up() - Eigen::Vector2d(0.1, 0.0);
  const Eigen::Vector2d down_flight = BuildingPlan::stairs_down() + Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d up_flight = BuildingPlan::stairs_up() + Eigen::Vector2d(1.0, 0.0);
  for (const auto& f : b.floors) {
    INFO("level " << f.level);
    const travkit::sim::Scene& s = f.scene;
    // Where the ways start and end is free and on the level floor.
    for (const Eigen::Vector2d& p : {before_foot, BuildingPlan::lift_car(), BuildingPlan::hub()}) {
      CHECK_FALSE(s.column_blocked(p.x(), p.y(), 0.05, 2.0));
      REQUIRE(s.floor_height(p.x(), p.y()).has_value());
      CHECK(*s.floor_height(p.x(), p.y()) == 0.0);
    }
    // Lane A climbs from every level but the top one, lane B goes down from every level but the bottom one.
    const auto up = s.floor_height(up_flight.x(), up_flight.y());
    const auto down = s.floor_height(down_flight.x(), down_flight.y());
    REQUIRE(up.has_value());
    REQUIRE(down.has_value());
    CHECK((*up > 0.5) == (f.level < 2));
    CHECK((*down < -0.5) == (f.level > 0));
  }
}

TEST_CASE("building: every level has a wall layout of its own", "[sim][building]") {
  std::vector<travkit::mapping::OccupancyGrid> truths;
  for (int level = 0; level < 3; ++level) truths.push_back(lidar_truth(level));
  const travkit::mapping::OccupancyGrid& g = truths.front();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      if (a == b) continue;
      std::size_t only_a = 0;
      for (int j = 0; j < g.height(); ++j) {
        for (int i = 0; i < g.width(); ++i) {
          only_a += truths[std::size_t(a)].state(i, j) == travkit::mapping::CellState::kOccupied &&
                    truths[std::size_t(b)].state(i, j) == travkit::mapping::CellState::kFree;
        }
      }
      INFO("level " << a << " has walls where level " << b << " is free: " << double(only_a) * 0.0025 << " m^2");
      CHECK(double(only_a) * 0.0025 > 2.0);
    }
  }
  CHECK_THROWS_WITH(travkit::sim::fill_floor_truth(building(), 3, {}, truths[0]), Catch::Contains("level 3"));
}

TEST_CASE("building: spec validation names the field", "[sim][building]") {
  travkit::sim::BuildingSpec spec;
  spec.floors = 9;
  CHECK_THROWS_WITH(travkit::sim::make_building(spec), Catch::Contains("floors"));
  spec = {};
  spec.storey_m = 2.0;
  CHECK_THROWS_WITH(travkit::sim::make_building(spec), Catch::Contains("storey_m"));
  spec = {};
  spec.wall_height_m = 4.0;
  CHECK_THROWS_WITH(travkit::sim::make_building(spec), Catch::Contains("wall_height_m"));
  spec = {};
  spec.floors = 5;
  CHECK(travkit::sim::make_building(spec).floors.size() == 5);
}

TEST_CASE("building route: 18 changes of floor in about half an hour, stairs and lift, truth at the places",
          "[sim][building]") {
  const BuildingRoute& r = route();
  CHECK(r.duration_s() > 25.0 * 60.0);
  CHECK(r.duration_s() < 35.0 * 60.0);
  REQUIRE(r.transitions.size() == 18);
  REQUIRE(r.pieces.size() == r.trace.segments.size());
  std::set<std::pair<int, int>> stairs_pairs, lift_pairs;
  int level = 0;
  for (const auto& t : r.transitions) {
    CHECK(t.from_level == level);
    level = t.to_level;
    (t.kind == MoveKind::kStairs ? stairs_pairs : lift_pairs).insert({std::min(t.from_level, t.to_level),
                                                                      std::max(t.from_level, t.to_level)});
    CHECK(t.height_m == Approx(3.5 * (t.to_level - t.from_level)));
    // The walker is at the true places when the flight or the car starts and stops.
    const travkit::Pose2 a = r.pose_at(t.t_start_s), b = r.pose_at(t.t_end_s);
    CHECK(std::hypot(a.x - t.from_xy.x(), a.y - t.from_xy.y()) < 1e-9);
    CHECK(std::hypot(b.x - t.to_xy.x(), b.y - t.to_xy.y()) < 1e-9);
    CHECK(r.height_at(t.t_start_s) == Approx(3.5 * t.from_level));
    CHECK(r.height_at(t.t_end_s) == Approx(3.5 * t.to_level));
  }
  // Both ways join every pair of levels (level 0 to 2: stairs straight past level 1, and the lift).
  CHECK(stairs_pairs.size() == 3);
  CHECK(lift_pairs.size() == 3);
  // Stairs: the way up starts at lane A's foot, the way down at lane B's top.
  CHECK(r.transitions[0].from_xy == BuildingPlan::stairs_up());
  CHECK(r.transitions[0].to_xy == BuildingPlan::stairs_down());
  CHECK(r.transitions[2].from_xy == BuildingPlan::lift_car());
}

TEST_CASE("building route: the walks on the floors keep 0.2 m from every wall and object (but the first step)", "[sim][building]") {
  const BuildingRoute& r = route();
  std::size_t checked = 0;
  for (std::size_t k = 0; k < r.pieces.size(); ++k) {
    const auto& piece = r.pieces[k];
    const auto& segment = r.trace.segments[k];
    if (!piece.on_floor) continue;
    const auto& scene = building().floors[std::size_t(segment.level)].scene;
    for (double t = piece.t0_s; t <= piece.t1_s; t += 0.1) {
      const travkit::Pose2 p = r.pose_at(t);
      INFO("level " << segment.level << " at t = " << t << " s, (" << p.x << ", " << p.y << ")");
      CHECK(r.height_at(t) == Approx(3.5 * segment.level));
      // The last steps to the foot of the stairs meet its first step.
      if (std::hypot(p.x - BuildingPlan::stairs_up().x(), p.y - BuildingPlan::stairs_up().y()) < 0.25) continue;
      CHECK_FALSE(blocked_near(scene, p.x, p.y, 0.2));
      ++checked;
    }
  }
  CHECK(checked > 10000);
}

TEST_CASE("building route: the barometer follows the height with noise, drift and missing samples", "[sim][building]") {
  const BuildingRoute& r = route();
  const auto& p = r.trace.pressure;
  CHECK(double(p.size()) == Approx(10.0 * r.duration_s()).epsilon(0.01));
  std::size_t missing = 0;
  double worst = 0.0;
  const double base = travkit::sim::route_barometer().base_pressure_pa;
  for (const auto& s : p) {
    if (std::isnan(s.value)) {
      ++missing;
      continue;
    }
    // 1 hPa/h of weather on top of the hypsometric pressure at the true height.
    const double expected = travkit::floors::pressure_at_height_pa(base + 100.0 * s.t_s / 3600.0, r.height_at(s.t_s));
    worst = std::max(worst, std::abs(s.value - expected));
  }
  CHECK(missing > 100);       // two runs of 5 and 8 s at 10 Hz
  CHECK(worst > 6.0);         // 3 Pa of noise
  CHECK(worst < 3.0 * 6.0);   // and no more (6 sigma and the 1 Pa steps)
}

TEST_CASE("building route: bad steps and specs are refused", "[sim][building]") {
  travkit::sim::BuildingRouteSpec spec;
  spec.steps = {{MoveKind::kStairs, 1}, {MoveKind::kElevator, 1}};
  CHECK_THROWS_WITH(travkit::sim::make_building_route(building(), spec), Catch::Contains("step 1"));
  spec.steps = {{MoveKind::kStairs, 3}};
  CHECK_THROWS_WITH(travkit::sim::make_building_route(building(), spec), Catch::Contains("level 3"));
  spec.steps = {{MoveKind::kWalk, 1}};
  CHECK_THROWS_WITH(travkit::sim::make_building_route(building(), spec), Catch::Contains("kind"));
  spec = {};
  spec.walk_speed_mps = 0.0;
  CHECK_THROWS_WITH(travkit::sim::make_building_route(building(), spec), Catch::Contains("walk_speed_mps"));
  spec = {};
  spec.start_level = 3;
  CHECK_THROWS_WITH(travkit::sim::make_building_route(building(), spec), Catch::Contains("start_level"));
}
