// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 3: an occupancy grid from laser scans taken at known poses,
// saved as ROS map_server files (map.yaml and map.pgm beside it) that
// map_server, rviz and tutorials 4 and 6 can load.
//
// The scans come from a real CARMEN log of the MIT CSAIL building (a SICK
// 2D LiDAR). Its poses are raw odometry, which drifts, so that a place seen
// twice gets two sets of walls: one stretch of corridors goes in, scans
// kFirstScan to kEndScan, where the drift is still small.
//
//   tutorial_03_grid_from_scans tests/data/mit-csail.clf csail_map.yaml
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <Eigen/Geometry>

#include "travkit/localization/carmen_log.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/scan_insertion.hpp"

constexpr std::size_t kFirstScan = 500, kEndScan = 800;  // ~45 m of corridors, 1 minute of the log
constexpr double kCellSizeM = 0.05;
constexpr double kMarginM = 1.0;  // free border around everything seen

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s log.clf map.yaml\n", argv[0]);
    return 2;
  }
  try {
    // Long SICK readings hit walls at grazing angles and blur them: treat
    // readings beyond 20 m as "no return" (they then only clear free space).
    travkit::localization::CarmenReadOptions options;
    options.max_range_m = 20.0;
    const auto log = travkit::localization::read_carmen_log_file(argv[1], options);
    if (log.lasers.size() < kEndScan) throw std::runtime_error("the log has fewer scans than this stretch needs");

    // An OccupancyGrid has fixed bounds: find them from the laser poses and
    // the ends of all hits, so every hit lands inside (rays that clear past
    // the border stop there).
    Eigen::AlignedBox2d seen;  // starts empty
    for (std::size_t k = kFirstScan; k < kEndScan; ++k) {
      const travkit::LaserScan& scan = log.lasers[k].scan;
      const travkit::Pose2& T_map_laser = log.lasers[k].laser_pose;
      for (std::size_t b = 0; b < scan.size(); ++b) {
        const double r = scan.is_hit(scan.ranges[b]) ? double(scan.ranges[b]) : 0.0;
        const double angle = double(scan.angle(b));
        seen.extend(T_map_laser.transform({r * std::cos(angle), r * std::sin(angle)}));
      }
    }
    const Eigen::Vector2d size_cells = (seen.sizes().array() + 2.0 * kMarginM) / kCellSizeM;
    const travkit::Pose2 origin{seen.min().x() - kMarginM, seen.min().y() - kMarginM, 0.0};
    travkit::mapping::OccupancyGrid grid(static_cast<int>(std::ceil(size_cells.x())),
                                         static_cast<int>(std::ceil(size_cells.y())), kCellSizeM, origin);

    // Each beam clears the cells it crosses and marks the cell it ends in.
    for (std::size_t k = kFirstScan; k < kEndScan; ++k) {
      travkit::mapping::insert_scan(grid, log.lasers[k].scan, log.lasers[k].laser_pose);
    }
    travkit::mapping::write_map(grid, argv[2]);

    // Read the files back as map_server would: every cell keeps its state.
    const travkit::mapping::MapFile saved = travkit::mapping::read_map(argv[2]);
    std::size_t free_cells = 0, occupied_cells = 0, changed_cells = 0;
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        free_cells += grid.state(i, j) == travkit::mapping::CellState::kFree;
        occupied_cells += grid.state(i, j) == travkit::mapping::CellState::kOccupied;
        changed_cells += saved.grid.state(i, j) != grid.state(i, j);
      }
    }
    const double cell_area_m2 = kCellSizeM * kCellSizeM;
    std::printf("%zu scans -> %d x %d cells of %.2f m: %.1f m^2 free, %.1f m^2 occupied -> %s\n",
                kEndScan - kFirstScan, grid.width(), grid.height(), kCellSizeM, double(free_cells) * cell_area_m2,
                double(occupied_cells) * cell_area_m2, argv[2]);

    // A building map is mostly free space bounded by thin walls.
    if (changed_cells != 0 || grid.ignored_updates() != 0 || occupied_cells == 0 || free_cells < 5 * occupied_cells) {
      std::fprintf(stderr, "implausible map: %zu cells changed on reading back, %zu updates outside\n",
                   changed_cells, grid.ignored_updates());
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
