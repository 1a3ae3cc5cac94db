#include "travkit/mapping/scan_insertion.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

using travkit::LaserScan;
using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::InsertionParams;
using travkit::mapping::OccupancyGrid;
using Cell = std::pair<int, int>;

namespace {

std::vector<Cell> traversed(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<Cell> cells;
  travkit::mapping::traverse_cells(a, b, [&](int i, int j) {
    cells.emplace_back(i, j);
    return cells.size() < 10000;
  });
  return cells;
}

// floor(p(t)) is constant between the parameters where the segment crosses
// a grid line, so sampling every crossing and every midpoint between them
// gives exactly the cells holding a point of the segment.
std::set<Cell> reference_cells(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<double> ts = {0.0, 1.0};
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = std::min(a[axis], b[axis]), hi = std::max(a[axis], b[axis]);
    if (a[axis] == b[axis]) continue;
    for (double k = std::ceil(lo); k <= hi; k += 1.0) ts.push_back((k - a[axis]) / (b[axis] - a[axis]));
  }
  std::sort(ts.begin(), ts.end());
  std::set<Cell> cells;
  const auto add = [&](double t) {
    const Eigen::Vector2d p = t == 1.0 ? b : Eigen::Vector2d(a + t * (b - a));
    cells.emplace(int(std::floor(p.x())), int(std::floor(p.y())));
  };
  for (std::size_t k = 0; k < ts.size(); ++k) {
    add(ts[k]);
    if (k + 1 < ts.size()) add(0.5 * (ts[k] + ts[k + 1]));
  }
  return cells;
}

// The same for endpoints on a quarter-cell lattice, in exact rational
// arithmetic: t = n / q, coordinates in quarter cells.
struct Fraction {
  long long n, q;  // q > 0
  bool operator<(const Fraction& o) const { return n * o.q < o.n * q; }
};

long long floor_div(long long a, long long b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

std::set<Cell> exact_reference_cells(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const long long A[2] = {std::llround(4 * a.x()), std::llround(4 * a.y())};
  const long long D[2] = {std::llround(4 * b.x()) - A[0], std::llround(4 * b.y()) - A[1]};
  std::vector<Fraction> ts = {{0, 1}, {1, 1}};
  for (int axis = 0; axis < 2; ++axis) {
    if (D[axis] == 0) continue;
    const long long lo = std::min(A[axis], A[axis] + D[axis]), hi = std::max(A[axis], A[axis] + D[axis]);
    for (long long k = floor_div(lo + 3, 4); 4 * k <= hi; ++k) {
      Fraction t{4 * k - A[axis], D[axis]};
      if (t.q < 0) t = {-t.n, -t.q};
      ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
  std::set<Cell> cells;
  const auto add = [&](const Fraction& t) {
    cells.emplace(int(floor_div(A[0] * t.q + t.n * D[0], 4 * t.q)), int(floor_div(A[1] * t.q + t.n * D[1], 4 * t.q)));
  };
  for (std::size_t k = 0; k < ts.size(); ++k) {
    add(ts[k]);
    if (k + 1 < ts.size()) add({ts[k].n * ts[k + 1].q + ts[k + 1].n * ts[k].q, 2 * ts[k].q * ts[k + 1].q});
  }
  return cells;
}

void require_matches_reference(const Eigen::Vector2d& a, const Eigen::Vector2d& b, bool on_lattice) {
  INFO("segment (" << a.x() << ", " << a.y() << ") -> (" << b.x() << ", " << b.y() << ")");
  const std::vector<Cell> cells = traversed(a, b);
  const std::set<Cell> unique(cells.begin(), cells.end());
  REQUIRE(unique.size() == cells.size());  // each cell once
  REQUIRE(unique == (on_lattice ? exact_reference_cells(a, b) : reference_cells(a, b)));
  REQUIRE(cells.front() == Cell(int(std::floor(a.x())), int(std::floor(a.y()))));
  REQUIRE(cells.back() == Cell(int(std::floor(b.x())), int(std::floor(b.y()))));
  for (std::size_t k = 1; k < cells.size(); ++k) {  // 4- or 8-connected steps
    REQUIRE(std::abs(cells[k].first - cells[k - 1].first) <= 1);
    REQUIRE(std::abs(cells[k].second - cells[k - 1].second) <= 1);
  }
}

LaserScan room_scan(int beams, float range_max) {
  LaserScan scan;
  scan.angle_min = -travkit::kPi<float>;
  scan.angle_increment = 2.0f * travkit::kPi<float> / float(beams);
  scan.angle_max = scan.angle_min + float(beams - 1) * scan.angle_increment;
  scan.range_min = 0.1f;
  scan.range_max = range_max;
  scan.ranges.resize(std::size_t(beams));
  return scan;
}

}  // namespace

TEST_CASE("traverse_cells matches an exact reference on random segments", "[mapping][traversal]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-20.0, 20.0);
  for (int k = 0; k < 3000; ++k) require_matches_reference({coord(rng), coord(rng)}, {coord(rng), coord(rng)}, false);
  // Endpoints on a quarter-cell lattice hit crossings exactly: axis-aligned, on grid lines, through corners, ending on borders.
  std::uniform_int_distribution<int> quarter(-40, 40);
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector2d a(quarter(rng) * 0.25, quarter(rng) * 0.25);
    const int len = 1 << std::uniform_int_distribution<int>(0, 4)(rng);
    const int dir = std::uniform_int_distribution<int>(0, 7)(rng);
    const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    require_matches_reference(a, a + Eigen::Vector2d(dx[dir], dy[dir]) * len, true);
    require_matches_reference(a, {quarter(rng) * 0.25, quarter(rng) * 0.25}, true);
  }
}

TEST_CASE("traverse_cells tie rule at exact corners", "[mapping][traversal]") {
  REQUIRE(traversed({0.5, 0.5}, {2.5, 2.5}) == std::vector<Cell>{{0, 0}, {1, 1}, {2, 2}});
  REQUIRE(traversed({2.5, 2.5}, {0.5, 0.5}) == std::vector<Cell>{{2, 2}, {1, 1}, {0, 0}});
  // Opposite directions: the corner point (1, 1) belongs to cell (1, 1).
  REQUIRE(traversed({0.5, 1.5}, {1.5, 0.5}) == std::vector<Cell>{{0, 1}, {1, 1}, {1, 0}});
  REQUIRE(traversed({1.5, 0.5}, {0.5, 1.5}) == std::vector<Cell>{{1, 0}, {1, 1}, {0, 1}});
  REQUIRE(traversed({0.5, 0.5}, {3.0, 0.5}) == std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  REQUIRE(traversed({1.25, 1.25}, {1.75, 1.5}) == std::vector<Cell>{{1, 1}});
}

TEST_CASE("a room scan marks the walls occupied and the inside free", "[mapping][insertion]") {
  // A 6 x 4 m room, walls on cell centres (x0, x0 + 6) x (x0, x0 + 4) so that
  // float ranges cannot round a hit into the next cell; 1 m margin around it.
  const double x0 = 0.025;
  OccupancyGrid grid(160, 120, 0.05, Pose2{-1.0, -1.0, 0.0});
  const Pose2 sensor{2.0, 1.5, 0.3};
  LaserScan scan = room_scan(3600, 12.0f);  // 0.1 deg: beams 1 cm apart on the far walls
  for (std::size_t k = 0; k < scan.size(); ++k) {
    const double a = double(scan.angle(k)) + sensor.yaw;
    const double c = std::cos(a), s = std::sin(a);
    double t = std::numeric_limits<double>::infinity();
    if (c > 0) t = std::min(t, (x0 + 6.0 - sensor.x) / c);
    if (c < 0) t = std::min(t, (x0 - sensor.x) / c);
    if (s > 0) t = std::min(t, (x0 + 4.0 - sensor.y) / s);
    if (s < 0) t = std::min(t, (x0 - sensor.y) / s);
    scan.ranges[k] = float(t);
  }
  const auto stats = travkit::mapping::insert_scan(grid, scan, sensor);
  REQUIRE(stats.beams_hit == 3600);
  REQUIRE(stats.beams_outside == 0);
  REQUIRE(stats.cells_updated > 3600);
  for (int k = 0; k < 60; ++k) {  // along the walls, away from corners
    const double u = 0.3 + 0.09 * k;
    INFO("u = " << u);
    const auto bottom = grid.world_to_cell(u, x0);
    const auto top = grid.world_to_cell(u, x0 + 4.0);
    REQUIRE(grid.state(bottom->x(), bottom->y()) == CellState::kOccupied);
    REQUIRE(grid.state(top->x(), top->y()) == CellState::kOccupied);
  }
  for (double y = 0.2; y < 3.8; y += 0.1) {
    const auto left = grid.world_to_cell(x0, y);
    const auto right = grid.world_to_cell(x0 + 6.0, y);
    REQUIRE(grid.state(left->x(), left->y()) == CellState::kOccupied);
    REQUIRE(grid.state(right->x(), right->y()) == CellState::kOccupied);
  }
  // Inside near the sensor every cell is seen; outside nothing is.
  for (double y = 0.5; y < 2.5; y += 0.05) {
    for (double x = 1.0; x < 3.0; x += 0.05) {
      const auto cell = grid.world_to_cell(x, y);
      REQUIRE(grid.state(cell->x(), cell->y()) != CellState::kOccupied);
      REQUIRE(grid.observed(cell->x(), cell->y()));
    }
  }
  const auto outside = grid.world_to_cell(-0.5, 2.0);
  REQUIRE_FALSE(grid.observed(outside->x(), outside->y()));
  const auto near = grid.world_to_cell(2.3, 1.5);
  for (int k = 0; k < 3; ++k) travkit::mapping::insert_scan(grid, scan, sensor);
  REQUIRE(grid.state(near->x(), near->y()) == CellState::kFree);
}

TEST_CASE("no-return beams clear up to the limit and never mark", "[mapping][insertion]") {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  OccupancyGrid grid(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0});
  LaserScan scan = room_scan(8, 8.0f);  // beams every 45 deg from -180 deg
  scan.ranges = {inf, 8.0f, 20.0f, nan, 0.05f, -inf, inf, 2.0f};
  InsertionParams params;
  params.no_return_clear_m = 1.0f;
  const auto stats = travkit::mapping::insert_scan(grid, scan, Pose2{}, params);
  REQUIRE(stats.beams_hit == 1);
  REQUIRE(stats.beams_cleared == 4);
  REQUIRE(stats.beams_ignored == 3);
  int occupied = 0, observed = 0;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      occupied += grid.state(i, j) == CellState::kOccupied;
      if (!grid.observed(i, j)) continue;
      ++observed;
      const double r = grid.cell_center(i, j).norm();
      REQUIRE(r < 2.05);
    }
  }
  REQUIRE(occupied == 1);
  const auto hit = grid.world_to_cell(std::cos(0.75 * travkit::kPi<double>) * 2.0,
                                      std::sin(0.75 * travkit::kPi<double>) * 2.0);
  REQUIRE(grid.state(hit->x(), hit->y()) == CellState::kOccupied);
  const auto cleared_far = grid.world_to_cell(-0.95, 0.01);  // beam 0 points at -x
  REQUIRE(grid.observed(cleared_far->x(), cleared_far->y()));
  const auto beyond = grid.world_to_cell(-1.1, 0.01);
  REQUIRE_FALSE(grid.observed(beyond->x(), beyond->y()));

  OccupancyGrid untouched(50, 50, 0.05, Pose2{-1.0, -1.0, 0.0});
  params.no_return_clear_m = 0.0f;
  scan.ranges = {inf, inf, inf, inf, inf, inf, inf, inf};
  REQUIRE(travkit::mapping::insert_scan(untouched, scan, Pose2{}, params).cells_updated == 0);
  params.no_return_clear_m = -1.0f;
  REQUIRE_THROWS_WITH(travkit::mapping::insert_scan(untouched, scan, Pose2{}, params),
                      Catch::Contains("no_return_clear_m"));
}

TEST_CASE("rays leaving the grid stop at its border", "[mapping][insertion]") {
  OccupancyGrid grid(20, 20, 0.1, Pose2{0.0, 0.0, 0.0});
  LaserScan scan = room_scan(4, 30.0f);  // -180, -90, 0, 90 deg
  scan.ranges = {5.0f, 0.5f, 5.0f, 5.0f};
  const auto stats = travkit::mapping::insert_scan(grid, scan, Pose2{1.05, 1.05, 0.0});
  REQUIRE(stats.beams_outside == 3);
  REQUIRE(grid.ignored_updates() == 0);
  REQUIRE(grid.state(10, 5) == CellState::kOccupied);  // the one hit inside, 0.5 m below
  REQUIRE(grid.observed(0, 10));
  REQUIRE(grid.observed(19, 10));
  REQUIRE(grid.observed(10, 19));
  // A sensor outside the grid still clears what its rays cross. It sits on
  // a row's centre line: on the row border y = 1.0 the last bit of the beam
  // angle (-pi + 2 x pi/2 in float, and FMA on aarch64) decides the row.
  OccupancyGrid far(20, 20, 0.1);
  scan.ranges = {30.0f, 30.0f, 30.0f, 30.0f};
  const auto outside = travkit::mapping::insert_scan(far, scan, Pose2{-1.0, 1.05, 0.0});
  REQUIRE(outside.beams_outside == 4);
  REQUIRE(far.observed(0, 10));
  REQUIRE(far.observed(19, 10));
  // Entering by the far borders (x = w, y = h), whose border cells lie just
  // outside the grid, the rays still clear the whole row and column.
  OccupancyGrid right(20, 20, 0.1), top(20, 20, 0.1);
  const auto from_right = travkit::mapping::insert_scan(right, scan, Pose2{3.0, 1.05, 0.0});
  const auto from_top = travkit::mapping::insert_scan(top, scan, Pose2{1.05, 3.0, 0.0});
  REQUIRE(from_right.beams_outside == 4);
  REQUIRE(from_top.beams_outside == 4);
  for (int k = 0; k < 20; ++k) {
    CAPTURE(k);
    REQUIRE(right.observed(k, 10));
    REQUIRE(top.observed(10, k));
  }
}

TEST_CASE("clear_from_m leaves the sensor's blind zone untouched", "[mapping][insertion]") {
  OccupancyGrid grid(100, 20, 0.05, Pose2{-0.5, -0.5, 0.0});
  LaserScan scan = room_scan(4, 30.0f);  // beam 2 points along +x
  scan.ranges = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN(), 3.0f,
                 std::numeric_limits<float>::quiet_NaN()};
  InsertionParams params;
  params.clear_from_m = 1.0f;
  travkit::mapping::insert_scan(grid, scan, Pose2{0.01, 0.01, 0.0}, params);
  const auto near = grid.world_to_cell(0.9, 0.01);
  const auto past = grid.world_to_cell(1.1, 0.01);
  const auto end = grid.world_to_cell(3.01, 0.01);
  CHECK_FALSE(grid.observed(near->x(), near->y()));
  CHECK(grid.observed(past->x(), past->y()));
  CHECK(grid.state(end->x(), end->y()) == CellState::kOccupied);
  params.clear_from_m = std::numeric_limits<float>::infinity();
  CHECK_THROWS_WITH(travkit::mapping::insert_scan(grid, scan, Pose2{0.01, 0.01, 0.0}, params),
                    Catch::Contains("clear_from_m"));
}

TEST_CASE("clear_footprint sets the robot's disc free and nothing else", "[mapping][insertion]") {
  OccupancyGrid grid(40, 40, 0.05, Pose2{0.0, 0.0, 0.0});
  REQUIRE(grid.update_hit(20, 20));
  const std::size_t set = travkit::mapping::clear_footprint(grid, 1.025, 1.025, 0.101);
  CHECK(set == 13);  // centres within 2 cells: 1 + 4 + 4 + 4
  CHECK(grid.state(20, 20) == CellState::kFree);
  CHECK(grid.state(22, 20) == CellState::kFree);
  CHECK_FALSE(grid.observed(22, 22));
  CHECK_FALSE(grid.observed(23, 20));
  // Off the grid and non-finite positions touch nothing.
  CHECK(travkit::mapping::clear_footprint(grid, -5.0, -5.0, 0.2) == 0);
  CHECK(travkit::mapping::clear_footprint(grid, std::nan(""), 1.0, 0.2) == 0);
  CHECK(travkit::mapping::clear_footprint(grid, 0.0, 0.0, 0.06) == 1);  // the corner cell only
  CHECK_THROWS_WITH(travkit::mapping::clear_footprint(grid, 1.0, 1.0, -0.1), Catch::Contains("radius_m"));
}

TEST_CASE("mark_hits marks chosen beam ends, optionally deeper, and clears nothing", "[mapping][insertion]") {
  OccupancyGrid grid(100, 100, 0.05, Pose2{-2.5, -2.5, 0.0});
  LaserScan scan = room_scan(4, 30.0f);  // -180, -90, 0, 90 deg
  scan.ranges = {1.0f, 1.0f, 1.0f, std::numeric_limits<float>::infinity()};
  const std::size_t marked =
      travkit::mapping::mark_hits(grid, scan, Pose2{0.01, 0.01, 0.0}, [](std::size_t k) { return k == 1 || k == 2 || k == 3; });
  CHECK(marked == 2);  // beam 0 not kept, beam 3 no return
  std::size_t observed = 0;
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) observed += grid.observed(i, j);
  }
  CHECK(observed == 2);
  const auto east = grid.world_to_cell(1.01, 0.01);
  CHECK(grid.state(east->x(), east->y()) == CellState::kOccupied);
  // With a depth the beam is marked from its end outwards: 1.0 .. 1.2 m is 5 cells.
  OccupancyGrid deep(100, 100, 0.05, Pose2{-2.5, -2.5, 0.0});
  CHECK(travkit::mapping::mark_hits(deep, scan, Pose2{0.01, 0.01, 0.0}, [](std::size_t k) { return k == 2; }, 0.2) ==
        5);
  const auto beyond = deep.world_to_cell(1.18, 0.01);
  const auto before = deep.world_to_cell(0.98, 0.01);
  CHECK(deep.observed(beyond->x(), beyond->y()));
  CHECK_FALSE(deep.observed(before->x(), before->y()));
  CHECK_THROWS_WITH(travkit::mapping::mark_hits(deep, scan, Pose2{}, [](std::size_t) { return true; }, -1.0),
                    Catch::Contains("depth_m"));
}

TEST_CASE("insert_scan: absurd per-call data has a documented result, never UB", "[mapping][insertion][contract]") {
  travkit::mapping::OccupancyGrid grid(100, 100, 0.05, {-2.5, -2.5, 0.0});
  travkit::LaserScan scan;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.5f;
  scan.range_min = 0.1f;
  scan.range_max = std::numeric_limits<float>::infinity();
  scan.ranges = {1e12f, 3e38f, std::numeric_limits<float>::infinity(), 1.0f, -5.0f};
  // A 1e12 m hit with range_max = inf clears to the border and marks nothing outside.
  const travkit::mapping::InsertionStats stats = travkit::mapping::insert_scan(grid, scan, {0.0, 0.0, 0.0});
  CHECK(stats.beams_hit == 3u);
  CHECK(stats.beams_cleared == 1u);
  CHECK(stats.beams_ignored == 1u);
  CHECK(stats.beams_outside == 3u);  // the two huge hits and the 3 m clearing beam leave the 5 m grid
  // A pose far from the grid: every beam misses it.
  const travkit::mapping::InsertionStats far = travkit::mapping::insert_scan(grid, scan, {1e300, -1e300, 0.0});
  CHECK(far.cells_updated == 0u);
  // A beam a thousand kilometres long that ends inside still marks its end cell.
  travkit::LaserScan long_beam = scan;
  long_beam.angle_min = 0.0f;
  long_beam.ranges = {1e6f + 1.0f};
  travkit::mapping::insert_scan(grid, long_beam, {-1e6, 0.0, 0.0});
  CHECK(grid.state(70, 50) == travkit::CellState::kOccupied);
  // A NaN pose or a broken header is an error with a message.
  CHECK_THROWS_WITH(travkit::mapping::insert_scan(grid, scan, {std::nan(""), 0.0, 0.0}), Catch::Contains("T_map_sensor"));
  CHECK_THROWS_WITH(travkit::mapping::mark_hits(grid, scan, {0.0, std::nan(""), 0.0}, [](std::size_t) { return true; }),
                    Catch::Contains("T_map_sensor"));
  scan.range_max = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(travkit::mapping::insert_scan(grid, scan, {0.0, 0.0, 0.0}), Catch::Contains("range_max"));
}
