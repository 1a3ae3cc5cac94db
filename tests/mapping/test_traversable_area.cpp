#include "travkit/mapping/traversable_area.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <random>
#include <string>
#include <vector>

using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;
using travkit::mapping::traversable_area;
using travkit::mapping::TraversableAreaSolver;

namespace {

// '.' free, '#' occupied, anything else unknown; the first string is the
// top row (largest j), as the map is drawn.
OccupancyGrid grid_from(const std::vector<std::string>& rows, double res = 0.1, const Pose2& origin = {}) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  OccupancyGrid g(w, h, res, origin);
  for (int k = 0; k < h; ++k) {
    for (int i = 0; i < w; ++i) {
      const char c = rows[std::size_t(k)][std::size_t(i)];
      if (c == '.') g.set_probability(i, h - 1 - k, 0.05f);
      if (c == '#') g.set_probability(i, h - 1 - k, 0.95f);
    }
  }
  return g;
}

std::size_t count_state(const OccupancyGrid& g, CellState s) {
  std::size_t n = 0;
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) n += g.state(i, j) == s ? 1 : 0;
  return n;
}

// Independent reference: world-frame distances from every free cell to every
// occupied cell, then a 4-connected BFS.
std::size_t reference_cells(const OccupancyGrid& g, const Eigen::Vector2d& robot, double radius) {
  const int w = g.width(), h = g.height();
  std::vector<char> ok(std::size_t(w * h), 0);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (g.state(i, j) != CellState::kFree) continue;
      bool blocked = false;
      for (int b = 0; b < h && !blocked; ++b)
        for (int a = 0; a < w && !blocked; ++a)
          blocked = g.state(a, b) == CellState::kOccupied && (g.cell_center(i, j) - g.cell_center(a, b)).norm() <= radius;
      ok[std::size_t(j * w + i)] = blocked ? 0 : 1;
    }
  }
  const auto start = g.world_to_cell(robot.x(), robot.y());
  if (!start || !ok[std::size_t(start->y() * w + start->x())]) return 0;
  std::deque<Eigen::Vector2i> queue{*start};
  ok[std::size_t(start->y() * w + start->x())] = 0;
  std::size_t n = 0;
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    ++n;
    const Eigen::Vector2i steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& s : steps) {
      const Eigen::Vector2i d = c + s;
      if (!g.contains(d.x(), d.y()) || !ok[std::size_t(d.y() * w + d.x())]) continue;
      ok[std::size_t(d.y() * w + d.x())] = 0;
      queue.push_back(d);
    }
  }
  return n;
}

}  // namespace

TEST_CASE("open room: area is the free cell count times res^2", "[mapping][traversable]") {
  const OccupancyGrid g = grid_from(std::vector<std::string>(10, std::string(10, '.')));
  const auto r = traversable_area(g, {0.55, 0.55}, 0.0);
  CHECK(r.robot_cell_free);
  CHECK(r.cells == 100);
  CHECK(r.area_m2 == Approx(100 * 0.01));
  // Walls around a 8x8 interior; radius 0 counts every interior cell.
  std::vector<std::string> room(10, "#........#");
  room.front() = room.back() = "##########";
  const OccupancyGrid walled = grid_from(room);
  const auto w0 = traversable_area(walled, {0.45, 0.45}, 0.0);
  CHECK(w0.cells == count_state(walled, CellState::kFree));
  CHECK(w0.area_m2 == Approx(64 * 0.01));
  // Radius of exactly one cell blocks the ring next to the walls (6x6 left).
  CHECK(traversable_area(walled, {0.45, 0.45}, 0.1).cells == 36);
}

TEST_CASE("inflation closes a doorway narrower than 2 r and keeps a wider one", "[mapping][traversable]") {
  // Vertical wall at column 10 of a 21 x 15 room with a gap of `gap` cells.
  const auto with_gap = [](int gap) {
    std::vector<std::string> rows(15, std::string(21, '.'));
    for (int k = 0; k < 15; ++k)
      if (k < 4 || k >= 4 + gap) rows[std::size_t(k)][10] = '#';
    return grid_from(rows);
  };
  const double radius = 0.25;  // 2.5 cells, robot 0.5 m wide
  const Eigen::Vector2d robot(0.35, 0.75);
  const std::size_t left_half = 10 * 15;
  const auto narrow = traversable_area(with_gap(4), robot, radius);  // 0.4 m
  CHECK(narrow.robot_cell_free);
  CHECK(narrow.cells > 0);
  CHECK(narrow.cells < left_half);
  const auto wide = traversable_area(with_gap(7), robot, radius);  // 0.7 m
  CHECK(wide.cells > left_half);
  CHECK(wide.cells == reference_cells(with_gap(7), robot, radius));
  CHECK(narrow.cells == reference_cells(with_gap(4), robot, radius));
}

TEST_CASE("unknown cells block and do not inflate", "[mapping][traversable]") {
  const OccupancyGrid g = grid_from({
      "....?.....",
      "....?.....",
      "....?.....",
      "....?.....",
  });
  CHECK(traversable_area(g, {0.05, 0.05}, 0.0).cells == 16);
  // Unknown does not inflate: radius 0.1 still leaves column 3 open.
  CHECK(traversable_area(g, {0.05, 0.05}, 0.1).cells == 16);
}

TEST_CASE("robot outside, in an obstacle, in unknown or blocked gives 0", "[mapping][traversable]") {
  const OccupancyGrid g = grid_from({
      "..........",
      "....#.....",
      "..........",
      "?.........",
  });
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-0.05, 0.05), Eigen::Vector2d(1.05, 0.05),
                                   Eigen::Vector2d(0.45, 0.25), Eigen::Vector2d(0.05, 0.05),
                                   Eigen::Vector2d(std::nan(""), 0.1)}) {
    const auto r = traversable_area(g, p, 0.0);
    CHECK_FALSE(r.robot_cell_free);
    CHECK(r.cells == 0);
    CHECK(r.area_m2 == 0.0);
  }
  // Free cell next to the obstacle, blocked once inflated.
  CHECK(traversable_area(g, {0.55, 0.25}, 0.0).robot_cell_free);
  const auto blocked = traversable_area(g, {0.55, 0.25}, 0.1);
  CHECK_FALSE(blocked.robot_cell_free);
  CHECK(blocked.cells == 0);
}

TEST_CASE("disconnected regions are not counted; diagonal walls do not leak", "[mapping][traversable]") {
  const OccupancyGrid g = grid_from({
      "...#....",
      "..#.....",
      ".#......",
      "#.......",
  });
  // 4-connectivity: only the 6 cells above-left of the diagonal wall.
  CHECK(traversable_area(g, {0.05, 0.35}, 0.0).cells == 6);
  CHECK(traversable_area(g, {0.75, 0.05}, 0.0).cells == 32 - 4 - 6);

  // reached_cells lists exactly the region, and is emptied by a failed query.
  TraversableAreaSolver solver;
  REQUIRE(solver.solve(g, {0.05, 0.35}, 0.0).cells == 6);
  std::vector<std::size_t> cells = solver.reached_cells();
  std::sort(cells.begin(), cells.end());
  // Row-major j * 8 + i: (0..2, 3), (0..1, 2), (0, 1).
  CHECK(cells == std::vector<std::size_t>{8, 16, 17, 24, 25, 26});
  solver.solve(g, {0.05, 0.05}, 0.0);  // on the wall
  CHECK(solver.reached_cells().empty());
}

TEST_CASE("robot_radius_m is validated", "[mapping][traversable]") {
  const OccupancyGrid g = grid_from({"...."});
  CHECK_THROWS_WITH(traversable_area(g, {0.05, 0.05}, -0.1), Catch::Contains("robot_radius_m"));
  CHECK_THROWS_WITH(traversable_area(g, {0.05, 0.05}, std::nan("")), Catch::Contains("robot_radius_m"));
  CHECK_THROWS_WITH(traversable_area(g, {0.05, 0.05}, HUGE_VAL), Catch::Contains("robot_radius_m"));
}

TEST_CASE("solver equals a brute-force reference on random grids", "[mapping][traversable]") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TraversableAreaSolver solver;  // reused across grids of different sizes
  // Radii avoid sqrt(integer) * res, where rounding would decide the boundary.
  const double radii[] = {0.0, 0.07, 0.15, 0.25, 0.33};
  std::size_t nonzero = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 4 + static_cast<int>(u(rng) * 12), h = 4 + static_cast<int>(u(rng) * 12);
    const Pose2 origin{u(rng) * 4.0 - 2.0, u(rng) * 4.0 - 2.0, u(rng) * 6.0 - 3.0};
    OccupancyGrid g(w, h, 0.1, origin);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const double x = u(rng);
        if (x < 0.75) {
          for (int k = 0; k < 4; ++k) g.update_miss(i, j);  // 4 misses: p = 0.165, free
        } else if (x < 0.85) {
          g.update_hit(i, j);  // p = 0.85, occupied; the rest stays unknown
        }
      }
    }
    const Eigen::Vector2d robot = g.cell_center(static_cast<int>(u(rng) * w), static_cast<int>(u(rng) * h));
    for (const double radius : radii) {
      const auto r = solver.solve(g, robot, radius);
      const std::size_t expected = reference_cells(g, robot, radius);
      INFO("trial " << trial << " radius " << radius);
      CHECK(r.cells == expected);
      CHECK(r.robot_cell_free == (expected > 0));
      CHECK(r.area_m2 == Approx(double(expected) * 0.01));
      nonzero += expected > 0 ? 1 : 0;
    }
  }
  CHECK(nonzero > 50);  // the comparison is not vacuous
}
