// DepthImageFilter against the cloud path it replaces: back-project the same
// depth image with sensors::back_project and run Filter on the cloud.
//
// Both paths apply the same rules to the same pixels, but not the same float
// operations: the cloud path rotates each back-projected point, the image
// path multiplies the depth by a per-pixel ray component rotated once. The
// results differ by float rounding (~1e-7 relative), which moves a point
// only when it lies within that of a band or bin edge. A moved point can
// change one beam's range, so ranges are compared within 1e-4 m on 99.5 % of
// the beams that either path fills; the counts of FrameStats are compared
// exactly (the simulated frames here have no point that close to an edge).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sim/sim.hpp"

using travkit::LaserScan;
using travkit::make_pose;
using travkit::pff::DepthImageFilter;
using travkit::pff::Filter;
using travkit::pff::FrameStats;
using travkit::pff::PffParams;
using travkit::sensors::PinholeIntrinsics;

namespace {

struct Frame {
  std::vector<std::uint16_t> mm;  // what the driver delivers
  std::vector<float> metres;      // the same image as float metres
};

/// Renders a millimetre depth image with the camera's usual noise from a
/// body pose (x forward, y left, z up) at (x, y, height) looking along yaw
/// and pitched down by pitch_down_deg.
Frame render(const travkit::sim::Scene& scene, const PinholeIntrinsics& k, double x, double y, double height,
             double yaw_deg, double pitch_down_deg, double roll_deg, std::uint64_t seed) {
  travkit::sim::DepthCameraSimulator camera(k, travkit::sim::RangeNoise::depth_camera_default(), seed);
  const travkit::Pose3d T_world_body = make_pose<double>(x, y, height, travkit::deg_to_rad(roll_deg),
                                                         travkit::deg_to_rad(pitch_down_deg),
                                                         travkit::deg_to_rad(yaw_deg));
  Frame f;
  camera.render_mm(scene, travkit::sim::world_optical_from_body(T_world_body), f.mm);
  f.metres.resize(f.mm.size());
  for (std::size_t i = 0; i < f.mm.size(); ++i) f.metres[i] = static_cast<float>(f.mm[i]) * k.depth_scale;
  return f;
}

/// PFF parameters for a camera body at `height` with the given tilt (base
/// frame = the camera's footprint, x along its heading): the optical-frame
/// pose DepthImageFilter expects.
PffParams camera_params(float height, float pitch_down_deg, float roll_deg = 0.0f) {
  PffParams p;
  p.T_base_sensor = make_pose<double>(0.0, 0.0, double(height), travkit::deg_to_rad(double(roll_deg)),
                                      travkit::deg_to_rad(double(pitch_down_deg)), 0.0) *
                    travkit::sensors::T_body_optical();
  p.fov_deg = 90.0f;
  p.resolution_deg = 0.4f;
  p.robot_height_m = 0.40f;
  return p;
}

void check_same_stats(const FrameStats& a, const FrameStats& b) {
  CHECK(a.input_points == b.input_points);
  CHECK(a.dropped_invalid == b.dropped_invalid);
  CHECK(a.dropped_range == b.dropped_range);
  CHECK(a.dropped_height == b.dropped_height);
  CHECK(a.dropped_fov == b.dropped_fov);
  CHECK(a.floor_points == b.floor_points);
  CHECK(a.obstacle_points == b.obstacle_points);
  CHECK(a.hole_points == b.hole_points);
  CHECK(a.hole_bins == b.hole_bins);
  CHECK(a.wall_bins == b.wall_bins);
  CHECK(a.filled_bins == b.filled_bins);
}

/// Fraction of the beams filled by either scan whose ranges agree within
/// `tolerance` (both empty counts as agreement but is not counted).
struct Agreement {
  std::size_t either = 0, agree = 0;
  [[nodiscard]] double fraction() const { return either == 0 ? 1.0 : double(agree) / double(either); }
};
Agreement agreement(const LaserScan& a, const LaserScan& b, float tolerance) {
  REQUIRE(a.ranges.size() == b.ranges.size());
  Agreement result;
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    const float ra = a.ranges[i], rb = b.ranges[i];
    if (!std::isfinite(ra) && !std::isfinite(rb)) continue;
    ++result.either;
    if (std::isfinite(ra) && std::isfinite(rb) && std::abs(ra - rb) <= tolerance) ++result.agree;
  }
  return result;
}

bool identical(const LaserScan& a, const LaserScan& b) {
  if (a.ranges.size() != b.ranges.size()) return false;
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    const float ra = a.ranges[i], rb = b.ranges[i];
    if (!(ra == rb || (std::isnan(ra) && std::isnan(rb)))) return false;
  }
  return a.angle_min == b.angle_min && a.angle_increment == b.angle_increment && a.stamp == b.stamp;
}

struct Case {
  std::string name;
  bool stairs;
  bool astra;
  float pitch_down_deg;
};

}  // namespace

TEST_CASE("DepthImageFilter equals Filter on the back-projected cloud", "[pff][depth_image]") {
  const travkit::sim::SceneWithInfo stairs = travkit::sim::stairs_scene();
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const Case cases[] = {
      {"astra, stairs, pitched 25 deg", true, true, 25.0f},   {"kinect, stairs, level", true, false, 0.0f},
      {"kinect, stairs, pitched 25 deg", true, false, 25.0f}, {"astra, office, level", false, true, 0.0f},
      {"astra, office, pitched 20 deg", false, true, 20.0f},  {"kinect, office, pitched 20 deg", false, false, 20.0f},
  };
  std::uint64_t seed = 11;
  for (const Case& c : cases) {
    INFO(c.name);
    const PinholeIntrinsics k = c.astra ? travkit::sensors::astra_preset() : travkit::sensors::kinect_preset();
    // Stairs: 1.4 m before the stairwell's edge (x = 3.0), looking into it.
    // Office: at the robot's start, looking at the desks along the east wall.
    const float height = c.stairs ? 0.5f : 0.6f;
    const Frame f = c.stairs ? render(stairs.scene, k, 1.6, 0.85, double(height), 0.0, double(c.pitch_down_deg), 0.0, seed++)
                             : render(office.scene, k, 6.0, 3.2, double(height), 0.0, double(c.pitch_down_deg), 0.0, seed++);
    const PffParams params = camera_params(height, c.pitch_down_deg);

    const travkit::sensors::DepthRays rays(k);
    std::vector<Eigen::Vector3f> cloud;
    travkit::sensors::back_project(rays, f.mm.data(), k.width, k.height, cloud);
    Filter cloud_filter(params);
    const LaserScan& from_cloud = cloud_filter.process(cloud, 1.5);
    DepthImageFilter image_filter(params, k);
    const LaserScan& from_image = image_filter.process(f.mm.data(), k.width, k.height, 1.5);

    check_same_stats(cloud_filter.stats(), image_filter.stats());
    const Agreement a = agreement(from_cloud, from_image, 1e-4f);
    INFO(from_image.ranges.size() << " beams, filled: cloud " << cloud_filter.stats().filled_bins << ", image "
                   << image_filter.stats().filled_bins << "; agree " << a.agree << " of " << a.either);
    CHECK(a.either > 100);
    CHECK(a.fraction() >= 0.995);
    CHECK(from_image.stamp == 1.5);
    CHECK(from_image.angle_min == from_cloud.angle_min);
    CHECK(from_image.angle_increment == from_cloud.angle_increment);
    CHECK(from_image.range_min == from_cloud.range_min);
    CHECK(from_image.range_max == from_cloud.range_max);
    // The winner of a beam is a pixel index in both paths (the cloud is
    // organized, one point per pixel), or the same marker.
    std::size_t same_winner = 0;
    for (std::size_t b = 0; b < from_image.ranges.size(); ++b)
      same_winner += cloud_filter.winners()[b] == image_filter.winners()[b] ? 1u : 0u;
    CHECK(double(same_winner) >= 0.99 * double(from_image.ranges.size()));
    CHECK(image_filter.T_base_scan().isApprox(cloud_filter.T_base_scan()));
    if (c.stairs && c.pitch_down_deg > 0.0f) {
      // The stair case really exercises the hole stage.
      CHECK(image_filter.stats().wall_bins > 10);
      CHECK(image_filter.stats().hole_points > 1000);
    }
    // A pitched camera sees floor; a level one sees only its lower half.
    CHECK(image_filter.stats().floor_points > 1000);
    CHECK(image_filter.stats().obstacle_points > 1000);
  }
}

TEST_CASE("DepthImageFilter: uint16 millimetres and float metres give the same scan", "[pff][depth_image]") {
  const travkit::sim::SceneWithInfo stairs = travkit::sim::stairs_scene();
  const PinholeIntrinsics k = travkit::sensors::astra_preset();
  const Frame f = render(stairs.scene, k, 1.6, 0.85, 0.5, 5.0, 25.0, 0.0, 21);
  const PffParams params = camera_params(0.5f, 25.0f);
  DepthImageFilter from_mm(params, k), from_m(params, k);
  const LaserScan& a = from_mm.process(f.mm.data(), k.width, k.height, 2.0);
  const LaserScan& b = from_m.process(f.metres.data(), k.width, k.height, 2.0);
  // metres[i] = float(mm[i]) * depth_scale is exactly what the uint16 path
  // computes per pixel, so the two agree to the bit.
  CHECK(identical(a, b));
  check_same_stats(from_mm.stats(), from_m.stats());
  CHECK(from_mm.winners() == from_m.winners());
  // The gravity overload is a template over the pixel type: the same holds.
  const Eigen::Vector3f gravity =
      (make_pose<float>(0, 0, 0, 0, travkit::deg_to_rad(25.0f), 0).linear() * travkit::sensors::R_body_optical())
          .transpose() *
      Eigen::Vector3f(0, 0, 9.81f);
  const LaserScan a_levelled = from_mm.process(f.mm.data(), k.width, k.height, 3.0, gravity);
  const LaserScan& b_levelled = from_m.process(f.metres.data(), k.width, k.height, 3.0, gravity);
  CHECK(identical(a_levelled, b_levelled));
  check_same_stats(from_mm.stats(), from_m.stats());
}

TEST_CASE("DepthImageFilter rejects images that do not match the intrinsics", "[pff][depth_image][errors]") {
  const PinholeIntrinsics k = travkit::sensors::kinect_preset();
  DepthImageFilter filter(camera_params(0.5f, 10.0f), k);
  std::vector<std::uint16_t> mm(std::size_t(k.width) * k.height, 1000);
  std::vector<float> metres(mm.size(), 1.0f);
  const Eigen::Vector3f up(0.0f, -1.0f, 0.0f);
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_AS(filter.process(mm.data(), 641, 480), travkit::Error);
  REQUIRE_THROWS_WITH(filter.process(mm.data(), 641, 480),
                      Contains("641 x 480") && Contains("intrinsics are 640 x 480"));
  REQUIRE_THROWS_WITH(filter.process(metres.data(), 640, 479), Contains("640 x 479"));
  REQUIRE_THROWS_WITH(filter.process(mm.data(), 480, 640, 0.0, up), Contains("480 x 640"));
  REQUIRE_THROWS_WITH(filter.process(static_cast<const std::uint16_t*>(nullptr), 640, 480), Contains("null"));
  REQUIRE_THROWS_WITH(filter.process(static_cast<const float*>(nullptr), 640, 480), Contains("null"));
  REQUIRE_THROWS_AS(filter.process(static_cast<const float*>(nullptr), 640, 480, 0.0, up), travkit::Error);
  // A bad gravity vector is refused before any pixel is read.
  REQUIRE_THROWS_AS(filter.process(mm.data(), 640, 480, 0.0, Eigen::Vector3f::Zero()), travkit::Error);
  // After the errors the filter still works.
  const LaserScan& scan = filter.process(mm.data(), 640, 480);
  CHECK(filter.stats().input_points == mm.size());
  CHECK(scan.ranges.size() == 226);
}

TEST_CASE("DepthImageFilter: rays that overflow from a tiny focal length are dropped, not binned",
          "[pff][depth_image][fuzz]") {
  // Found by fuzz_depth_image: fx = 4.6e-41 passes validate() (finite, > 0),
  // so the ray of a pixel off the principal point is -inf, the rotated ray
  // (-inf, NaN, 1) and its bin was computed from a NaN angle (undefined
  // behaviour). The pixel now has no bin and no horizontal distance.
  PinholeIntrinsics k;
  k.width = 1;
  k.height = 1;
  k.fx = 4.591775e-41f;
  k.fy = 1.0f;
  k.cx = 0.5f;
  k.cy = 0.0f;
  k.range_min_m = 0.0f;
  k.range_max_m = 10.0f;
  DepthImageFilter filter(PffParams{}, k);
  const std::uint16_t mm = 1000;
  const LaserScan& scan = filter.process(&mm, 1, 1);
  const FrameStats& s = filter.stats();
  CHECK(s.input_points == 1);
  CHECK(s.dropped_range + s.dropped_fov == 1);
  CHECK(s.filled_bins == 0);
  CHECK(std::none_of(scan.ranges.begin(), scan.ranges.end(), [](float r) { return std::isfinite(r); }));
}

TEST_CASE("DepthImageFilter counts zero, NaN and out-of-range depths as invalid", "[pff][depth_image]") {
  // A tiny camera, so every pixel can be accounted for: 8 x 6 pixels looking
  // ahead, level, 0.5 m up. The valid pixels read 2 m.
  PinholeIntrinsics k;
  k.width = 8;
  k.height = 6;
  k.fx = k.fy = 8.0f;
  k.cx = 3.5f;
  k.cy = 2.5f;
  k.range_min_m = 0.5f;
  k.range_max_m = 5.0f;
  std::vector<std::uint16_t> mm(48, 2000);
  std::vector<float> metres(48, 2.0f);
  const std::size_t zero[] = {0, 7, 20, 47};
  for (std::size_t i : zero) {
    mm[i] = 0;
    metres[i] = 0.0f;
  }
  mm[3] = 400;  // below range_min_m
  metres[3] = 0.4f;
  mm[4] = 65535;  // beyond range_max_m
  metres[4] = 65.535f;
  metres[5] = std::numeric_limits<float>::quiet_NaN();
  metres[6] = -1.0f;
  metres[8] = std::numeric_limits<float>::infinity();
  const std::uint64_t invalid_mm = 4 + 2, invalid_m = 4 + 2 + 3;

  const auto check = [&](const PinholeIntrinsics& intrinsics) {
    DepthImageFilter filter(camera_params(0.5f, 0.0f), intrinsics);
    filter.process(mm.data(), k.width, k.height);
    CHECK(filter.stats().input_points == 48);
    CHECK(filter.stats().dropped_invalid == invalid_mm);
    filter.process(metres.data(), k.width, k.height);
    CHECK(filter.stats().dropped_invalid == invalid_m);
    // The cloud path: back_project turns the same pixels into NaN points.
    const travkit::sensors::DepthRays rays(intrinsics);
    std::vector<Eigen::Vector3f> cloud;
    travkit::sensors::back_project(rays, metres.data(), k.width, k.height, cloud);
    Filter cloud_filter(camera_params(0.5f, 0.0f));
    cloud_filter.process(cloud);
    CHECK(cloud_filter.stats().dropped_invalid == invalid_m);
    check_same_stats(cloud_filter.stats(), filter.stats());
  };
  SECTION("with the preset's 0.5 m minimum depth") { check(k); }
  SECTION("with a minimum depth of 0: a zero pixel is still no return") {
    // PinholeIntrinsics allows range_min_m = 0; the class documents "depth
    // pixels that are 0, NaN, or outside [range_min_m, range_max_m] are
    // invalid", and back_project drops z = 0 too.
    PinholeIntrinsics open = k;
    open.range_min_m = 0.0f;
    mm[3] = 2000;  // 0.4 m would now be valid: make it an ordinary pixel
    metres[3] = 2.0f;
    DepthImageFilter filter(camera_params(0.5f, 0.0f), open);
    filter.process(mm.data(), k.width, k.height);
    CHECK(filter.stats().dropped_invalid == invalid_mm - 1);
    filter.process(metres.data(), k.width, k.height);
    CHECK(filter.stats().dropped_invalid == invalid_m - 1);
    const travkit::sensors::DepthRays rays(open);
    std::vector<Eigen::Vector3f> cloud;
    travkit::sensors::back_project(rays, metres.data(), k.width, k.height, cloud);
    Filter cloud_filter(camera_params(0.5f, 0.0f));
    cloud_filter.process(cloud);
    CHECK(cloud_filter.stats().dropped_invalid == invalid_m - 1);
    check_same_stats(cloud_filter.stats(), filter.stats());
  }
}

TEST_CASE("DepthImageFilter's gravity overload levels like Filter's", "[pff][depth_image][tilt]") {
  // The camera is mounted pitched down 20 deg and rolled 8 deg, but the
  // parameters only know its nominal level mount; the accelerometer reading
  // (exact, in the optical frame) supplies the tilt.
  const travkit::sim::SceneWithInfo stairs = travkit::sim::stairs_scene();
  const PinholeIntrinsics k = travkit::sensors::kinect_preset();
  const Frame f = render(stairs.scene, k, 1.6, 0.85, 0.5, 0.0, 20.0, 8.0, 31);
  const Eigen::Matrix3f R_level_optical =
      make_pose<float>(0, 0, 0, travkit::deg_to_rad(8.0f), travkit::deg_to_rad(20.0f), 0).linear() *
      travkit::sensors::R_body_optical();
  const Eigen::Vector3f gravity = R_level_optical.transpose() * Eigen::Vector3f(0, 0, 9.81f);
  const PffParams nominal = camera_params(0.5f, 0.0f);
  const PffParams true_pose = camera_params(0.5f, 20.0f, 8.0f);

  const travkit::sensors::DepthRays rays(k);
  std::vector<Eigen::Vector3f> cloud;
  travkit::sensors::back_project(rays, f.mm.data(), k.width, k.height, cloud);
  Filter cloud_filter(nominal);
  const LaserScan& cloud_levelled = cloud_filter.process(cloud, 0.0, gravity);
  DepthImageFilter image_filter(nominal, k);
  const LaserScan& image_levelled = image_filter.process(f.mm.data(), k.width, k.height, 0.0, gravity);
  check_same_stats(cloud_filter.stats(), image_filter.stats());
  const Agreement same_path = agreement(cloud_levelled, image_levelled, 1e-4f);
  INFO("levelled: agree " << same_path.agree << " of " << same_path.either);
  CHECK(same_path.either > 100);
  CHECK(same_path.fraction() >= 0.995);

  // Levelling keeps the camera's heading: "roll and pitch from the IMU, yaw
  // from T_base_sensor" (Filter::process), and a camera's yaw is where its
  // optical axis points. So the levelled optical axis must still point along
  // the base's +x, as the mount says, and down by the 20 deg of the reading.
  const Eigen::Vector3f optical_axis = cloud_filter.transform().rotation() * Eigen::Vector3f::UnitZ();
  const double heading_deg = travkit::rad_to_deg(std::atan2(double(optical_axis.y()), double(optical_axis.x())));
  const double depression_deg = travkit::rad_to_deg(std::asin(-double(optical_axis.z())));
  INFO("levelled optical axis: heading " << heading_deg << " deg, " << depression_deg << " deg down");
  CHECK(std::abs(heading_deg) < 0.01);
  CHECK(depression_deg == Approx(20.0).margin(0.01));
  const Eigen::Vector3f up = cloud_filter.transform().rotation() * gravity.normalized();
  CHECK(up.z() == Approx(1.0f).margin(1e-6f));

  // Levelling recovers the true mount: the same scan as a filter told the
  // true pose (the rotations differ by float rounding only).
  DepthImageFilter told(true_pose, k);
  const LaserScan& reference = told.process(f.mm.data(), k.width, k.height);
  const Agreement recovered = agreement(reference, image_levelled, 1e-4f);
  INFO("against the true pose: agree " << recovered.agree << " of " << recovered.either);
  CHECK(recovered.fraction() >= 0.995);
  CHECK(told.stats().wall_bins == image_filter.stats().wall_bins);
  CHECK(told.stats().obstacle_points == image_filter.stats().obstacle_points);

  // Without the reading, the nominal pose misreads the tilted floor.
  DepthImageFilter blind(nominal, k);
  blind.process(f.mm.data(), k.width, k.height);
  CHECK(blind.stats().floor_points < image_filter.stats().floor_points / 2);
}

TEST_CASE("DepthImageFilter: repeated frames give identical results across table rebuilds", "[pff][depth_image]") {
  const travkit::sim::SceneWithInfo stairs = travkit::sim::stairs_scene();
  const PinholeIntrinsics k = travkit::sensors::astra_preset();
  const Frame f = render(stairs.scene, k, 1.6, 0.85, 0.5, 0.0, 25.0, 0.0, 41);
  const Frame other = render(stairs.scene, k, 1.0, 2.2, 0.5, 0.0, 15.0, 0.0, 42);
  const PffParams params = camera_params(0.5f, 25.0f);
  const auto gravity_for = [](float pitch_deg) {
    return Eigen::Vector3f(
        (make_pose<float>(0, 0, 0, 0, travkit::deg_to_rad(pitch_deg), 0).linear() * travkit::sensors::R_body_optical())
            .transpose() *
        Eigen::Vector3f(0, 0, 9.81f));
  };
  DepthImageFilter filter(params, k);
  // The same frame twice: the second call reuses every table and buffer.
  const LaserScan first = filter.process(f.mm.data(), k.width, k.height, 1.0);
  const FrameStats first_stats = filter.stats();
  const std::vector<std::uint32_t> first_winners = filter.winners();
  CHECK(identical(first, filter.process(f.mm.data(), k.width, k.height, 1.0)));
  check_same_stats(first_stats, filter.stats());
  CHECK(filter.winners() == first_winners);

  // A different frame in between changes nothing for the next one.
  filter.process(other.mm.data(), k.width, k.height, 1.0);
  CHECK(identical(first, filter.process(f.mm.data(), k.width, k.height, 1.0)));

  // Levelled frames rebuild the tables when the rotation changes; switching
  // back and forth must reproduce each result exactly.
  const LaserScan levelled = filter.process(f.mm.data(), k.width, k.height, 1.0, gravity_for(24.0f));
  const FrameStats levelled_stats = filter.stats();
  CHECK_FALSE(identical(first, levelled));  // 1 deg off the mount: a different scan
  CHECK(identical(first, filter.process(f.mm.data(), k.width, k.height, 1.0)));
  CHECK(identical(levelled, filter.process(f.mm.data(), k.width, k.height, 1.0, gravity_for(24.0f))));
  check_same_stats(levelled_stats, filter.stats());
  CHECK(identical(levelled, filter.process(f.mm.data(), k.width, k.height, 1.0, gravity_for(24.0f))));
  // A fresh filter agrees with the reused one.
  DepthImageFilter fresh(params, k);
  CHECK(identical(levelled, fresh.process(f.mm.data(), k.width, k.height, 1.0, gravity_for(24.0f))));
  CHECK(identical(first, fresh.process(f.mm.data(), k.width, k.height, 1.0)));
}
