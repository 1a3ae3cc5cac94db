// SPDX-License-Identifier: BSD-3-Clause
// The C++ side of the Python tests: each command runs one block on bundled
// data as a C++ user would write it and prints every float in hex (%a), so
// the tests compare the bindings' results bit for bit. The bench-* commands
// time the C++ call the binding-overhead benchmark compares with.
//
//   travkit_py_reference pff CLOUD.pcd SENSOR_HEIGHT_M ROBOT_HEIGHT_M
//   travkit_py_reference depth DEPTH.pgm INTRINSICS.xml
//   travkit_py_reference floors PRESSURE.csv
//   travkit_py_reference frontiers MAP.yaml X_M Y_M
//   travkit_py_reference bench-pff CLOUD.pcd RUNS
//   travkit_py_reference bench-depth DEPTH.pgm INTRINSICS.xml RUNS
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <stdexcept>
#include <vector>

#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/goal_selection.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/pff/pff.hpp"
#include "travkit/sensors/depth_camera.hpp"

namespace {

using Xyz = std::array<float, 3>;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void print_scan(const travkit::LaserScan& scan) {
  std::printf("beams %zu\nangle_min %a\nangle_increment %a\n", scan.size(), double(scan.angle_min),
              double(scan.angle_increment));
  for (const float r : scan.ranges) std::printf("%a\n", double(r));
}

void print_stats(const travkit::pff::FrameStats& s) {
  std::printf("stats %llu %llu %llu %llu %llu %llu %llu %llu %u %u %u\n",
              static_cast<unsigned long long>(s.input_points), static_cast<unsigned long long>(s.dropped_invalid),
              static_cast<unsigned long long>(s.dropped_range), static_cast<unsigned long long>(s.dropped_height),
              static_cast<unsigned long long>(s.dropped_fov), static_cast<unsigned long long>(s.floor_points),
              static_cast<unsigned long long>(s.obstacle_points), static_cast<unsigned long long>(s.hole_points),
              s.hole_bins, s.wall_bins, s.filled_bins);
}

/// The PCD's x, y, z as packed float triples: the layout of a C-contiguous
/// (N, 3) float32 numpy array, which is what the binding is timed on.
std::vector<Xyz> packed_points(const travkit::io::PcdCloud& pcd) {
  std::vector<Xyz> points;
  travkit::for_each_point(pcd.view(), [&](std::size_t, float x, float y, float z) { points.push_back({x, y, z}); });
  return points;
}

travkit::pff::PffParams kinect_params() {
  // The pose tests/pff/test_real_data.cpp gives the Kinect frame.
  travkit::pff::PffParams params;
  params.T_base_sensor = travkit::make_pose<double>(0.0, 0.0, 1.0, 0.0, travkit::deg_to_rad(45.0), 0.0) *
                         travkit::sensors::T_body_optical();
  params.robot_height_m = 1.0f;
  params.fov_deg = 90.0f;
  return params;
}

/// Median time of `call` [ns] over `runs` runs, after one warm-up.
template <class Call>
double median_ns(int runs, Call&& call) {
  call();
  std::vector<double> times;
  for (int k = 0; k < runs; ++k) {
    const auto start = std::chrono::steady_clock::now();
    call();
    times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + std::ptrdiff_t(times.size() / 2), times.end());
  return times[times.size() / 2];
}

int run(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  const auto arg = [&](int k) -> std::string {
    if (k >= argc) throw std::runtime_error("missing argument " + std::to_string(k) + " of " + command);
    return argv[k];
  };
  if (command == "pff") {
    const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(arg(2));
    travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(std::stof(arg(3)));
    params.robot_height_m = std::stof(arg(4));
    travkit::pff::Filter filter(params);
    print_scan(filter.process(pcd.view(), 0.0));
    print_stats(filter.stats());
  } else if (command == "depth") {
    const travkit::io::GrayImage image = travkit::io::read_pnm_file(arg(2));
    const std::vector<std::uint16_t>& depth = image.pixels;
    travkit::pff::DepthImageFilter filter(kinect_params(), travkit::sensors::from_openni_xml(read_text(arg(3))));
    print_scan(filter.process(depth.data(), image.width, image.height, 0.0));
    print_stats(filter.stats());
  } else if (command == "floors") {
    std::ifstream csv(arg(2));
    std::string line;
    std::getline(csv, line);  // time_s,pressure_pa
    travkit::floors::BarometricFloorEstimator estimator;
    std::vector<travkit::floors::FloorTransition> changes;
    while (std::getline(csv, line)) {
      const std::size_t comma = line.find(',');
      const travkit::floors::FloorEstimate e =
          estimator.update(std::stod(line.substr(0, comma)), std::stod(line.substr(comma + 1)));
      if (e.transition) changes.push_back(*e.transition);
    }
    if (const auto last = estimator.finish()) changes.push_back(*last);
    for (const auto& c : changes) {
      std::printf("transition %a %a %d %d %a %d %d\n", c.t_start_s, c.t_end_s, c.from_floor, c.to_floor,
                  c.height_change_m, int(c.kind), int(c.tentative));
    }
    std::printf("accepted %zu floors %zu\n", estimator.stats().accepted, estimator.mixture().floors().size());
  } else if (command == "frontiers") {
    const travkit::mapping::MapFile map = travkit::mapping::read_map(arg(2));
    travkit::exploration::ClassifiedGrid cells;
    travkit::exploration::classify(map.grid, cells);
    travkit::exploration::FrontierDetector detector;
    const travkit::exploration::FrontierSet& frontiers = detector.detect(cells);
    travkit::exploration::GoalSelector selector;
    const auto choice = selector.choose(cells, frontiers, {std::stod(arg(3)), std::stod(arg(4))}, 0.2);
    std::printf("frontier_cells %zu regions %zu\n", frontiers.frontier_cells, frontiers.regions.size());
    if (choice.goal) {
      std::printf("goal %d %d %a\n", choice.goal->cell.x(), choice.goal->cell.y(), choice.goal->path_distance_m);
    }
  } else if (command == "bench-pff") {
    const std::vector<Xyz> points = packed_points(travkit::io::read_pcd_file(arg(2)));
    travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(0.046f);
    travkit::pff::Filter filter(params);
    const double ns = median_ns(std::stoi(arg(3)), [&] { (void)filter.process(travkit::PointSpan<Xyz>(points), 0.0); });
    std::printf("%.1f\n", ns);
  } else if (command == "bench-depth") {
    const travkit::io::GrayImage image = travkit::io::read_pnm_file(arg(2));
    travkit::pff::DepthImageFilter filter(kinect_params(), travkit::sensors::from_openni_xml(read_text(arg(3))));
    const double ns = median_ns(std::stoi(arg(4)), [&] {
      (void)filter.process(image.pixels.data(), image.width, image.height, 0.0);
    });
    std::printf("%.1f\n", ns);
  } else {
    std::fprintf(stderr, "usage: travkit_py_reference pff|depth|floors|frontiers|bench-pff|bench-depth ...\n");
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
