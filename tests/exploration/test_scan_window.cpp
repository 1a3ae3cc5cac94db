#include "travkit/exploration/scan_window.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "travkit/mapping/scan_insertion.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::exploration::CellWindow;
using travkit::exploration::scan_window;
using travkit::mapping::OccupancyGrid;

TEST_CASE("every cell insert_scan changes lies in the window", "[exploration][scan_window]") {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t smaller = 0;
  for (int trial = 0; trial < 40; ++trial) {
    OccupancyGrid grid(80, 60, 0.1, Pose2{-1.0, -2.0, u(rng) - 0.5});
    LaserScan scan;
    scan.angle_min = -3.1f;
    scan.angle_increment = 0.05f;
    scan.range_min = 0.1f;
    scan.range_max = 4.0f;
    for (int k = 0; k < 120; ++k) {
      const double x = u(rng);
      scan.ranges.push_back(x < 0.1 ? std::numeric_limits<float>::infinity()
                            : x < 0.15 ? std::nanf("")
                            : x < 0.2 ? 0.05f
                                      : float(0.2 + 3.5 * u(rng)));
    }
    scan.angle_max = scan.angle_min + scan.angle_increment * 119.0f;
    const Pose2 pose{u(rng) * 9.0 - 2.0, u(rng) * 7.0 - 3.0, u(rng) * 6.0 - 3.0};
    const CellWindow w = scan_window(grid, scan, pose);
    const OccupancyGrid before = grid;
    travkit::mapping::insert_scan(grid, scan, pose);
    for (int j = 0; j < grid.height(); ++j)
      for (int i = 0; i < grid.width(); ++i) {
        const bool changed = grid.observed(i, j) != before.observed(i, j) || grid.log_odds_at(i, j) != before.log_odds_at(i, j);
        if (changed) {
          INFO("trial " << trial << " cell " << i << ", " << j);
          CHECK(w.contains(i, j));
        }
      }
    smaller += w.cell_count() < std::size_t(80 * 60) ? 1 : 0;
  }
  CHECK(smaller > 10);  // the window is not trivially the whole grid
}

TEST_CASE("a non-finite pose gives an empty window", "[exploration][scan_window]") {
  OccupancyGrid grid(40, 30, 0.1);
  LaserScan scan;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.1f;
  scan.angle_max = 1.0f;
  scan.range_min = 0.1f;
  scan.range_max = 4.0f;
  scan.ranges.assign(21, 1.5f);
  const double nan = std::nan("");
  for (const Pose2& pose : {Pose2{nan, 1.0, 0.0}, Pose2{1.0, 1.0, nan}, Pose2{1.0, std::numeric_limits<double>::infinity(), 0.0}}) {
    CHECK(scan_window(grid, scan, pose).empty());
  }
  CHECK_FALSE(scan_window(grid, scan, Pose2{1.0, 1.0, 0.0}).empty());
}
