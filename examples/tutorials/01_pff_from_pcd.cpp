// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 1: a laser scan from a 3D LiDAR cloud stored as a PCD file.
//
// The Point-cloud Fast Filter (PFF) keeps, in every angle bin around the
// robot, the nearest point the robot could hit: one between its ground
// clearance and its height. The result is a LaserScan that a 2D SLAM or
// navigation stack uses as if it came from a 2D LiDAR, but that also sees
// table tops and overhangs below the robot's height.
//
//   tutorial_01_pff_from_pcd tests/data/vlp16_indoor_room.pcd
#include <algorithm>
#include <cstdio>
#include <exception>

#include "travkit/io/pcd.hpp"
#include "travkit/pff/filter.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s cloud.pcd\n", argv[0]);
    return 2;
  }
  try {
    // The reader keeps the file's bytes and describes them as a ROS
    // PointCloud2 layout, so one view type reads files and messages alike.
    const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(argv[1]);
    const travkit::PointCloud2View cloud = pcd.view();

    // PFF needs the sensor's height above the floor (h_f) and the robot's
    // height (h_r). In this VLP-16 frame the lowest rings see a flat surface
    // 4.6 cm below the sensor, 0.5 to 1 m around it: the surface the sensor
    // stands on, which we take as the floor (tests/pff/test_real_data.cpp
    // measures it).
    travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(0.046f);
    params.robot_height_m = 0.40f;  // h_r: anything lower than this can hit the robot
    params.resolution_deg = 0.4f;   // one beam per 0.4 deg: 900 beams over the default 360 deg
    travkit::pff::Filter pff(params);  // checks every field; a bad one throws travkit::Error naming it

    const travkit::LaserScan& scan = pff.process(cloud, /*stamp [s]=*/0.0);
    std::size_t hits = 0;
    float nearest_m = scan.range_max, farthest_m = 0.0f;
    for (const float r : scan.ranges) {
      if (!scan.is_hit(r)) continue;  // +inf: nothing in that bin
      ++hits;
      nearest_m = std::min(nearest_m, r);
      farthest_m = std::max(farthest_m, r);
    }
    const travkit::pff::FrameStats& stats = pff.stats();
    std::printf("%zu points: %llu obstacle, %llu floor, %llu above h_r or in the ground clearance\n",
                cloud.size(), static_cast<unsigned long long>(stats.obstacle_points),
                static_cast<unsigned long long>(stats.floor_points),
                static_cast<unsigned long long>(stats.dropped_height));
    std::printf("%zu beams, %zu hits from %.2f m to %.2f m\n", scan.size(), hits, double(nearest_m),
                double(farthest_m));

    // The room is about 7 x 11 m with furniture: most beams must hit
    // something, and nothing lies farther than its diagonal, 13 m.
    if (hits < scan.size() / 2 || farthest_m > 13.0f) {
      std::fprintf(stderr, "implausible scan for this room\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
