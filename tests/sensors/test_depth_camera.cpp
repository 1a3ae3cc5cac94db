#include "travkit/sensors/depth_camera.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

namespace {
using namespace travkit::sensors;
using travkit::deg_to_rad;
using Catch::Contains;

std::string read_xml() {
  std::ifstream file(TRAVKIT_TEST_DATA_DIR "/kinect_grabber_intrinsics.xml");
  REQUIRE(file.good());
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// A depth image of the plane z = 2 m in the pixel type under test.
template <class Depth>
std::vector<Depth> flat_image_at_2m(std::size_t n) {
  if constexpr (std::is_same_v<Depth, float>) return std::vector<Depth>(n, 2.f);
  else return std::vector<Depth>(n, Depth(2000));  // mm
}
}  // namespace

TEST_CASE("depth camera presets have the documented fields of view", "[sensors][depth_camera]") {
  const PinholeIntrinsics astra = astra_preset();
  REQUIRE_NOTHROW(astra.validate());
  CHECK(astra.fx == Approx(320.0 / std::tan(deg_to_rad(30.0))));
  CHECK(astra.fy == Approx(240.0 / std::tan(deg_to_rad(24.75))));
  CHECK(horizontal_fov_rad(astra) == Approx(deg_to_rad(60.f)).margin(1e-5));
  CHECK(vertical_fov_rad(astra) == Approx(deg_to_rad(49.5f)).margin(1e-5));
  CHECK(astra.range_min_m == 0.6f);
  CHECK(astra.range_max_m == 8.f);

  const PinholeIntrinsics kinect = kinect_preset();
  REQUIRE_NOTHROW(kinect.validate());
  // Its principal point is half a pixel right of centre: the two halves differ.
  const double expected = std::atan(320.5 / 525.0) + std::atan(319.5 / 525.0);
  CHECK(horizontal_fov_rad(kinect) == Approx(expected).epsilon(1e-6));
  CHECK(vertical_fov_rad(kinect) == Approx(std::atan(240.5 / 525.0) + std::atan(239.5 / 525.0)).epsilon(1e-6));
}

TEST_CASE("OpenNI XML: the <depth> block gives the Kinect intrinsics", "[sensors][depth_camera]") {
  const PinholeIntrinsics k = from_openni_xml(read_xml());
  const PinholeIntrinsics preset = kinect_preset();
  CHECK(k.fx == 525.f);
  CHECK(k.fy == 525.f);
  CHECK(k.cx == 320.f);
  CHECK(k.cy == 240.f);
  CHECK(k.depth_scale == 0.001f);
  CHECK(k.width == 640);
  CHECK(k.height == 480);
  CHECK(k.range_max_m == preset.range_max_m);
  CHECK(from_openni_xml(read_xml(), 1280, 960).width == 1280);

  const std::string xml = read_xml();
  const auto depth_only = [&](const std::string& from, const std::string& to) {
    std::string text = xml.substr(xml.find("<depth>"));
    return text.replace(text.find(from), from.size(), to);
  };
  REQUIRE_THROWS_WITH(from_openni_xml(xml.substr(0, xml.find("<depth>"))), Contains("no <depth> ... </depth> block"));
  REQUIRE_THROWS_WITH(from_openni_xml(depth_only("focal_length_y>525</focal_length_y", "fly>1</fly")),
                      Contains("<depth> has no <focal_length_y> element"));
  REQUIRE_THROWS_WITH(from_openni_xml(depth_only(">0.001<", ">milli<")),
                      Contains("<z_multiplication_factor> = 'milli' is not a finite number"));
  REQUIRE_THROWS_WITH(from_openni_xml(depth_only(">525<", ">-525<")), Contains("fx = -525 must be finite and > 0"));
  REQUIRE_THROWS_WITH(from_openni_xml(xml, 320, 240), Contains("cx = 320 must be in [-0.5, width - 0.5 = 319.5]"));
}

TEST_CASE("PinholeIntrinsics::validate names the field and its range", "[sensors][depth_camera]") {
  const auto with = [](auto change) {
    PinholeIntrinsics k = astra_preset();
    change(k);
    return k;
  };
  REQUIRE_THROWS_WITH(with([](auto& k) { k.fx = 0.f; }).validate(), Contains("fx = 0 must be finite and > 0"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.fy = -1.f; }).validate(), Contains("fy = -1 must be finite and > 0"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.width = 0; }).validate(), Contains("width = 0 must be >= 1"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.height = 0; }).validate(), Contains("height = 0 must be >= 1"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.cx = -2.f; }).validate(),
                      Contains("cx = -2 must be in [-0.5, width - 0.5 = 639.5]"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.cy = 480.f; }).validate(),
                      Contains("cy = 480 must be in [-0.5, height - 0.5 = 479.5]"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.depth_scale = 0.f; }).validate(),
                      Contains("depth_scale = 0 must be finite and > 0"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.range_min_m = 9.f; }).validate(),
                      Contains("range_min_m = 9 must be in [0, range_max_m = 8)"));
  REQUIRE_THROWS_WITH(with([](auto& k) { k.range_max_m = std::numeric_limits<float>::infinity(); }).validate(),
                      Contains("range_max_m finite"));
  REQUIRE_THROWS_WITH(DepthRays(with([](auto& k) { k.fx = 0.f; })), Contains("fx = 0"));
}

TEST_CASE("optical and body frames are related by a fixed rotation", "[sensors][depth_camera]") {
  const Eigen::Matrix3f R = R_body_optical();
  CHECK((R * R.transpose() - Eigen::Matrix3f::Identity()).norm() < 1e-7f);
  CHECK(R.determinant() == Approx(1.f));
  CHECK((R * Eigen::Vector3f::UnitZ() - Eigen::Vector3f::UnitX()).norm() == 0.f);   // forward
  CHECK((R * Eigen::Vector3f::UnitX() + Eigen::Vector3f::UnitY()).norm() == 0.f);   // right = -left
  CHECK((R * Eigen::Vector3f::UnitY() + Eigen::Vector3f::UnitZ()).norm() == 0.f);   // down = -up
  CHECK((T_body_optical().linear().cast<float>() - R).norm() == 0.f);
  CHECK(T_body_optical().translation().norm() == 0.0);
}

TEMPLATE_TEST_CASE("back-projecting a plane at 2 m matches the closed form", "[sensors][depth_camera]",
                   std::uint16_t, float) {
  const PinholeIntrinsics k = astra_preset();
  const DepthRays rays(k);
  REQUIRE(rays.size() == 640u * 480u);
  const std::vector<TestType> depth = flat_image_at_2m<TestType>(rays.size());
  std::vector<Eigen::Vector3f> cloud;
  back_project(rays, depth.data(), 640, 480, cloud);
  REQUIRE(cloud.size() == 640u * 480u);
  for (std::size_t v = 0; v < 480; v += 7) {
    for (std::size_t u = 0; u < 640; u += 5) {
      const Eigen::Vector3f& p = cloud[v * 640 + u];
      const double x = 2.0 * (double(u) - double(k.cx)) / double(k.fx);
      const double y = 2.0 * (double(v) - double(k.cy)) / double(k.fy);
      REQUIRE(double(p.x()) == Approx(x).margin(1e-6));
      REQUIRE(double(p.y()) == Approx(y).margin(1e-6));
      REQUIRE(p.z() == Approx(2.f));
    }
  }
  // The image corners lie on the rays of the field of view.
  const Eigen::Vector3f& corner = cloud.back();
  CHECK(std::atan2(corner.x() + 2.f * 0.5f / k.fx, corner.z()) == Approx(horizontal_fov_rad(k) / 2).margin(1e-5));

  // Reusing the output keeps its storage.
  const Eigen::Vector3f* storage = cloud.data();
  back_project(rays, depth.data(), 640, 480, cloud);
  CHECK(cloud.data() == storage);
}

TEST_CASE("back-projecting a tilted plane puts every point on it", "[sensors][depth_camera]") {
  const PinholeIntrinsics k = kinect_preset();
  const DepthRays rays(k);
  // The plane n . p = d seen by pixel ray (x, y, 1) at depth z = d / (n . ray).
  const Eigen::Vector3f n = Eigen::Vector3f(0.2f, -0.5f, 1.f).normalized();
  const float d = 2.f;
  std::vector<float> depth(rays.size());
  for (std::size_t i = 0; i < depth.size(); ++i)
    depth[i] = d / n.dot(Eigen::Vector3f(rays.ray_x()[i], rays.ray_y()[i], 1.f));
  std::vector<Eigen::Vector3f> cloud;
  back_project(rays, depth.data(), 640, 480, cloud);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud[i].allFinite()) continue;
    ++valid;
    REQUIRE(n.dot(cloud[i]) == Approx(d).epsilon(1e-5));
  }
  CHECK(valid > cloud.size() / 2);
}

TEST_CASE("invalid depths become NaN points and the cloud stays organized", "[sensors][depth_camera]") {
  const DepthRays rays(kinect_preset());  // 0.5-5 m
  std::vector<std::uint16_t> mm(rays.size(), 1500);
  mm[0] = 0;        // no return
  mm[1] = 300;      // below range_min
  mm[2] = 6000;     // above range_max
  mm[3] = 500;      // exactly range_min: kept
  std::vector<float> metres(rays.size());
  for (std::size_t i = 0; i < mm.size(); ++i) metres[i] = float(mm[i]) * 0.001f;
  metres[4] = std::numeric_limits<float>::quiet_NaN();
  metres[5] = std::numeric_limits<float>::infinity();

  std::vector<Eigen::Vector3f> from_mm, from_metres;
  back_project(rays, mm.data(), 640, 480, from_mm);
  back_project(rays, metres.data(), 640, 480, from_metres);
  REQUIRE(from_mm.size() == 640u * 480u);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(from_mm[i].array().isNaN().all());
    CHECK(from_metres[i].array().isNaN().all());
  }
  CHECK(from_mm[3].z() == Approx(0.5f));
  CHECK(from_metres[4].array().isNaN().all());
  CHECK(from_metres[5].array().isNaN().all());
  // uint16 millimetres and float metres agree everywhere else.
  for (std::size_t i = 6; i < mm.size(); i += 97) REQUIRE((from_mm[i] - from_metres[i]).norm() < 1e-6f);
}

TEST_CASE("back_project rejects images that do not match the rays", "[sensors][depth_camera]") {
  const DepthRays rays(astra_preset());
  std::vector<std::uint16_t> depth(320 * 240, 1000);
  std::vector<Eigen::Vector3f> cloud;
  REQUIRE_THROWS_WITH(back_project(rays, depth.data(), 320, 240, cloud),
                      Contains("depth image is 320 x 240 but the rays are 640 x 480"));
  REQUIRE_THROWS_WITH(back_project(rays, depth.data(), 640, 240, cloud), Contains("640 x 240"));
  const std::uint16_t* null = nullptr;
  REQUIRE_THROWS_WITH(back_project(rays, null, 640, 480, cloud), Contains("depth is null"));
}
