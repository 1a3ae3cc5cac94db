// The library's own scans of the bundled frames, for the roscore test to
// compare the nodes' output with: no ROS, no messages, the files read with
// travkit's readers and filtered directly.
//
//   travkit_ros_scan_reference cloud FILE.pcd SENSOR_HEIGHT MIN_HEIGHT MAX_HEIGHT HALF_FOV_RAD INCREMENT_RAD RANGE_MIN RANGE_MAX
//   travkit_ros_scan_reference cloud_tf FILE.pcd TX TY TZ QX QY QZ QW MIN_HEIGHT MAX_HEIGHT HALF_FOV_RAD INCREMENT_RAD RANGE_MIN RANGE_MAX
//   travkit_ros_scan_reference depth FILE.pgm FX FY CX CY SENSOR_HEIGHT RANGE_MIN RANGE_MAX
//
// prints one range per line (%.9g, so float32 values survive the text
// exactly; inf and nan spelled out), then one line `stats KEY=N ...` with the
// frame's pff::FrameStats under the keys the nodes use on ~stats. The cloud case builds pff::PffParams
// by hand (field of view 2 * HALF_FOV_RAD centred on +x), not through
// travkit::ros::CloudToScan, so the node's parameter mapping is checked too.
// cloud_tf takes the sensor's pose as a tf transform (translation and
// quaternion, converted as pff_node converts a lookup) and builds a new
// filter with it, where the node hands the pose to its running one.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "travkit/core/angles.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/ros/depth_to_scan.hpp"
#include "../src/transform_pose.hpp"

namespace {

void print(const std::vector<float>& ranges) {
  for (float r : ranges) {
    if (std::isnan(r)) {
      std::printf("nan\n");
    } else if (std::isinf(r)) {
      std::printf("inf\n");
    } else {
      std::printf("%.9g\n", double(r));
    }
  }
}

void print_stats(const travkit::pff::FrameStats& s) {
  std::printf("stats input_points=%" PRIu64 " dropped_invalid=%" PRIu64 " dropped_range=%" PRIu64
              " dropped_height=%" PRIu64 " dropped_fov=%" PRIu64 " floor_points=%" PRIu64 " obstacle_points=%" PRIu64
              " hole_points=%" PRIu64 " hole_bins=%" PRIu32 " wall_bins=%" PRIu32 " filled_bins=%" PRIu32 "\n",
              s.input_points, s.dropped_invalid, s.dropped_range, s.dropped_height, s.dropped_fov, s.floor_points,
              s.obstacle_points, s.hole_points, s.hole_bins, s.wall_bins, s.filled_bins);
}

double number(const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0') throw std::runtime_error(std::string("not a number: '") + text + "'");
  return value;
}

/// a: MIN_HEIGHT MAX_HEIGHT HALF_FOV_RAD INCREMENT_RAD RANGE_MIN RANGE_MAX.
int cloud(const char* file, const travkit::Pose3d& T_base_sensor, char** a) {
  const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(file);
  travkit::pff::PffParams p;
  p.T_base_sensor = T_base_sensor;
  p.min_obstacle_height_m = float(number(a[0]));
  p.robot_height_m = float(number(a[1]));
  p.fov_deg = std::min(360.0f, float(travkit::rad_to_deg(2.0 * number(a[2]))));
  p.resolution_deg = float(travkit::rad_to_deg(number(a[3])));
  p.range_min_m = float(number(a[4]));
  p.range_max_m = float(number(a[5]));
  travkit::pff::Filter filter(p);
  print(filter.process(pcd.view(), 0.0).ranges);
  print_stats(filter.stats());
  return 0;
}

int depth(char** a) {
  const travkit::io::GrayImage image = travkit::io::read_pnm_file(a[0], travkit::io::ByteOrder::kBigEndian);
  travkit::sensors::PinholeIntrinsics k;
  k.fx = float(number(a[1]));
  k.fy = float(number(a[2]));
  k.cx = float(number(a[3]));
  k.cy = float(number(a[4]));
  k.width = image.width;
  k.height = image.height;
  travkit::ros::DepthToScanParams params;
  params.pff.T_base_sensor = travkit::make_pose(0.0, 0.0, number(a[5]));
  params.range_min = number(a[6]);
  params.range_max = number(a[7]);
  k.range_min_m = float(params.depth_min);
  k.range_max_m = float(params.depth_max);
  travkit::pff::DepthImageFilter filter(params.filter_params(k), k);
  print(filter.process(image.pixels.data(), image.width, image.height, 0.0).ranges);
  print_stats(filter.stats());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "cloud" && argc == 10) return cloud(argv[2], travkit::make_pose(0.0, 0.0, number(argv[3])), argv + 4);
    if (mode == "cloud_tf" && argc == 16) {
      struct {
        struct { double x, y, z; } translation;
        struct { double x, y, z, w; } rotation;
      } t{{number(argv[3]), number(argv[4]), number(argv[5])},
          {number(argv[6]), number(argv[7]), number(argv[8]), number(argv[9])}};
      return cloud(argv[2], travkit_ros::pose_from_transform(t), argv + 10);
    }
    if (mode == "depth" && argc == 10) return depth(argv + 2);
    std::fprintf(stderr, "usage: see the comment at the top of scan_reference.cpp\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scan_reference: %s\n", e.what());
    return 2;
  }
}
