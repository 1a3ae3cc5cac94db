// The Kinect v2 stairs frame as its 16-bit PNG depth image, levelled by the
// floor found in it with the IMU sample taken with it as the prior: the
// same floor as the height histogram of the stored cloud, the same pitch as
// the accelerometer's.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/io/png_depth.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/floor_calibration.hpp"

namespace {
std::string data_path(const std::string& name) { return std::string(TRAVKIT_TEST_DATA_DIR) + "/" + name; }
}  // namespace

TEST_CASE("real Kinect v2 stairs depth image: floor from the data with the IMU as prior", "[pff][real][floor_calibration]") {
  const travkit::io::GrayImage depth = travkit::io::read_png_depth_file(data_path("kinect2_stairs_frontal_depth.png"));
  REQUIRE(depth.width == 512);
  REQUIRE(depth.height == 424);
  // IMU line: Euler[0-2], Acc[0-2], ... ; the accelerometer reads
  // (-442, 0, 875) raw, its x along the optical axis and z up when level
  // (test_real_data.cpp maps it to the optical frame the same way).
  std::ifstream in(data_path("kinect2_stairs_frontal_imu.txt"));
  std::string line;
  std::vector<double> imu;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '[' || line[0] == 'E') continue;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      if (!f.empty()) imu.push_back(std::stod(f));
  }
  REQUIRE(imu.size() == 12);
  const Eigen::Vector3f acc(static_cast<float>(imu[3]), static_cast<float>(imu[4]), static_cast<float>(imu[5]));
  const Eigen::Vector3f gravity_optical(-acc.y(), -acc.z(), acc.x());
  const double imu_pitch_deg = travkit::rad_to_deg(std::atan2(-double(acc.x()), double(acc.z())));
  // Intrinsics fitted to the organized cloud in test_real_data.cpp (about 366 px, centred).
  travkit::sensors::PinholeIntrinsics k;
  k.fx = k.fy = 366.0f;
  k.cx = 255.5f;
  k.cy = 211.5f;
  k.width = 512;
  k.height = 424;
  k.depth_scale = 0.001f;
  k.range_min_m = 0.3f;
  k.range_max_m = 8.0f;
  travkit::pff::FloorCalibrationParams c;
  c.up_in_sensor = {0.0f, -1.0f, 0.0f};
  c.forward_in_sensor = {0.0f, 0.0f, 1.0f};
  travkit::pff::FloorCalibrator calibrator(c);
  const travkit::pff::FloorPlane floor = calibrator.fit_depth(depth.pixels.data(), depth.width, depth.height, k,
                                                              gravity_optical);
  INFO("h " << floor.height_m << " m, pitch " << floor.pitch_deg << " deg (IMU " << imu_pitch_deg << "), roll "
            << floor.roll_deg << " deg, " << floor.inliers << " of " << floor.candidates << " points");
  REQUIRE(floor.found);
  CHECK(floor.height_m == Approx(0.575f).margin(0.03f));
  CHECK(double(floor.pitch_deg) == Approx(std::abs(imu_pitch_deg)).margin(3.0));
  travkit::pff::PffParams p;
  p.fov_deg = 60.0f;
  travkit::pff::DepthImageFilter filter(travkit::pff::with_floor(p, floor, c.forward_in_sensor), k);
  filter.process(depth.pixels.data(), depth.width, depth.height);
  CHECK(filter.stats().obstacle_points > 10000);  // the steps
  CHECK(filter.stats().wall_bins == 0);
}
