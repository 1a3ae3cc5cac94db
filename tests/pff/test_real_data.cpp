// PFF on real recordings (tests/data/README.md): a VLP-16 revolution, a
// Kinect v1 frame as a cloud and as a depth image, and a Kinect v2 frame of
// a staircase with its IMU sample. None of them has ground truth, so every
// expected value here is computed from the data itself, in the plainest
// way, and compared with what the filter reports.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/sensors/depth_camera.hpp"

using travkit::LaserScan;
using travkit::pff::Band;
using travkit::pff::BinAccumulator;
using travkit::pff::DepthImageFilter;
using travkit::pff::Filter;
using travkit::pff::PffParams;

namespace {

std::string data_path(const std::string& name) { return std::string(TRAVKIT_TEST_DATA_DIR) + "/" + name; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The beam whose bin holds direction (x, y), from the documented layout:
/// beam i at -theta/2 + i R covers [beam - R/2, beam + R/2), with theta and R
/// taken in double (the LaserScan header's float copies are 1e-7 rad off,
/// and real VLP-16 azimuths, quantised to 0.01 deg, often fall exactly on a
/// bin edge). Returns -1 outside the scan.
long bin_of(const PffParams& params, std::size_t beams, double x, double y) {
  const double angle = std::atan2(y, x);
  const double angle_min = -travkit::deg_to_rad(double(params.fov_deg)) / 2.0;
  const double increment = travkit::deg_to_rad(double(params.resolution_deg));
  long k = static_cast<long>(std::floor((angle - angle_min) / increment + 0.5));
  const long n = static_cast<long>(beams);
  if (params.fov_deg >= 360.0f) return ((k % n) + n) % n;
  if (std::abs(angle) > -angle_min) return -1;
  return std::clamp(k, 0L, n - 1);  // the last bin also takes angles up to +theta/2
}

/// Per beam, the smallest horizontal distance of the points whose height
/// lies in [z_low, z_high] (+inf where none): PFF's nearest-obstacle rule
/// written out by hand.
std::vector<double> nearest_per_bin(const std::vector<Eigen::Vector3d>& base_points, const PffParams& params,
                                    std::size_t beams) {
  const double z_low = double(params.min_obstacle_height_m), z_high = double(params.robot_height_m),
               range_min = double(params.range_min_m);
  std::vector<double> nearest(beams, std::numeric_limits<double>::infinity());
  for (const Eigen::Vector3d& p : base_points) {
    if (!(p.z() >= z_low && p.z() <= z_high)) continue;
    const double d = std::hypot(p.x(), p.y());
    if (d < range_min) continue;
    const long b = bin_of(params, beams, p.x(), p.y());
    if (b >= 0) nearest[std::size_t(b)] = std::min(nearest[std::size_t(b)], d);
  }
  return nearest;
}

std::size_t filled(const LaserScan& scan) {
  return static_cast<std::size_t>(
      std::count_if(scan.ranges.begin(), scan.ranges.end(), [](float r) { return std::isfinite(r); }));
}

}  // namespace

// ---------------------------------------------------------------------------
// VLP-16, one revolution in a furnished room.
//
// The frame shows no floor. Its lowest returns (z down to -0.71 m, 5.8 m
// away, behind the sensor) lie on vertical faces, one laser per face at
// z = -d tan(elevation), so the room's floor is at least 0.71 m below the
// sensor and never hit; in front of the sensor the lower lasers (-15 to
// -7 deg) return almost nothing. The one horizontal surface in view is the
// one the sensor stands on: 4-5 cm below the optical centre (a VLP-16's
// optical centre is 37.7 mm above its base), hit by the -5 and -3 deg lasers
// at 0.53 m and 0.85-0.9 m over the same azimuths, i.e. at the same height by
// two lasers, which a vertical face cannot give. That surface is the floor
// PFF must use: a robot carrying this sensor drives on it, and h_f is the
// sensor's height above it.
//
// Estimate: histogram z in 1 cm bins; the floor is the lowest bin that holds
// at least 2 % of all points and at least 50 points each from two lasers;
// h_f is minus the median z of that bin's points.
TEST_CASE("real VLP-16 frame: PFF with h_f from the data's support surface", "[pff][real][vlp16]") {
  const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(data_path("vlp16_indoor_room.pcd"));
  const travkit::PointCloud2View cloud = pcd.view();
  REQUIRE(cloud.size() == 14831);
  const travkit::FieldAccessor channel = cloud.field("channel");

  std::vector<Eigen::Vector3f> points(cloud.size());
  std::vector<int> laser(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    points[i] = cloud.position(i);
    laser[i] = static_cast<int>(channel.read(cloud.point_bytes(0, i)));
  }
  std::map<long, std::vector<std::size_t>> by_cm;
  for (std::size_t i = 0; i < points.size(); ++i) by_cm[long(std::floor(double(points[i].z()) * 100.0))].push_back(i);
  double h_f = 0.0;
  bool found = false;
  long band_cm = 0;
  std::size_t band_points = 0;
  for (const auto& [cm, members] : by_cm) {
    if (double(members.size()) < 0.02 * double(points.size())) continue;
    std::map<int, int> per_laser;
    for (std::size_t i : members) ++per_laser[laser[i]];
    const auto dense_lasers = std::count_if(per_laser.begin(), per_laser.end(), [](const auto& e) { return e.second >= 50; });
    if (dense_lasers < 2) continue;
    std::vector<float> z;
    for (std::size_t i : members) z.push_back(points[i].z());
    std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
    h_f = -double(z[z.size() / 2]);
    found = true;
    band_cm = cm;
    band_points = members.size();
    break;
  }
  REQUIRE(found);
  INFO("floor band [" << band_cm << ", " << band_cm + 1 << ") cm, " << band_points << " points, h_f = " << h_f);
  CHECK(h_f > 0.035);  // measured: 0.0459 m
  CHECK(h_f < 0.060);

  PffParams params = PffParams::with_sensor_height(float(h_f));
  params.robot_height_m = 0.40f;
  const auto h = float(h_f);

  SECTION("the scan is the per-bin minimum distance of the obstacle band, computed by hand") {
    params.detect_holes = false;  // the plain nearest-obstacle rule, no virtual walls
    Filter filter(params);
    const LaserScan& scan = filter.process(cloud);
    REQUIRE(scan.ranges.size() == 900);
    std::vector<Eigen::Vector3d> base;
    for (const Eigen::Vector3f& p : points) base.emplace_back(p.x(), p.y(), double(p.z()) + h_f);
    // Heights compared in float as the filter forms them would only move
    // points lying within 1e-7 m of a band edge; none does in this frame.
    const std::vector<double> expected = nearest_per_bin(base, params, scan.ranges.size());
    std::size_t agree = 0, expected_filled = 0;
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      if (std::isfinite(expected[b])) ++expected_filled;
      const bool both_empty = !std::isfinite(expected[b]) && std::isinf(scan.ranges[b]);
      if (both_empty || std::abs(double(scan.ranges[b]) - expected[b]) < 1e-4) {
        ++agree;
      } else {
        UNSCOPED_INFO("beam " << b << ": scan " << scan.ranges[b] << ", by hand " << expected[b]);
      }
    }
    INFO("filled " << filled(scan) << " of 900, by hand " << expected_filled << ", agreeing " << agree);
    CHECK(agree == scan.ranges.size());
    CHECK(filled(scan) == expected_filled);
    // Most directions hold an obstacle between 0.05 and 0.40 m above the
    // support surface (walls, furniture): measured 828 of 900 beams.
    CHECK(filled(scan) >= 800);
    // Every range lies inside the ~7 x 11 m room: no farther than its
    // diagonal, 13 m (measured: 0.48-8.3 m).
    for (float r : scan.ranges) {
      if (!std::isfinite(r)) continue;
      CHECK(r >= params.range_min_m);
      CHECK(r <= 13.0f);
    }
  }

  SECTION("points at the support surface's height are floor; the rest of the bands add up") {
    Filter filter(params);
    filter.process(cloud);
    std::size_t near_floor = 0, as_floor = 0;
    for (const Eigen::Vector3f& p : points) {
      if (std::abs(p.z() + h) > 0.01f) continue;
      ++near_floor;
      if (filter.classify(p.x(), p.y(), p.z()).band == Band::kFloor) ++as_floor;
    }
    INFO(as_floor << " of " << near_floor << " points within 1 cm of -h_f are floor");
    CHECK(near_floor > 500);
    CHECK(as_floor == near_floor);
    const travkit::pff::FrameStats& s = filter.stats();
    CHECK(s.input_points == cloud.size());
    CHECK(s.dropped_invalid + s.dropped_range + s.dropped_height + s.dropped_fov + s.floor_points +
              s.obstacle_points + s.hole_points ==
          s.input_points);
    // Counts by hand: floor band [-0.08, 0.03], obstacle band [0.05, 0.40],
    // holes below -0.08, all relative to the support surface.
    std::uint64_t floor = 0, obstacle = 0, hole = 0;
    for (const Eigen::Vector3f& p : points) {
      const float z = p.z() + h;
      if (std::hypot(p.x(), p.y()) < params.range_min_m) continue;
      if (z >= 0.05f && z <= 0.40f) ++obstacle;
      else if (z >= -0.08f && z <= 0.03f) ++floor;
      else if (z < -0.08f) ++hole;
    }
    CHECK(s.floor_points == floor);
    CHECK(s.obstacle_points == obstacle);
    CHECK(s.hole_points == hole);
  }

  SECTION("with holes on: no wall by default; the paper's rule walls the reflections, only ever shortening a bin") {
    // Behind the sensor the returns reach down to -0.71 m. Their rays meet
    // the floor inside the sensor's minimum range (nearer than any floor
    // return of the frame): reflections in the polished floor, which the
    // default stair rule sets aside (test_floor_calibration_real.cpp).
    Filter by_default(params);
    by_default.process(cloud);
    CHECK(by_default.stats().wall_bins == 0);
    CHECK(by_default.stats().hole_points_in_blind_zone > 500);
    // The paper's rule takes them for a drop. A wall only ever shortens a
    // bin, and it stands where the surface was last seen or (no surface
    // seen in that bin) at the fixed distance.
    PffParams paper = params;
    paper.ground_slope_deg = 0.0f;
    paper.blind_hole_depth_m = paper.hole_depth_m;
    paper.skip_blind_zone_rays = false;
    Filter filter(paper);
    const LaserScan& scan = filter.process(cloud);
    PffParams plain = params;
    plain.detect_holes = false;
    Filter without(plain);
    const LaserScan& obstacles_only = without.process(cloud);
    CHECK(filter.stats().hole_bins > 0);
    CHECK(filter.stats().wall_bins > 0);
    std::uint32_t walls = 0;
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      if (filter.winners()[b] == BinAccumulator::kVirtualWall) {
        ++walls;
        CHECK(scan.ranges[b] <= obstacles_only.ranges[b]);
      } else {
        CHECK((scan.ranges[b] == obstacles_only.ranges[b] ||
               (std::isinf(scan.ranges[b]) && std::isinf(obstacles_only.ranges[b]))));
      }
    }
    CHECK(walls == filter.stats().wall_bins);
    INFO("hole bins " << filter.stats().hole_bins << ", wall bins " << walls);
  }
}

// ---------------------------------------------------------------------------
// Kinect v1 (OpenNI grabber), the same frame as an organized cloud in the
// optical frame and as a 16-bit millimetre depth image.
//
// Pose: the data has no ground truth. Its dominant plane (the table top,
// about 70 % of the returns) lies 0.71 m from the camera with its normal
// 46 deg from the image's up axis and 4 deg of roll, so a camera 1 m above
// the floor pitched down 45 deg makes it a low table at ~0.29 m, nearly
// level. h_r = 1.0 m (the paper's tallest robot) keeps the table top and the
// objects on it in the obstacle band. The test checks agreement and sanity,
// not absolute numbers.
TEST_CASE("real Kinect frame: cloud and depth image paths agree", "[pff][real][kinect]") {
  const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(data_path("kinect_grabber_frame.pcd"));
  const travkit::PointCloud2View cloud = pcd.view();
  const travkit::io::GrayImage depth = travkit::io::read_pnm_file(data_path("kinect_grabber_depth_mm.pgm"));
  REQUIRE(cloud.width() == 640);
  REQUIRE(cloud.height() == 480);
  REQUIRE(depth.width == 640);
  REQUIRE(depth.height == 480);

  const travkit::sensors::PinholeIntrinsics from_xml =
      travkit::sensors::from_openni_xml(read_text(data_path("kinect_grabber_intrinsics.xml")));
  const travkit::sensors::PinholeIntrinsics preset = travkit::sensors::kinect_preset();
  CHECK(from_xml.fx == preset.fx);
  CHECK(from_xml.cx == preset.cx);
  CHECK(from_xml.cy == preset.cy);
  CHECK(from_xml.depth_scale == preset.depth_scale);

  // The cloud's NaNs are exactly the image's zeros, and every depth is in
  // the preset's 0.5-5 m, so both paths start from the same valid pixels.
  std::size_t zeros = 0, mismatched = 0;
  float farthest = 0.0f;
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    const bool no_return = depth.pixels[i] == 0;
    zeros += no_return ? 1u : 0u;
    mismatched += no_return == std::isfinite(cloud.position(i).z()) ? 1u : 0u;
    if (!no_return) farthest = std::max(farthest, cloud.position(i).norm());
  }
  REQUIRE(mismatched == 0);
  CHECK(zeros == 35625);

  PffParams params;
  params.T_base_sensor = travkit::make_pose<double>(0.0, 0.0, 1.0, 0.0, travkit::deg_to_rad(45.0), 0.0) *
                         travkit::sensors::T_body_optical();
  params.robot_height_m = 1.0f;
  params.fov_deg = 90.0f;
  params.resolution_deg = 0.4f;

  const auto compare = [&](const LaserScan& a, const LaserScan& b) {
    REQUIRE(a.ranges.size() == b.ranges.size());
    std::size_t either = 0, agree = 0;
    for (std::size_t i = 0; i < a.ranges.size(); ++i) {
      const bool fa = std::isfinite(a.ranges[i]), fb = std::isfinite(b.ranges[i]);
      if (!fa && !fb) continue;
      ++either;
      if (fa && fb && std::abs(a.ranges[i] - b.ranges[i]) <= 0.01f) ++agree;
    }
    INFO("filled: cloud " << filled(a) << ", depth " << filled(b) << "; within 1 cm " << agree << " of " << either);
    CHECK(either > 100);  // measured: all 226 beams (the pitched camera's rays fan out to +-45 deg)
    CHECK(double(agree) >= 0.99 * double(either));
    const long count_a = long(filled(a)), count_b = long(filled(b));
    CHECK(std::abs(count_a - count_b) <= 2);
    // Sanity: a horizontal distance is at most the point's distance from
    // the camera, and the lowest image row looks 45 + 24.6 = 69.6 deg down,
    // so it meets the table top (0.71 m below the camera) 0.26 m ahead:
    // nothing is seen nearer (measured: 0.298 m).
    for (float r : a.ranges) {
      if (std::isfinite(r)) {
        CHECK(r > 0.25f);
        CHECK(r <= farthest);
      }
    }
  };

  SECTION("fixed pose") {
    Filter cloud_filter(params);
    const LaserScan& from_cloud = cloud_filter.process(cloud);
    DepthImageFilter image_filter(params, from_xml);
    const LaserScan& from_image = image_filter.process(depth.pixels.data(), depth.width, depth.height);
    compare(from_cloud, from_image);
    CHECK(image_filter.stats().dropped_invalid == zeros);
    CHECK(cloud_filter.stats().dropped_invalid == zeros);
    CHECK(image_filter.stats().obstacle_points > 100000);
  }

  SECTION("levelled by a gravity reading") {
    // The accelerometer of a camera pitched 46 deg down and rolled 4 deg
    // (the table plane's attitude), in the optical frame.
    const Eigen::Matrix3f R_body_optical = travkit::sensors::R_body_optical();
    const Eigen::Matrix3f R_level_body =
        travkit::make_pose<float>(0, 0, 0, travkit::deg_to_rad(4.0f), travkit::deg_to_rad(46.0f), 0).linear();
    const Eigen::Vector3f gravity = (R_level_body * R_body_optical).transpose() * Eigen::Vector3f(0, 0, 9.81f);
    Filter cloud_filter(params);
    const LaserScan& from_cloud = cloud_filter.process(cloud, 0.0, gravity);
    DepthImageFilter image_filter(params, preset);
    const LaserScan& from_image = image_filter.process(depth.pixels.data(), depth.width, depth.height, 0.0, gravity);
    compare(from_cloud, from_image);
  }
}

// ---------------------------------------------------------------------------
// Kinect v2 frame of an ascending staircase, with the IMU sample taken with it.
//
// Frames. The file is NOT in the camera's optical frame: its points have x
// in [-0.57, 0.97] m, y in [0.3, 5.1] m and z in [-2.2, 2.3] m, the image
// rows run along +x and the columns along +z, and the floor is the plane
// x = 0.58. stair-perception's recorder (test/reader.cpp) rotates every
// Kinect frame by the IMU attitude before saving it, into a levelled frame
// L with x down, y forward (the camera's heading) and z right. We show that
// from the data: fitting a pinhole projection to the organized grid (DLT,
// pixel (u, v) ~ K R_opt_L p_L) gives Kinect v2 depth intrinsics (fx = fy =
// 366, cx = 256, cy = 209) and an optical axis 27.1 deg below L's horizon
// with no roll and no yaw.
//
// IMU axes. Line 3 is "Euler[0-2], Acc[0-2], Gyo[0-2], Mag[0-2]": Euler =
// (26.96, 0.12, 48.8) deg are pitch, roll, yaw (the recorder's names), Acc =
// (-442, 0, 875) raw counts (|Acc| = 980: 1 g). A camera pitched down by p
// with REP-103 body axes (x forward, y left, z up) reads f = g (-sin p, 0,
// cos p) at rest, so Acc gives p = atan2(442, 875) = 26.8 deg nose down,
// matching Euler[0] and the 27.1 deg of the fit: the IMU's axes are the
// camera's body axes. In the optical frame (x = -body y, y = -body z,
// z = body x) the reading is g_opt = (-Acc[1], -Acc[2], Acc[0]).
//
// Test. We undo the recorder's levelling with the fitted R_opt_L (the raw,
// tilted cloud the camera delivered; its 0,0,0 no-return points stay at the
// sensor origin) and let PFF level it again from the accelerometer alone.
// Expected values come from the recorder's levelled points L, so the check
// is that two independent levellings (the recorder's IMU quaternion, PFF's
// accelerometer) put the stairs at the same place. In L the floor near the
// camera is level to 1 cm over the first metre (a residual roll of about
// 2.5 deg shows across the full 4 m width; the checks stay in the middle).
TEST_CASE("real Kinect v2 stair frame levelled by its IMU: first riser distance", "[pff][real][kinect2][tilt]") {
  const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(data_path("kinect2_stairs_frontal.pcd"));
  const travkit::PointCloud2View cloud = pcd.view();
  REQUIRE(cloud.width() == 512);
  REQUIRE(cloud.height() == 424);

  // IMU sample: the third line's values 4-6 are Acc[0-2].
  std::vector<double> imu;
  {
    std::istringstream lines(read_text(data_path("kinect2_stairs_frontal_imu.txt")));
    std::string line;
    for (int i = 0; i < 3; ++i) std::getline(lines, line);
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      if (!field.empty()) imu.push_back(std::stod(field));
    }
  }
  REQUIRE(imu.size() == 12);
  const Eigen::Vector3d acc(imu[3], imu[4], imu[5]);
  CHECK(acc.norm() == Approx(980.0).epsilon(0.01));
  const double acc_pitch_deg = travkit::rad_to_deg(std::atan2(-acc.x(), acc.z()));
  CHECK(acc_pitch_deg == Approx(imu[0]).margin(0.5));  // 26.80 vs Euler[0] = 26.96
  CHECK(std::abs(imu[1]) < 0.5);                       // Euler[1]: no roll

  // Pinhole fit to the organized grid, in double: each valid pixel gives
  // two rows of A h = 0 with h the 3x3 projection P = K R_opt_L. Two passes;
  // the second drops the 4 % of pixels more than 2 px off the first fit
  // (mixed pixels at depth edges and stray returns).
  std::vector<Eigen::Vector3d> L(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) L[i] = cloud.position(i).cast<double>();
  const auto is_return = [](const Eigen::Vector3d& p) { return p.allFinite() && !p.isZero(); };
  Eigen::Matrix3d K, R_opt_L;
  std::vector<bool> use(L.size(), true);
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix<double, 9, 9> normal = Eigen::Matrix<double, 9, 9>::Zero();
    for (std::size_t i = 0; i < L.size(); ++i) {
      if (!is_return(L[i]) || !use[i]) continue;
      const Eigen::Vector3d p = L[i].normalized();
      const double u = double(i % cloud.width()), v = double(i / cloud.width());
      Eigen::Matrix<double, 9, 1> a, b;
      a << p.x(), p.y(), p.z(), 0, 0, 0, -u * p.x(), -u * p.y(), -u * p.z();
      b << 0, 0, 0, p.x(), p.y(), p.z(), -v * p.x(), -v * p.y(), -v * p.z();
      normal += a * a.transpose() + b * b.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> solver(normal);
    const Eigen::Matrix<double, 9, 1> h = solver.eigenvectors().col(0);
    Eigen::Matrix3d P;
    P << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
    // RQ decomposition P = K R through a QR of the row-reversed transpose.
    Eigen::Matrix3d J;
    J << 0, 0, 1, 0, 1, 0, 1, 0, 0;
    const Eigen::HouseholderQR<Eigen::Matrix3d> qr((J * P).transpose());
    const Eigen::Matrix3d Q = qr.householderQ();
    const Eigen::Matrix3d R = qr.matrixQR().triangularView<Eigen::Upper>();
    K = J * R.transpose() * J;
    R_opt_L = J * Q.transpose();
    for (int k = 0; k < 3; ++k) {
      if (K(k, k) < 0) {
        K.col(k) *= -1.0;
        R_opt_L.row(k) *= -1.0;
      }
    }
    if (R_opt_L.determinant() < 0) R_opt_L *= -1.0;  // P is known up to sign
    K /= K(2, 2);
    for (std::size_t i = 0; i < L.size(); ++i) {
      if (!is_return(L[i])) continue;
      const Eigen::Vector3d q = K * R_opt_L * L[i];
      const double u = double(i % cloud.width()), v = double(i / cloud.width());
      use[i] = std::hypot(q.x() / q.z() - u, q.y() / q.z() - v) < 2.0;
    }
  }
  INFO("K = [" << K(0, 0) << " " << K(0, 1) << " " << K(0, 2) << "; " << K(1, 1) << " " << K(1, 2) << "]");
  CHECK(K(0, 0) == Approx(366.0).margin(15.0));
  CHECK(K(1, 1) == Approx(366.0).margin(15.0));
  CHECK(K(0, 2) == Approx(256.0).margin(10.0));
  CHECK(K(1, 2) == Approx(212.0).margin(10.0));
  CHECK(std::abs(K(0, 1)) < 2.0);
  const std::size_t inliers = std::size_t(std::count(use.begin(), use.end(), true));
  INFO("pixels within 2 px of the fit: " << inliers);
  CHECK(inliers > 200000);  // measured: 208,265 of 216,979 returns
  // The optical axis in L (x down, y forward, z right): pitched down by the
  // accelerometer's angle, no yaw; the image's x axis stays horizontal.
  const Eigen::Vector3d optical_z = R_opt_L.row(2).transpose();
  const Eigen::Vector3d optical_x = R_opt_L.row(0).transpose();
  const double fit_pitch_deg = travkit::rad_to_deg(std::asin(optical_z.x()));
  INFO("optical axis " << fit_pitch_deg << " deg below the horizon; accelerometer " << acc_pitch_deg);
  CHECK(fit_pitch_deg == Approx(acc_pitch_deg).margin(1.0));
  CHECK(std::abs(travkit::rad_to_deg(std::atan2(optical_z.z(), optical_z.y()))) < 1.0);  // yaw
  CHECK(std::abs(travkit::rad_to_deg(std::asin(optical_x.x()))) < 1.0);                  // roll

  // Height of the camera above the floor, from L: the floor is the lowest
  // dense band (x is down in L). Histogram x in 1 cm bins; from the deepest
  // bin holding at least 2 % of the returns, walk up while bins stay above
  // 2 %; h_f is the centre of the fullest bin of that band.
  std::map<long, std::size_t> by_cm;
  std::size_t returns = 0;
  for (const Eigen::Vector3d& p : L) {
    if (!is_return(p)) continue;
    ++returns;
    ++by_cm[long(std::floor(p.x() * 100.0))];
  }
  long deepest = std::numeric_limits<long>::min();
  for (const auto& [cm, n] : by_cm)
    if (double(n) >= 0.02 * double(returns)) deepest = std::max(deepest, cm);
  REQUIRE(deepest != std::numeric_limits<long>::min());
  long mode = deepest;
  for (long cm = deepest; double(by_cm[cm]) >= 0.02 * double(returns); --cm)
    if (by_cm[cm] > by_cm[mode]) mode = cm;
  const double h_f = (double(mode) + 0.5) / 100.0;
  INFO("h_f = " << h_f << " m");
  CHECK(h_f == Approx(0.58).margin(0.03));  // measured: 0.575 m

  // The raw camera cloud: p_opt = R_opt_L p_L (0,0,0 stays 0,0,0).
  std::vector<Eigen::Vector3f> raw(L.size());
  std::size_t zero_points = 0;
  for (std::size_t i = 0; i < L.size(); ++i) {
    raw[i] = (R_opt_L * L[i]).cast<float>();
    zero_points += L[i].isZero() ? 1u : 0u;
  }
  CHECK(zero_points > 0);  // measured: 109
  const Eigen::Vector3f gravity_opt(float(-acc.y()), float(-acc.z()), float(acc.x()));

  PffParams params;
  params.T_base_sensor = travkit::make_pose<double>(0.0, 0.0, double(h_f)) * travkit::sensors::T_body_optical();
  params.robot_height_m = 0.40f;
  params.fov_deg = 90.0f;
  params.resolution_deg = 0.4f;
  Filter filter(params);
  const LaserScan& scan = filter.process(raw, 0.0, gravity_opt);
  // The no-return points sit at the sensor: horizontal distance 0 < range_min.
  CHECK(filter.stats().dropped_range >= zero_points);
  CHECK(filter.stats().dropped_invalid == 0);

  // The recorder's levelled points in the base frame: x forward = L's y,
  // y left = -L's z, z up = h_f - L's x.
  std::vector<Eigen::Vector3d> base;
  for (const Eigen::Vector3d& p : L)
    if (is_return(p)) base.emplace_back(p.y(), -p.z(), h_f - p.x());

  // The first riser: in a central window of +-5 deg, the nearest returns
  // more than min_obstacle_height above the floor (and below h_r).
  const double half_window = travkit::deg_to_rad(5.0);
  double riser = std::numeric_limits<double>::infinity();
  std::size_t floor_before = 0, floor_before_as_floor = 0;
  for (const Eigen::Vector3d& p : base) {
    if (std::abs(std::atan2(p.y(), p.x())) > half_window) continue;
    if (p.z() >= double(params.min_obstacle_height_m) && p.z() <= double(params.robot_height_m))
      riser = std::min(riser, std::hypot(p.x(), p.y()));
  }
  INFO("first riser " << riser << " m ahead");
  REQUIRE(std::isfinite(riser));
  CHECK(riser == Approx(0.5).margin(0.1));  // README: the steps start 0.5 m away
  // The floor in front of it, as PFF's levelled transform sees it.
  for (std::size_t i = 0; i < L.size(); ++i) {
    if (!is_return(L[i])) continue;
    const Eigen::Vector3d p(L[i].y(), -L[i].z(), h_f - L[i].x());
    if (std::abs(std::atan2(p.y(), p.x())) > half_window || std::hypot(p.x(), p.y()) > riser - 0.03) continue;
    ++floor_before;
    if (filter.classify(raw[i].x(), raw[i].y(), raw[i].z()).band == Band::kFloor) ++floor_before_as_floor;
  }
  INFO(floor_before_as_floor << " of " << floor_before << " returns before the riser are floor");
  CHECK(floor_before > 1000);
  CHECK(double(floor_before_as_floor) >= 0.99 * double(floor_before));

  const std::vector<double> expected = nearest_per_bin(base, params, scan.ranges.size());
  std::size_t checked = 0;
  for (int k = -12; k <= 12; ++k) {  // the beams at -4.8, -4.4, ..., +4.8 deg
    const double deg = 0.4 * k;
    const auto b = scan.beam_index(float(travkit::deg_to_rad(deg)));
    REQUIRE(b);
    INFO("beam " << *b << " at " << deg << " deg: scan " << scan.ranges[*b] << ", levelled points "
                 << expected[*b]);
    CHECK(filter.winners()[*b] < cloud.size());  // an obstacle point, not a wall
    CHECK(std::abs(double(scan.ranges[*b]) - expected[*b]) <= 0.03);
    CHECK(double(scan.ranges[*b]) >= riser - 0.03);
    CHECK(double(scan.ranges[*b]) <= riser + 0.25);  // the riser runs at an angle to the view
    ++checked;
  }
  CHECK(checked == 25);
}
