#include "travkit/core/point_traits.hpp"

#include <array>
#include <cstdint>

#include <catch2/catch.hpp>

namespace {

struct UserPoint {
  float x, y, z;
};

struct UserPointDouble {
  double x, y, z;
  int label;
};

// Laid out like pcl::PointXYZI: x, y, z in a union with a padded array. PCL
// relies on anonymous structs, a compiler extension, so this test does too.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
struct PclLikePoint {
  union {
    float data[4];
    struct {
      float x;
      float y;
      float z;
    };
  };
  float intensity;
};
#pragma GCC diagnostic pop

// Like velodyne_pointcloud::PointXYZIR.
struct VelodynePoint {
  float x, y, z, pad, intensity;
  std::uint16_t ring;
};

struct CustomLayout {
  float pos[3];
};

template <class P>
P make_point(float x, float y, float z);

template <>
UserPoint make_point<UserPoint>(float x, float y, float z) { return {x, y, z}; }
template <>
UserPointDouble make_point<UserPointDouble>(float x, float y, float z) { return {double(x), double(y), double(z), 7}; }
template <>
PclLikePoint make_point<PclLikePoint>(float x, float y, float z) {
  PclLikePoint p{};
  p.x = x;
  p.y = y;
  p.z = z;
  p.intensity = 3.0f;
  return p;
}
template <>
VelodynePoint make_point<VelodynePoint>(float x, float y, float z) { return {x, y, z, 0.0f, 9.0f, 4}; }
template <>
Eigen::Vector3f make_point<Eigen::Vector3f>(float x, float y, float z) { return {x, y, z}; }
template <>
Eigen::Vector3d make_point<Eigen::Vector3d>(float x, float y, float z) { return {double(x), double(y), double(z)}; }
template <>
Eigen::Vector4f make_point<Eigen::Vector4f>(float x, float y, float z) { return {x, y, z, 1.0f}; }
template <>
std::array<float, 3> make_point<std::array<float, 3>>(float x, float y, float z) { return {x, y, z}; }
template <>
std::array<double, 3> make_point<std::array<double, 3>>(float x, float y, float z) {
  return {double(x), double(y), double(z)};
}

}  // namespace

template <>
struct travkit::point_traits<CustomLayout> {
  static float x(const CustomLayout& p) noexcept { return p.pos[0]; }
  static float y(const CustomLayout& p) noexcept { return p.pos[1]; }
  static float z(const CustomLayout& p) noexcept { return p.pos[2]; }
};

TEMPLATE_TEST_CASE("point_traits reads x, y, z of every supported point type", "[core][traits]", UserPoint,
                   UserPointDouble, PclLikePoint, VelodynePoint, Eigen::Vector3f, Eigen::Vector3d,
                   Eigen::Vector4f, (std::array<float, 3>), (std::array<double, 3>)) {
  STATIC_REQUIRE(travkit::is_point_v<TestType>);
  const TestType p = make_point<TestType>(1.5f, -2.25f, 0.125f);
  CHECK(travkit::point_x(p) == 1.5f);
  CHECK(travkit::point_y(p) == -2.25f);
  CHECK(travkit::point_z(p) == 0.125f);
  CHECK(travkit::point_position(p) == Eigen::Vector3f(1.5f, -2.25f, 0.125f));
}

TEST_CASE("a user specialisation of point_traits is picked up", "[core][traits]") {
  STATIC_REQUIRE(travkit::is_point_v<CustomLayout>);
  const CustomLayout p{{4.0f, 5.0f, 6.0f}};
  CHECK(travkit::point_position(p) == Eigen::Vector3f(4.0f, 5.0f, 6.0f));
}

TEST_CASE("types without coordinates are not points", "[core][traits]") {
  STATIC_REQUIRE_FALSE(travkit::is_point_v<int>);
  STATIC_REQUIRE_FALSE(travkit::is_point_v<Eigen::Vector2f>);
  STATIC_REQUIRE_FALSE(travkit::is_point_v<std::array<float, 2>>);
  struct OnlyXY {
    float x, y;
  };
  STATIC_REQUIRE_FALSE(travkit::is_point_v<OnlyXY>);
}
