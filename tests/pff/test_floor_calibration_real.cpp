// Floor calibration and the stair rule on every bundled real cloud: the
// floor is found from the data alone (no height or tilt given), and PFF with
// it and the default stair settings puts no virtual wall where the frame has
// no drop. The depth image of the stairs frame, with its IMU sample, is in
// test_floor_calibration_png.cpp (it needs libpng).
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "travkit/io/pcd.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/pff/floor_calibration.hpp"

using travkit::pff::FloorCalibrationParams;
using travkit::pff::FloorPlane;
using travkit::pff::PffParams;

namespace {

std::string data_path(const std::string& name) { return std::string(TRAVKIT_TEST_DATA_DIR) + "/" + name; }

struct Outcome {
  FloorPlane floor;
  travkit::pff::FrameStats stats;
};

Outcome calibrate_and_filter(const std::string& file, const FloorCalibrationParams& c, PffParams p,
                             const std::optional<Eigen::Vector3f>& gravity = std::nullopt) {
  const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(data_path(file));
  const travkit::PointCloud2View cloud = pcd.view();
  Outcome out;
  out.floor = travkit::pff::calibrate_floor(cloud, c, gravity);
  INFO(file << ": h " << out.floor.height_m << " m, roll " << out.floor.roll_deg << " deg, pitch "
            << out.floor.pitch_deg << " deg, " << out.floor.inliers << " of " << out.floor.candidates
            << " points, RMS " << out.floor.rms_m << " m");
  REQUIRE(out.floor.found);
  travkit::pff::Filter filter(travkit::pff::with_floor(p, out.floor, c.forward_in_sensor));
  filter.process(cloud);
  out.stats = filter.stats();
  return out;
}

FloorCalibrationParams optical_frame() {
  FloorCalibrationParams c;
  c.up_in_sensor = {0.0f, -1.0f, 0.0f};
  c.forward_in_sensor = {0.0f, 0.0f, 1.0f};
  c.max_tilt_deg = 60.0f;
  return c;
}

}  // namespace

TEST_CASE("real VLP-16 frame: the floor 4.4 cm below the sensor, no wall", "[pff][real][floor_calibration]") {
  // test_real_data.cpp finds the support surface by a height histogram of
  // the level frame: 0.0459 m. The fit needs no level assumption.
  const Outcome o = calibrate_and_filter("vlp16_indoor_room.pcd", {}, PffParams{});
  CHECK(o.floor.height_m == Approx(0.046).margin(0.01));
  CHECK(o.floor.tilt_deg < 1.0f);
  CHECK(o.floor.inlier_share > 0.3f);
  CHECK(o.stats.wall_bins == 0);
  // Its rings below -5 deg meet the floor within 0.4 m, where the driver
  // reports none, and return from 1.5-3 m, 0.2-0.65 m below the floor, in
  // stacks at one distance: reflections in the polished floor. The paper's
  // rule walls them at 0.5 m.
  CHECK(o.stats.hole_points_in_blind_zone > 500);
  PffParams paper;
  paper.ground_slope_deg = 0.0f;
  paper.blind_hole_depth_m = paper.hole_depth_m;
  paper.skip_blind_zone_rays = false;
  CHECK(calibrate_and_filter("vlp16_indoor_room.pcd", {}, paper).stats.wall_bins > 100);
}

TEST_CASE("real Hesai XT16 frame: the ground about 0.93 m below, no wall", "[pff][real][floor_calibration]") {
  // The data's README: the ground lies about 0.95-1.0 m below the sensor
  // from 2 to 10 m (read off the cloud, not documented by the source).
  const Outcome o = calibrate_and_filter("hesai_xt16_frame.pcd", {}, PffParams{});
  CHECK(o.floor.height_m > 0.90f);
  CHECK(o.floor.height_m < 1.00f);
  CHECK(o.floor.tilt_deg < 2.0f);
  CHECK(o.floor.rms_m < 0.02f);
  CHECK(o.stats.floor_points > 500);
  CHECK(o.stats.wall_bins == 0);
}

TEST_CASE("real Kinect table-top frame: the table top is the support plane, no wall", "[pff][real][floor_calibration]") {
  // A camera looking down at a table 0.7-1.9 m away; no floor is in view,
  // so the plane found is the table top, 46-47 deg below the optical axis.
  PffParams p;
  p.fov_deg = 60.0f;
  p.robot_height_m = 1.0f;
  const Outcome o = calibrate_and_filter("kinect_grabber_frame.pcd", optical_frame(), p);
  CHECK(o.floor.pitch_deg == Approx(46.5f).margin(2.0f));
  CHECK(o.floor.inlier_share > 0.5f);
  CHECK(o.floor.rms_m < 0.01f);
  CHECK(o.stats.wall_bins == 0);
}

TEST_CASE("real Kinect v2 stairs frame: the floor before the steps, no wall", "[pff][real][floor_calibration]") {
  // The cloud is stored levelled: x down, y forward, z right
  // (test_real_data.cpp, which finds the floor 0.575 m below by a height
  // histogram). Up is -x; as a gravity prior it keeps the fit off the
  // flight's slope, which holds more points than the floor.
  FloorCalibrationParams c;
  c.up_in_sensor = {-1.0f, 0.0f, 0.0f};
  c.forward_in_sensor = {0.0f, 1.0f, 0.0f};
  PffParams p;
  p.fov_deg = 60.0f;
  const Outcome o = calibrate_and_filter("kinect2_stairs_frontal.pcd", c, p, Eigen::Vector3f(-1.0f, 0.0f, 0.0f));
  CHECK(o.floor.height_m == Approx(0.575f).margin(0.02f));
  CHECK(o.floor.tilt_deg < 4.0f);
  // An ascending flight: its steps are obstacles, nothing lies below the floor.
  CHECK(o.stats.obstacle_points > 10000);
  CHECK(o.stats.wall_bins == 0);
}
