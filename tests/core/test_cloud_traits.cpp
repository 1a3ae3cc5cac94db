#include "travkit/core/cloud_traits.hpp"

#include <vector>

#include <catch2/catch.hpp>

namespace {
struct P {
  float x, y, z;
};

template <class Cloud>
std::vector<Eigen::Vector3f> collect(const Cloud& cloud) {
  std::vector<Eigen::Vector3f> seen;
  travkit::for_each_point(cloud, [&](std::size_t i, float x, float y, float z) {
    REQUIRE(i == seen.size());
    seen.emplace_back(x, y, z);
  });
  return seen;
}
}  // namespace

TEMPLATE_TEST_CASE("std::vector and PointSpan clouds expose size, positions and a loop", "[core][traits]", P,
                   Eigen::Vector3f, Eigen::Vector4f) {
  std::vector<TestType> points(5);
  for (std::size_t i = 0; i < points.size(); ++i) {
    TestType& p = points[i];
    const float f = static_cast<float>(i);
    if constexpr (std::is_same_v<TestType, P>) {
      p = P{f, 2 * f, -f};
    } else {
      p.setZero();
      p[0] = f;
      p[1] = 2 * f;
      p[2] = -f;
    }
  }
  const travkit::PointSpan<TestType> span(points.data() + 1, 3);
  REQUIRE(travkit::cloud_size(points) == 5);
  REQUIRE(travkit::cloud_size(span) == 3);
  CHECK(travkit::cloud_position(points, 4) == Eigen::Vector3f(4, 8, -4));
  CHECK(travkit::cloud_position(span, 0) == Eigen::Vector3f(1, 2, -1));

  const auto all = collect(points);
  REQUIRE(all.size() == 5);
  CHECK(all[2] == Eigen::Vector3f(2, 4, -2));
  const auto part = collect(span);
  REQUIRE(part.size() == 3);
  CHECK(part[2] == Eigen::Vector3f(3, 6, -3));
}

TEST_CASE("empty clouds visit nothing", "[core][traits]") {
  const std::vector<P> none;
  CHECK(collect(none).empty());
  CHECK(collect(travkit::PointSpan<P>()).empty());
}

TEST_CASE("non-cloud types are rejected at compile time", "[core][traits]") {
  STATIC_REQUIRE(travkit::is_cloud_v<std::vector<P>>);
  STATIC_REQUIRE_FALSE(travkit::is_cloud_v<std::vector<int>>);
  STATIC_REQUIRE_FALSE(travkit::is_cloud_v<P>);
}
