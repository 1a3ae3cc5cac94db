#include "travkit/exploration/floor_frontiers.hpp"

#include <catch2/catch.hpp>

#include <limits>

#include "count_grid.hpp"
#include "floor_events.hpp"

using travkit::Pose2;
using travkit::exploration::FrontierDetector;
using travkit::mapping::FloorLink;
using travkit::mapping::FloorMapSet;
using travkit::mapping::FloorMapSetParams;
using travkit::mapping::OccupancyGrid;

namespace {

constexpr int kSide = 40;

FloorMapSetParams params() {
  FloorMapSetParams p;
  p.width_cells = p.height_cells = kSide;
  p.resolution_m = 0.1;
  p.origin = {0.0, 0.0, 0.0};
  return p;
}

// A room seen whole: walls on the border, free inside.
OccupancyGrid closed_room() {
  OccupancyGrid g(kSide, kSide, 0.1);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const bool wall = i == 0 || j == 0 || i == kSide - 1 || j == kSide - 1;
      g.set_probability(i, j, wall ? 1.0f : 0.0f);
    }
  }
  return g;
}

// A free patch in the middle of nothing seen.
OccupancyGrid patch() {
  OccupancyGrid g(kSide, kSide, 0.1);
  for (int j = 15; j < 25; ++j)
    for (int i = 15; i < 25; ++i) g.set_probability(i, j, 0.0f);
  return g;
}

}  // namespace

TEST_CASE("floor frontiers: per floor, whether frontiers remain and the ways to other floors",
          "[exploration][floor_frontiers]") {
  FloorMapSet set(params());
  set.add_floor(0, 0.0, closed_room());
  set.add_floor(1, 3.0, patch());
  FloorLink stairs;
  stairs.floor_a = 0;
  stairs.floor_b = 1;
  stairs.pose_a = {1.0, 2.0, 0.0};
  stairs.pose_b = {2.0, 2.0, 0.0};
  stairs.height_change_m = 3.0;
  set.add_link(stairs);
  FrontierDetector detector;

  const auto done = travkit::exploration::floor_frontiers(set, 0, detector);
  REQUIRE(done);
  CHECK_FALSE(done->frontiers_remain);
  REQUIRE(done->link_ends.size() == 1);
  CHECK(done->link_ends[0].pose.x == 1.0);  // the way up starts here, on floor 0
  CHECK(done->link_ends[0].other_floor == 1);

  const auto open = travkit::exploration::floor_frontiers(set, 1, detector);
  REQUIRE(open);
  CHECK(open->frontiers_remain);
  CHECK(open->frontiers.frontier_cells > 0);
  CHECK(open->link_ends[0].pose.x == 2.0);

  CHECK_FALSE(travkit::exploration::floor_frontiers(set, 5, detector));
  CHECK_FALSE(travkit::exploration::current_floor_frontiers(set, detector));  // on no floor yet
  set.update(0.0, test_floors::on_floor(1), Pose2{});
  const auto current = travkit::exploration::current_floor_frontiers(set, detector);
  REQUIRE(current);
  CHECK(current->floor == 1);
  CHECK(current->frontiers_remain);

  const auto all = travkit::exploration::all_floor_frontiers(set, detector);
  REQUIRE(all.size() == 2);
  CHECK_FALSE(all[0].frontiers_remain);
  CHECK(all[1].frontiers_remain);
}

TEST_CASE("floor frontiers: each floor's valid area decides whether it is explored", "[exploration][floor_frontiers]") {
  FloorMapSet set(params());
  set.add_floor(0, 0.0, closed_room());
  set.add_floor(1, 3.0, patch());  // frontiers around x, y in [1.5, 2.5] m
  FrontierDetector detector;
  travkit::exploration::FloorValidAreas areas;
  areas.emplace(1, travkit::exploration::ValidArea::rectangle(3.0, 3.9, 3.0, 3.9));  // away from the patch

  const auto outside = travkit::exploration::floor_frontiers(set, 1, detector, areas);
  REQUIRE(outside);
  CHECK_FALSE(outside->frontiers_remain);  // none inside floor 1's polygon: explored
  CHECK_FALSE(detector.valid_area());      // the detector's own (none) is back

  areas.erase(1);
  areas.emplace(1, travkit::exploration::ValidArea::rectangle(1.0, 3.0, 1.0, 3.0));  // around the patch
  const auto inside = travkit::exploration::floor_frontiers(set, 1, detector, areas);
  REQUIRE(inside);
  CHECK(inside->frontiers_remain);

  // Floor 0 has no area of its own: searched whole, and still done.
  const auto all = travkit::exploration::all_floor_frontiers(set, detector, areas);
  REQUIRE(all.size() == 2);
  CHECK_FALSE(all[0].frontiers_remain);
  CHECK(all[1].frontiers_remain);
}

TEST_CASE("floor frontiers of a set of a user's grid type", "[exploration][floor_frontiers][writable_grid]") {
  FloorMapSetParams p = params();
  p.resolution_m = 0.125;  // exact in the user's float resolution
  travkit::mapping::BasicFloorMapSet<test_grids::CountGrid> set(p, [](const FloorMapSetParams& q, int) {
    return test_grids::CountGrid(q.width_cells, q.height_cells, float(q.resolution_m), q.origin);
  });
  set.update(0.0, test_floors::on_floor(0), Pose2{2.5, 2.5, 0.0});
  // Beams without a return clear 1.5 m around the robot and end in the unknown: frontiers all round.
  travkit::LaserScan scan;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.angle_min = -3.14f;
  scan.angle_increment = 0.01f;
  scan.ranges.assign(628, std::numeric_limits<float>::infinity());
  travkit::mapping::InsertionParams insertion;
  insertion.no_return_clear_m = 1.5f;
  REQUIRE(set.insert_scan(scan, Pose2{2.5, 2.5, 0.0}, insertion));
  FrontierDetector detector;
  const auto open = travkit::exploration::current_floor_frontiers(set, detector);
  REQUIRE(open);
  CHECK(open->floor == 0);
  CHECK(open->frontiers_remain);
  CHECK(open->frontiers.frontier_cells > 20);
  CHECK(open->link_ends.empty());
  const auto all = travkit::exploration::all_floor_frontiers(set, detector);
  REQUIRE(all.size() == 1);
  CHECK(all[0].frontiers.frontier_cells == open->frontiers.frontier_cells);
}
