#include "travkit/sim/depth_camera_sim.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/pose.hpp"

using travkit::sim::Box;
using travkit::sim::DepthCameraSimulator;
using travkit::sim::RangeNoise;
using travkit::sim::Scene;
using travkit::sensors::kinect_preset;
using Catch::Contains;

namespace {

/// A Kinect 1 m above the floor, level, looking along world +x.
const travkit::Pose3d kBody = travkit::make_pose<double>(0.0, 0.0, 1.0);
const travkit::Pose3d kOptical = travkit::sim::world_optical_from_body(kBody);

/// A wall facing the camera, its front face at x = distance, over y <= y_max.
Scene wall_at(double distance, double y_max = 50.0) {
  Scene s;
  s.add_box(Box::axis_aligned({distance, -50.0, -50.0}, {distance + 0.1, y_max, 50.0}));
  return s;
}

DepthCameraSimulator exact_kinect() { return DepthCameraSimulator(kinect_preset(), RangeNoise::none(), 1); }

}  // namespace

TEST_CASE("depth camera: a wall at 2 m reads 2 m in every pixel", "[sim][depth_camera]") {
  DepthCameraSimulator camera = exact_kinect();
  std::vector<float> depth;
  camera.render(wall_at(2.0), kOptical, depth);
  REQUIRE(depth.size() == 640 * 480);
  for (float z : depth) REQUIRE(double(z) == Approx(2.0).margin(1e-6));
  // The body-pose overload goes through the same T_body_optical.
  std::vector<float> from_body;
  camera.render_from_body(wall_at(2.0), kBody, from_body);
  CHECK(from_body == depth);
}

TEST_CASE("depth camera: NaN where the view passes the wall's edge", "[sim][depth_camera]") {
  DepthCameraSimulator camera = exact_kinect();
  std::vector<float> depth;
  // The wall ends at world y = 0, straight ahead: optical x >= 0 is u >= cx = 320.
  camera.render(wall_at(2.0, 0.0), kOptical, depth);
  for (std::size_t v = 0; v < 480; ++v) {
    for (std::size_t u = 0; u < 640; ++u) {
      const float z = depth[v * 640 + u];
      if (u >= 320) REQUIRE(double(z) == Approx(2.0).margin(1e-6));
      else REQUIRE(std::isnan(z));
    }
  }
}

TEST_CASE("depth camera: depths outside range_min..range_max are NaN", "[sim][depth_camera]") {
  DepthCameraSimulator camera = exact_kinect();
  std::vector<float> depth;
  for (double distance : {6.0, 0.3}) {
    camera.render(wall_at(distance), kOptical, depth);
    for (float z : depth) REQUIRE(std::isnan(z));
  }
}

TEST_CASE("depth camera: the floor seen level from 1 m has z = fy / (v - cy)", "[sim][depth_camera]") {
  Scene floor;
  floor.add_plane({0.0, {}});
  DepthCameraSimulator camera = exact_kinect();
  std::vector<float> depth;
  camera.render(floor, kOptical, depth);
  for (std::size_t v = 0; v < 480; ++v) {
    const float z = depth[v * 640 + 17];
    if (v <= 344) CHECK(std::isnan(z));  // above the horizon, or beyond 5 m
    if (v >= 346) CHECK(double(z) == Approx(525.0 / (double(v) - 240.0)).epsilon(1e-6));
  }
}

TEST_CASE("depth camera cloud: organized, NaN kept, points on the surfaces hit", "[sim][depth_camera]") {
  Scene scene = wall_at(3.0, 0.5);
  scene.add_plane({0.0, {}});
  DepthCameraSimulator camera = exact_kinect();
  std::vector<Eigen::Vector3f> cloud;
  camera.cloud(scene, kOptical, cloud);
  REQUIRE(cloud.size() == 307200);
  std::vector<float> depth;
  camera.render(scene, kOptical, depth);
  std::size_t nan_points = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud[i];
    REQUIRE(std::isnan(p.z()) == std::isnan(depth[i]));
    if (std::isnan(p.z())) {
      ++nan_points;
      continue;
    }
    // On the pixel's ray, and on the floor or on the wall.
    CHECK(525.0 * double(p.x()) / double(p.z()) + 320.0 == Approx(double(i % 640)).margin(1e-3));
    CHECK(525.0 * double(p.y()) / double(p.z()) + 240.0 == Approx(double(i / 640)).margin(1e-3));
    const Eigen::Vector3d w = kOptical * p.cast<double>();
    CHECK((std::abs(w.z()) < 1e-5 || std::abs(w.x() - 3.0) < 1e-5));
  }
  CHECK(nan_points > 10000);  // the sky to the left of the wall's edge
}

TEST_CASE("depth camera mm image: rounded to the millimetre, 0 for no return", "[sim][depth_camera]") {
  DepthCameraSimulator camera = exact_kinect();
  std::vector<std::uint16_t> mm;
  camera.render_mm(wall_at(2.0004), kOptical, mm);
  REQUIRE(mm.size() == 307200);
  for (std::uint16_t d : mm) REQUIRE(d == 2000);
  camera.render_mm(wall_at(2.0006, 0.0), kOptical, mm);
  CHECK(mm[100 * 640 + 500] == 2001);
  CHECK(mm[100 * 640 + 100] == 0);  // past the edge
  // 65.6 m is 65,600 mm: more than 16 bits hold, so no return.
  travkit::sensors::PinholeIntrinsics far = kinect_preset();
  far.range_max_m = 70.f;
  DepthCameraSimulator(far, RangeNoise::none(), 1).render_mm(wall_at(65.6), kOptical, mm);
  for (std::uint16_t d : mm) REQUIRE(d == 0);
}

TEST_CASE("depth camera noise: sigma(z) = k z^2 and a fixed seed", "[sim][depth_camera]") {
  const auto render = [](std::uint64_t seed) {
    DepthCameraSimulator camera(kinect_preset(), RangeNoise::depth_camera_default(), seed);
    std::vector<float> depth;
    camera.render(wall_at(4.0), kOptical, depth);
    return depth;
  };
  const std::vector<float> a = render(9), b = render(9), c = render(10);
  double sum = 0.0, sum_sq = 0.0;
  for (float z : a) {
    const double e = double(z) - 4.0;
    sum += e;
    sum_sq += e * e;
  }
  const double n = double(a.size());
  CHECK(std::abs(sum / n) < 4.0 * 0.024 / std::sqrt(n));
  CHECK(std::sqrt(sum_sq / n) == Approx(0.0015 * 16.0).epsilon(0.05));
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("depth camera simulator validates its settings", "[sim][depth_camera]") {
  travkit::sensors::PinholeIntrinsics bad = kinect_preset();
  bad.fx = 0.f;
  REQUIRE_THROWS_WITH(DepthCameraSimulator(bad, RangeNoise::none(), 1), Contains("PinholeIntrinsics: fx"));
  RangeNoise noise = RangeNoise::depth_camera_default();
  noise.sigma_quadratic_per_m = -0.001;
  REQUIRE_THROWS_WITH(DepthCameraSimulator(kinect_preset(), noise, 1), Contains("sigma_quadratic_per_m"));
}
