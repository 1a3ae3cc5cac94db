// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 6: localising a robot on a map with AMCL (adaptive Monte-Carlo
// localisation): odometry moves a cloud of pose hypotheses (particles),
// each laser scan weighs them against the map.
//
// The map is the one tutorial 3 built from scans 500 to 800 of the same
// log, so run that first:
//   tutorial_03_grid_from_scans tests/data/mit-csail.clf csail_map.yaml
//   tutorial_06_amcl_on_log tests/data/mit-csail.clf csail_map.yaml
//
// The log has no ground truth: its poses are the odometry the map was built
// with. AMCL, started 0.5 m and 10 deg away from the first of them, must
// find them and stay with them; where the odometry drifted between two
// passes of a corridor the map and the poses disagree by a few decimetres,
// and so does AMCL.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "travkit/localization/amcl.hpp"
#include "travkit/localization/carmen_log.hpp"
#include "travkit/mapping/map_file.hpp"

constexpr std::size_t kFirstScan = 500, kEndScan = 800;  // tutorial 3's: the stretch the map shows
constexpr double kSettleS = 10.0;  // [s] allowed to converge before the error counts

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s log.clf map.yaml\n", argv[0]);
    return 2;
  }
  try {
    const auto log = travkit::localization::read_carmen_log_file(argv[1]);
    const travkit::mapping::MapFile map = travkit::mapping::read_map(argv[2]);
    if (log.lasers.size() < kEndScan) throw std::runtime_error("the log has fewer scans than this stretch needs");

    travkit::localization::AmclParams params;  // the defaults suit a SICK-class LiDAR
    params.max_particles = 2000;
    params.likelihood.max_range_m = 20.0;  // as the map was built: longer readings say nothing
    travkit::localization::Amcl amcl(map.grid, params, /*seed=*/1);

    // Where we believe the robot starts, and how unsure we are of it:
    // sigma 0.5 m in x and y, 10 deg in yaw.
    const travkit::Pose2 first = log.lasers[kFirstScan].laser_pose;
    const travkit::Pose2 guess = first * travkit::Pose2{0.4, -0.3, travkit::deg_to_rad(10.0)};
    const double yaw_sigma = travkit::deg_to_rad(10.0);
    amcl.initialize(guess, Eigen::Vector3d(0.5 * 0.5, 0.5 * 0.5, yaw_sigma * yaw_sigma).asDiagonal());

    // The laser sits at the robot's origin in this log: T_base_laser is the identity.
    const travkit::Pose2 T_base_laser{};
    std::size_t updates = 0, scored = 0;
    double sum_squared_m2 = 0.0, worst_m = 0.0, last_m = 0.0;
    for (std::size_t k = kFirstScan; k < kEndScan; ++k) {
      const travkit::localization::CarmenLaser& laser = log.lasers[k];
      // update() runs the filter only after 0.2 m or 30 deg of odometry.
      if (!amcl.update(laser.odometry, laser.scan, T_base_laser)) continue;
      ++updates;
      const travkit::Pose2 estimate = amcl.estimate().pose * T_base_laser;
      last_m = std::hypot(estimate.x - laser.laser_pose.x, estimate.y - laser.laser_pose.y);
      if (laser.timestamp - log.lasers[kFirstScan].timestamp < kSettleS) continue;
      ++scored;
      sum_squared_m2 += last_m * last_m;
      worst_m = std::max(worst_m, last_m);
    }
    const double rms_m = std::sqrt(sum_squared_m2 / double(std::max<std::size_t>(scored, 1)));
    std::printf("%zu scans, %zu AMCL updates, %zu particles at the end\n", kEndScan - kFirstScan, updates,
                amcl.particles().size());
    std::printf("tracking error after the first %.0f s: RMS %.3f m, worst %.3f m, final %.3f m\n", kSettleS, rms_m,
                worst_m, last_m);

    // Off by a metre or more, AMCL has lost the robot.
    if (scored == 0 || rms_m > 0.5 || worst_m > 1.0) {
      std::fprintf(stderr, "AMCL did not track the logged poses\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
