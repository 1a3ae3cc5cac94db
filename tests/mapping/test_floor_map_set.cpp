#include "travkit/mapping/floor_map_set.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "count_grid.hpp"
#include "floor_events.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::floors::FloorEstimate;
using travkit::floors::FloorState;
using travkit::floors::FloorTransition;
using travkit::floors::SampleStatus;
using travkit::floors::TransitionKind;
using travkit::mapping::CellState;
using travkit::mapping::FloorMapSet;
using travkit::mapping::FloorMapSetParams;
using travkit::mapping::OccupancyGrid;
using test_floors::arrival;
using test_floors::on_floor;
using test_floors::on_stairs;

namespace {

// 20 m x 20 m of 10 cm cells around the world origin.
FloorMapSetParams small_params() {
  FloorMapSetParams p;
  p.width_cells = p.height_cells = 200;
  p.resolution_m = 0.1;
  p.origin = {-10.0, -10.0, 0.0};
  return p;
}

// One beam straight along the sensor's x axis, ending on a wall `range` m away.
LaserScan one_beam(float range) {
  LaserScan scan;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.angle_increment = 0.01f;
  scan.ranges = {range};
  return scan;
}

CellState state_at(const OccupancyGrid& g, double x, double y) {
  const auto c = g.world_to_cell(x, y);
  REQUIRE(c);
  return g.state(c->x(), c->y());
}

std::size_t observed_cells(const OccupancyGrid& g) {
  std::size_t n = 0;
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) n += g.observed(i, j) ? 1 : 0;
  return n;
}

// A climb from `from` to `to`: on `from` at t, t+1; on the stairs t+2..t+5
// at `stairs`; the estimator's end of the transition (first sample on the
// new level) at t+4; reported at t+6, where the walker has moved on to `after`.
template <class Set>
double climb(Set& set, double t, int from, int to, double height_m, const Pose2& before,
             const Pose2& stairs, const Pose2& after, TransitionKind kind = TransitionKind::kStairs) {
  set.update(t, on_floor(from), before);
  set.update(t + 1, on_floor(from), before);
  for (int k = 2; k <= 5; ++k) set.update(t + k, on_stairs(), stairs);
  set.update(t + 6, arrival(from, to, t + 1, t + 4, height_m, kind), after);
  return t + 7;
}

struct XyzPoint {
  float x, y, z;
};

}  // namespace

TEST_CASE("FloorMapSetParams::validate names the field out of range", "[mapping][floor_map_set]") {
  FloorMapSetParams p = small_params();
  CHECK_NOTHROW(p.validate());
  p.link_merge_distance_m = 0.0;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("link_merge_distance_m"));
  p = small_params();
  p.resolution_m = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("resolution_m"));
  p = small_params();
  p.max_pose_age_s = -1.0;
  CHECK_THROWS_AS(FloorMapSet(p), travkit::Error);
}

TEST_CASE("FloorMapSet: a wall inserted on one floor never appears on another", "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  set.update(0.0, on_floor(0), Pose2{0, 0, 0});
  REQUIRE(set.insert_scan(one_beam(3.05f), Pose2{0.0, 0.0, 0.0}));  // wall at (3.05, 0) on floor 0
  double t = climb(set, 1.0, 0, 1, 3.5, {0, 0, 0}, {5, 5, 0}, {6, 5, 0});
  REQUIRE(set.current_floor() == 1);
  set.update(t, on_floor(1), Pose2{0, 0, 0});
  REQUIRE(set.insert_scan(one_beam(2.05f), Pose2{0.0, 0.0, 1.5707963267948966}));  // wall at (0, 2.05) on floor 1

  REQUIRE(set.floors().size() == 2);
  const OccupancyGrid& g0 = set.find_floor(0)->grid;
  const OccupancyGrid& g1 = set.find_floor(1)->grid;
  CHECK(state_at(g0, 3.06, 0.05) == CellState::kOccupied);
  CHECK(state_at(g1, 0.05, 2.06) == CellState::kOccupied);
  CHECK_FALSE(g1.observed(g1.world_to_cell(3.06, 0.05)->x(), g1.world_to_cell(3.06, 0.05)->y()));
  CHECK_FALSE(g0.observed(g0.world_to_cell(0.05, 2.06)->x(), g0.world_to_cell(0.05, 2.06)->y()));
  CHECK(set.stats().scans_inserted == 2);
  CHECK(set.find_floor(1)->height_m == Approx(3.5));
  CHECK(set.find_floor(0)->height_m == 0.0);
}

TEST_CASE("FloorMapSet of a user's grid type: its maker makes each floor's grid, scans go to the current one",
          "[mapping][floor_map_set][writable_grid]") {
  using Set = travkit::mapping::BasicFloorMapSet<test_grids::CountGrid>;
  FloorMapSetParams p = small_params();
  p.resolution_m = 0.125;  // exact in the user's float resolution
  std::vector<int> made;
  const auto make = [&made](const FloorMapSetParams& q, int floor) {
    made.push_back(floor);
    return test_grids::CountGrid(q.width_cells, q.height_cells, float(q.resolution_m), q.origin);
  };
  Set set(p, make);
  set.update(0.0, on_floor(0), Pose2{0, 0, 0});
  REQUIRE(set.insert_scan(one_beam(3.05f), Pose2{0, 0, 0}));
  double t = climb(set, 1.0, 0, 1, 3.5, {0, 0, 0}, {5, 5, 0}, {6, 5, 0});
  set.update(t, on_floor(1), Pose2{0, 0, 0});
  REQUIRE(set.insert_scan(one_beam(2.05f), Pose2{0.0, 0.0, 1.5707963267948966}));
  const std::vector<Eigen::Vector3f> cloud = {Eigen::Vector3f(-2.0f, 0.0f, 0.2f)};
  REQUIRE(set.insert_cloud(cloud, travkit::Pose3::Identity()));

  CHECK(made == std::vector<int>{0, 1});
  REQUIRE(set.links().size() == 1);
  const test_grids::CountGrid& g0 = set.find_floor(0)->grid;
  const test_grids::CountGrid& g1 = set.find_floor(1)->grid;
  const auto cell = [](const test_grids::CountGrid& g, double x, double y) {
    const auto c = travkit::world_to_cell(g, x, y);
    REQUIRE(c);
    return *c;
  };
  const Eigen::Vector2i wall0 = cell(g0, 3.06, 0.05), wall1 = cell(g1, 0.05, 2.06), post1 = cell(g1, -1.95, 0.05);
  CHECK(g0.hits(wall0.x(), wall0.y()) == 1);
  CHECK(g1.hits(wall1.x(), wall1.y()) == 1);
  CHECK(g1.hits(post1.x(), post1.y()) == 1);
  CHECK(g0.hits(wall1.x(), wall1.y()) + g0.misses(wall1.x(), wall1.y()) == 0);  // floor 1's wall is not on floor 0
  CHECK(g1.hits(wall0.x(), wall0.y()) + g1.misses(wall0.x(), wall0.y()) == 0);
  CHECK(g0.outside_updates() + g1.outside_updates() == 0);
  CHECK(set.stats().scans_inserted == 2);
  CHECK(set.stats().clouds_inserted == 1);
}

TEST_CASE("FloorMapSet: a grid maker must be given and keep the set's geometry",
          "[mapping][floor_map_set][writable_grid]") {
  using Set = travkit::mapping::BasicFloorMapSet<test_grids::CountGrid>;
  CHECK_THROWS_WITH(Set(small_params(), nullptr), Catch::Contains("grid maker is empty"));
  // small_params' 0.1 m is not a float: the user's grid would be 1.5e-9 m off.
  Set set(small_params(), [](const FloorMapSetParams& q, int) {
    return test_grids::CountGrid(q.width_cells, q.height_cells, float(q.resolution_m), q.origin);
  });
  CHECK_THROWS_WITH(set.update(0.0, on_floor(0), Pose2{}),
                    Catch::Contains("grid maker") && Catch::Contains("floor 0") && Catch::Contains("geometry"));
  CHECK(set.floors().empty());

  // A maker that fails on the floor a transition reaches leaves the set as it was.
  FloorMapSetParams p = small_params();
  p.resolution_m = 0.125;
  Set upstairs_broken(p, [](const FloorMapSetParams& q, int floor) {
    return test_grids::CountGrid(q.width_cells + (floor == 1 ? 1 : 0), q.height_cells, float(q.resolution_m), q.origin);
  });
  upstairs_broken.update(0.0, on_floor(0), Pose2{});
  upstairs_broken.update(1.0, on_stairs(), Pose2{});
  CHECK_THROWS_WITH(upstairs_broken.update(2.0, arrival(0, 1, 0.0, 2.0, 3.0), Pose2{}), Catch::Contains("floor 1"));
  CHECK(upstairs_broken.floors().size() == 1);
  CHECK(upstairs_broken.stats().samples == 2);
  CHECK(upstairs_broken.stats().transitions == 0);
  CHECK(upstairs_broken.state() == FloorState::kOnStairs);
  CHECK_THROWS_WITH(upstairs_broken.finish(arrival(0, 1, 0.0, 1.0, 3.0).transition), Catch::Contains("floor 1"));
  CHECK(upstairs_broken.floors().size() == 1);
}

TEMPLATE_TEST_CASE("FloorMapSet: clouds go to the current floor's grid, any point type", "[mapping][floor_map_set]",
                   Eigen::Vector3f, XyzPoint, (std::array<float, 3>)) {
  FloorMapSet set(small_params());
  const std::vector<TestType> cloud = {TestType{2.0f, 0.0f, 0.2f}};  // in the robot's band, 2 m ahead
  const travkit::Pose3 T_map_sensor = travkit::Pose3::Identity();
  CHECK_FALSE(set.insert_cloud(cloud, T_map_sensor));  // no floor yet
  set.update(0.0, on_floor(4), Pose2{0, 0, 0});
  const auto stats = set.insert_cloud(cloud, T_map_sensor);
  REQUIRE(stats);
  CHECK(stats->obstacle_cells == 1);
  CHECK(state_at(set.find_floor(4)->grid, 2.05, 0.05) == CellState::kOccupied);
  set.update(1.0, on_stairs(), Pose2{0, 0, 0});
  CHECK_FALSE(set.insert_cloud(cloud, T_map_sensor));
  CHECK(set.stats().clouds_inserted == 1);
  CHECK(set.stats().refused_unknown == 1);
  CHECK(set.stats().refused_on_stairs == 1);
}

TEST_CASE("FloorMapSet: insertion is refused and counted before any floor and on the stairs",
          "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  CHECK_FALSE(set.insert_scan(one_beam(3.0f), Pose2{}));
  FloorEstimate warm_up;  // kUnknown, as the estimator reports its first 10 s
  set.update(0.0, warm_up, Pose2{});
  CHECK_FALSE(set.insert_scan(one_beam(3.0f), Pose2{}));
  CHECK(set.stats().refused_unknown == 2);
  CHECK(set.floors().empty());

  set.update(1.0, on_floor(0), Pose2{});
  REQUIRE(set.insert_scan(one_beam(3.05f), Pose2{}));
  const std::size_t before = observed_cells(set.find_floor(0)->grid);
  set.update(2.0, on_stairs(), Pose2{});
  CHECK(set.state() == FloorState::kOnStairs);
  CHECK_FALSE(set.current_floor());
  CHECK_FALSE(set.insert_scan(one_beam(5.0f), Pose2{0.0, 0.0, 1.0}));
  CHECK(set.stats().refused_on_stairs == 1);
  CHECK(observed_cells(set.find_floor(0)->grid) == before);
  // A broken pose is an error in every state, not a refusal.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(set.insert_scan(one_beam(3.0f), Pose2{nan, 0.0, 0.0}), travkit::Error);
}

TEST_CASE("FloorMapSet: a transition is linked at the poses of its first and last samples, not where it is reported",
          "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  // The walker moves 1 m per sample: the pose tells which sample was used.
  for (int k = 0; k <= 10; ++k) set.update(k, on_floor(0), Pose2{double(k), 0.0, 0.0});
  for (int k = 11; k <= 19; ++k) set.update(k, on_stairs(), Pose2{double(k), 1.0, 0.5});
  // Left at t = 10 (last on floor 0), arrived at t = 15, reported at t = 20.
  set.update(20.0, arrival(0, 1, 10.0, 15.0, 3.2), Pose2{20.0, 1.0, 0.0});
  REQUIRE(set.links().size() == 1);
  const auto& link = set.links()[0];
  CHECK(link.floor_a == 0);
  CHECK(link.floor_b == 1);
  CHECK(link.pose_a.x == 10.0);
  CHECK(link.pose_a.y == 0.0);
  CHECK(link.pose_b.x == 15.0);
  CHECK(link.pose_b.y == 1.0);
  CHECK(link.pose_b.yaw == 0.5);
  CHECK(link.kind == TransitionKind::kStairs);
  CHECK(link.traversals == 1);
  CHECK(link.first_t_start_s == 10.0);
  CHECK(link.last_t_end_s == 15.0);

  const auto on_1 = set.link_ends(1);
  REQUIRE(on_1.size() == 1);
  CHECK(on_1[0].pose.x == 15.0);
  CHECK(on_1[0].other_floor == 0);
  CHECK(on_1[0].other_pose.x == 10.0);
  CHECK(on_1[0].height_change_m == Approx(-3.2));
  CHECK(set.link_ends(0)[0].pose.x == 10.0);
  CHECK(set.link_ends(7).empty());
  CHECK(set.stats().links_created == 1);
}

TEST_CASE("FloorMapSet: the same staircase again is merged, another place is a new link, a revisit reuses the map",
          "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  set.update(0.0, on_floor(0), Pose2{});
  REQUIRE(set.insert_scan(one_beam(3.05f), Pose2{}));
  // Up a flight that leaves floor 0 at (0, 0) and lands on floor 1 at (6, 0) ...
  double t = climb(set, 1.0, 0, 1, 3.5, {0, 0, 0}, {6, 0, 0}, {7, 0, 0});
  // ... and down the same one 1 m to the side: merged, its ends swapped into the link's order.
  t = climb(set, t, 1, 0, -3.3, {6, 1, 0}, {0, 1, 0}, {-1, 1, 0});
  REQUIRE(set.links().size() == 1);
  const auto& link = set.links()[0];
  CHECK(link.traversals == 2);
  CHECK(link.floor_a == 0);
  CHECK(link.pose_a.x == Approx(0.0));  // both trips' ends on floor 0: (0, 0) and (0, 1)
  CHECK(link.pose_a.y == Approx(0.5));
  CHECK(link.pose_b.x == Approx(6.0));  // and on floor 1: (6, 0) and (6, 1)
  CHECK(link.pose_b.y == Approx(0.5));
  CHECK(link.height_change_m == Approx(3.4));  // (3.5 + 3.3) / 2, up from floor 0
  CHECK(set.stats().links_merged == 1);

  // The revisit of floor 0 kept its grid and its first height.
  REQUIRE(set.current_floor() == 0);
  CHECK(set.floors().size() == 2);
  CHECK(state_at(set.find_floor(0)->grid, 3.06, 0.05) == CellState::kOccupied);
  CHECK(set.find_floor(0)->height_m == 0.0);
  CHECK(set.find_floor(1)->height_m == Approx(3.5));

  // A second stairwell 5 m away, and the first one's ends taken by an elevator: two new links.
  t = climb(set, t, 0, 1, 3.5, {0, 5, 0}, {0, 6, 0}, {0, 7, 0});
  t = climb(set, t, 1, 0, -3.5, {6, 0, 0}, {0, 0, 0}, {0, 0, 0}, TransitionKind::kElevator);
  CHECK(set.links().size() == 3);
  CHECK(set.links()[0].traversals == 2);
  CHECK(set.link_ends(0).size() == 3);
  CHECK(set.stats().transitions == 4);
}

TEST_CASE("FloorMapSet: bad floor events are errors", "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  set.update(0.0, on_floor(0), Pose2{});

  // A change of floor without a pose cannot be placed.
  CHECK_THROWS_WITH(set.update(1.0, arrival(0, 1, 0.0, 1.0, 3.0), std::nullopt), Catch::Contains("without a pose"));
  CHECK_THROWS_WITH(set.update(1.0, on_floor(0), Pose2{0.0, nan, 0.0}), Catch::Contains("finite"));
  // An elevator that returns to the floor it left.
  CHECK_THROWS_WITH(set.update(1.0, arrival(0, 0, 0.0, 1.0, 0.0), Pose2{}), Catch::Contains("to itself"));
  // A transition that ends after the sample reporting it.
  CHECK_THROWS_WITH(set.update(1.0, arrival(0, 1, 0.0, 2.0, 3.0), Pose2{}), Catch::Contains("t_end_s"));
  // Floors neither of which the set knows, while it knows others.
  CHECK_THROWS_WITH(set.update(1.0, arrival(5, 6, 0.0, 1.0, 3.0), Pose2{}), Catch::Contains("neither"));
  // A new floor id with no transition to it (the estimator was reset?).
  CHECK_THROWS_WITH(set.update(1.0, on_floor(3), Pose2{}), Catch::Contains("without a transition"));
  // Nothing of the refused calls was taken.
  CHECK(set.floors().size() == 1);
  CHECK(set.stats().samples == 1);

  set.update(2.0, on_floor(0), Pose2{});
  CHECK_THROWS_WITH(set.update(1.5, on_floor(0), Pose2{}), Catch::Contains("not after"));
  CHECK_THROWS_WITH(set.update(2.0, on_floor(0), Pose2{}), Catch::Contains("not after"));
  // The estimator's own rejected samples (a backwards stamp) are ignored, not errors.
  FloorEstimate rejected = on_floor(0);
  rejected.status = SampleStatus::kRejectedTime;
  CHECK_NOTHROW(set.update(1.0, rejected, Pose2{}));
  CHECK(set.stats().samples_not_accepted == 1);
  // A sample without a pose is fine when nothing needs placing.
  CHECK_NOTHROW(set.update(3.0, on_floor(0), std::nullopt));
  CHECK(set.stats().samples_without_pose == 1);
}

TEST_CASE("FloorMapSet fed from mid-stream creates the unseen from-floor with an empty grid",
          "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  // The first estimate the set sees ends a climb from floor 2 to floor 3.
  set.update(100.0, arrival(2, 3, 80.0, 95.0, 3.0), Pose2{1.0, 1.0, 0.0});
  REQUIRE(set.floors().size() == 2);
  CHECK(set.find_floor(2)->height_m == 0.0);
  CHECK(set.find_floor(3)->height_m == Approx(3.0));
  CHECK(observed_cells(set.find_floor(2)->grid) == 0);
  CHECK(set.stats().floors_without_visit == 1);
  // Its start was before the first pose the set got: no link.
  CHECK(set.links().empty());
  CHECK(set.stats().transitions_not_linked == 1);
  CHECK(set.current_floor() == 3);
  // A floor first reached from a known floor is placed by the height of the change.
  set.update(101.0, on_floor(3), Pose2{});
  set.update(110.0, arrival(3, 1, 101.0, 105.0, -6.0), Pose2{});
  CHECK(set.find_floor(1)->height_m == Approx(-3.0));
}

TEST_CASE("FloorMapSet: a transition across a gap changes floor but makes no link", "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  set.update(0.0, on_floor(0), Pose2{});
  set.update(1.0, on_floor(0), Pose2{});
  FloorEstimate after_gap = arrival(0, 1, 1.0, 300.0, 3.0);
  after_gap.transition->after_gap = true;
  set.update(300.0, after_gap, Pose2{5.0, 5.0, 0.0});
  CHECK(set.current_floor() == 1);
  CHECK(set.links().empty());
  CHECK(set.stats().transitions_not_linked == 1);
}

TEST_CASE("FloorMapSet::finish takes the estimator's last, tentative transition", "[mapping][floor_map_set]") {
  FloorMapSet set(small_params());
  set.update(0.0, on_floor(0), Pose2{});
  set.update(1.0, on_stairs(), Pose2{2.0, 0.0, 0.0});
  set.update(2.0, on_stairs(), Pose2{3.0, 0.0, 0.0});
  FloorTransition last;
  last.from_floor = 0;
  last.to_floor = 1;
  last.t_start_s = 0.0;
  last.t_end_s = 2.0;
  last.height_change_m = 3.0;
  last.tentative = true;
  set.finish(last);
  CHECK(set.current_floor() == 1);
  REQUIRE(set.links().size() == 1);
  CHECK(set.links()[0].pose_b.x == 3.0);
  set.finish(std::nullopt);  // nothing in progress: nothing happens
  CHECK(set.links().size() == 1);
  FloorMapSet empty(small_params());
  CHECK_THROWS_AS(empty.finish(last), travkit::Error);
}

TEST_CASE("FloorMapSet: a link's ends are the poses at t_departure_s and t_arrival_s, else t_start_s and t_end_s",
          "[mapping][floor_map_set]") {
  const Pose2 walk{0.0, 0.0, 0.0}, foot{2.0, 0.0, 0.0}, up{3.0, 0.0, 0.0}, head{4.0, 0.0, 0.0}, on{6.0, 0.0, 0.0};
  // The walker reaches the foot at 1 s and leaves it at once; the estimator
  // saw the band left at 3 s, the plateau start at 8 s; the head is reached at 6 s.
  const auto feed = [&](FloorMapSet& set, double departure, double arrival_s) {
    set.update(0.0, on_floor(0), walk);
    set.update(1.0, on_floor(0), foot);
    for (int k = 2; k <= 5; ++k) set.update(k, on_floor(0), up);
    set.update(6.0, on_stairs(), head);
    for (int k = 7; k <= 9; ++k) set.update(k, on_stairs(), on);
    FloorEstimate e = arrival(0, 1, 3.0, 8.0, 3.5);
    e.transition->t_departure_s = departure;
    e.transition->t_arrival_s = arrival_s;
    set.update(10.0, e, on);
  };
  FloorMapSet set(small_params());
  feed(set, 1.2, 6.5);
  REQUIRE(set.links().size() == 1);
  CHECK(set.links()[0].pose_a.x == foot.x);
  CHECK(set.links()[0].pose_b.x == head.x);

  // Without the instants: the poses at t_start_s and t_end_s.
  FloorMapSet plain(small_params());
  plain.update(0.0, on_floor(0), walk);
  plain.update(3.0, on_floor(0), up);
  plain.update(8.0, on_stairs(), on);
  plain.update(10.0, arrival(0, 1, 3.0, 8.0, 3.5), on);
  REQUIRE(plain.links().size() == 1);
  CHECK(plain.links()[0].pose_a.x == up.x);
  CHECK(plain.links()[0].pose_b.x == on.x);

  // No pose within max_pose_age_s before the instant: the sample's.
  FloorMapSetParams p = small_params();
  p.max_pose_age_s = 0.1;
  FloorMapSet sparse(p);
  feed(sparse, 1.2, 6.5);
  REQUIRE(sparse.links().size() == 1);
  CHECK(sparse.links()[0].pose_a.x == up.x);  // at t_start_s = 3
  CHECK(sparse.links()[0].pose_b.x == on.x);  // at t_end_s = 8

  // Instants out of order are refused.
  FloorMapSet bad(small_params());
  bad.update(0.0, on_floor(0), walk);
  FloorEstimate e = arrival(0, 1, 3.0, 8.0, 3.5);
  e.transition->t_departure_s = 5.0;
  e.transition->t_arrival_s = 4.0;
  CHECK_THROWS_WITH(bad.update(10.0, e, on), Catch::Contains("t_departure_s"));
}
