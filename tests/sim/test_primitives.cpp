#include "travkit/sim/primitives.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"

using travkit::sim::Box;
using travkit::sim::Cylinder;
using travkit::sim::HorizontalPlane;
using travkit::sim::Ray;
using travkit::sim::Rect;
using travkit::sim::contains;
using travkit::sim::intersect;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Ray ray_towards(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  return Ray{origin, direction.normalized()};
}

/// x, then y, then z uniform in [-1, 1): separate statements fix the order
/// of the draws, which constructor arguments would leave unspecified.
Eigen::Vector3d draw(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double x = u(rng);
  const double y = u(rng);
  const double z = u(rng);
  return {x, y, z};
}

/// Reference for a box in its own frame: every face plane crossed inside the
/// face's rectangle, the smallest t beyond kMinHitDistance.
std::optional<double> face_by_face(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  std::optional<double> best;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) continue;
    for (double side : {-1.0, 1.0}) {
      const double t = (side * h[axis] - o[axis]) / d[axis];
      if (!(t > travkit::sim::kMinHitDistance)) continue;
      const Eigen::Vector3d p = o + t * d;
      bool inside = true;
      for (int other = 0; other < 3; ++other) {
        if (other != axis && std::abs(p[other]) > h[other] + 1e-12) inside = false;
      }
      if (inside && (!best || t < *best)) best = t;
    }
  }
  return best;
}

/// Reference for any solid: march in small steps to the first point inside,
/// then bisect the crossing to 1e-12 m. Needs the origin outside.
template <class Solid>
std::optional<double> march(const Ray& ray, const Solid& solid, double max_distance) {
  const double step = 1e-4;
  for (double t = step; t <= max_distance; t += step) {
    if (!contains(solid, ray.origin + t * ray.direction)) continue;
    double lo = t - step, hi = t;
    while (hi - lo > 1e-12) {
      const double mid = 0.5 * (lo + hi);
      (contains(solid, ray.origin + mid * ray.direction) ? hi : lo) = mid;
    }
    return hi;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("plane: hits from above and below, normal facing the ray", "[sim][primitives]") {
  const HorizontalPlane floor{0.0, {}};
  Eigen::Vector3d n;
  const auto down = intersect(ray_towards({0.3, -0.2, 1.0}, {0, 0, -1}), floor, 10.0, &n);
  REQUIRE(down);
  CHECK(*down == Approx(1.0));
  CHECK(n.isApprox(Eigen::Vector3d::UnitZ()));

  const auto up = intersect(ray_towards({0.0, 0.0, -2.0}, {0, 0, 1}), floor, 10.0, &n);
  REQUIRE(up);
  CHECK(*up == Approx(2.0));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitZ()));

  const auto oblique = intersect(ray_towards({0.0, 0.0, 1.0}, {1, 0, -1}), floor, 10.0, &n);
  REQUIRE(oblique);
  CHECK(*oblique == Approx(std::sqrt(2.0)));
}

TEST_CASE("plane: parallel rays, max range and rays leaving it miss", "[sim][primitives]") {
  const HorizontalPlane floor{0.5, {}};
  CHECK_FALSE(intersect(ray_towards({0, 0, 1}, {1, 0, 0}), floor, kInf, nullptr));
  CHECK_FALSE(intersect(ray_towards({0, 0, 0.5}, {1, 1, 0}), floor, kInf, nullptr));  // lying in it
  CHECK_FALSE(intersect(ray_towards({0, 0, 1}, {0, 0, 1}), floor, kInf, nullptr));     // pointing away
  CHECK_FALSE(intersect(ray_towards({0, 0, 0.5}, {0, 0, -1}), floor, kInf, nullptr));  // starting on it
  CHECK_FALSE(intersect(ray_towards({0, 0, 1}, {0, 0, -1}), floor, 0.4999, nullptr));
  CHECK(intersect(ray_towards({0, 0, 1}, {0, 0, -1}), floor, 0.5, nullptr));  // the range is inclusive
}

TEST_CASE("plane: rays fall through holes, a hole's edge belongs to the plane", "[sim][primitives]") {
  HorizontalPlane floor{0.0, {Rect{-1.0, 1.0, -0.5, 0.5}, Rect{3.0, 4.0, 3.0, 4.0}}};
  CHECK_FALSE(intersect(ray_towards({0.0, 0.0, 1.0}, {0, 0, -1}), floor, 10.0, nullptr));
  CHECK_FALSE(intersect(ray_towards({3.5, 3.5, 1.0}, {0, 0, -1}), floor, 10.0, nullptr));
  CHECK(intersect(ray_towards({2.0, 0.0, 1.0}, {0, 0, -1}), floor, 10.0, nullptr));
  CHECK(intersect(ray_towards({1.0, 0.0, 1.0}, {0, 0, -1}), floor, 10.0, nullptr));
  // Oblique: from above the hole's centre, crossing z = 0 at x = 2 outside it.
  const auto t = intersect(ray_towards({0.0, 0.0, 1.0}, {2, 0, -1}), floor, 10.0, nullptr);
  REQUIRE(t);
  CHECK(*t == Approx(std::sqrt(5.0)));
  CHECK(floor.in_hole(0.0, 0.0));
  CHECK_FALSE(floor.in_hole(1.0, 0.0));
}

TEST_CASE("box: axis and oblique rays against closed-form hits", "[sim][primitives]") {
  const Box box = Box::axis_aligned({0, 0, 0}, {1, 1, 1});
  Eigen::Vector3d n;
  auto t = intersect(ray_towards({-1.0, 0.5, 0.5}, {1, 0, 0}), box, 10.0, &n);
  REQUIRE(t);
  CHECK(*t == Approx(1.0));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitX()));

  t = intersect(ray_towards({-1.0, 0.25, 0.5}, {2, 1, 0}), box, 10.0, &n);  // meets x = 0 at y = 0.75
  REQUIRE(t);
  CHECK(*t == Approx(0.5 * std::sqrt(5.0)));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitX()));

  t = intersect(ray_towards({0.5, 0.5, 2.0}, {0.1, 0, -1}), box, 10.0, &n);  // top face at x = 0.6
  REQUIRE(t);
  CHECK(*t == Approx(std::sqrt(1.01)));
  CHECK(n.isApprox(Eigen::Vector3d::UnitZ()));

  t = intersect(ray_towards({2.0, 2.0, 0.5}, {-1, -1, 0}), box, 10.0, &n);  // through the vertical edge
  REQUIRE(t);
  CHECK(*t == Approx(std::sqrt(2.0)));
}

TEST_CASE("box: from inside the exit hit, with the normal facing the ray", "[sim][primitives]") {
  const Box box = Box::axis_aligned({0, 0, 0}, {1, 2, 3});
  Eigen::Vector3d n;
  const auto t = intersect(ray_towards({0.5, 0.5, 0.5}, {0, 1, 0}), box, 10.0, &n);
  REQUIRE(t);
  CHECK(*t == Approx(1.5));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitY()));
  // On the surface heading in is inside; heading out is a miss.
  const auto across = intersect(ray_towards({0.0, 1.0, 1.0}, {1, 0, 0}), box, 10.0, &n);
  REQUIRE(across);
  CHECK(*across == Approx(1.0));
  CHECK_FALSE(intersect(ray_towards({0.0, 1.0, 1.0}, {-1, 0, 0}), box, 10.0, &n));
}

TEST_CASE("box: grazing, parallel, behind and out of range", "[sim][primitives]") {
  const Box box = Box::axis_aligned({0, 0, 0}, {1, 1, 1});
  // Lying in the face plane y = 0: the closed box is touched at x = 0.
  const auto graze = intersect(ray_towards({-1.0, 0.0, 0.5}, {1, 0, 0}), box, 10.0, nullptr);
  REQUIRE(graze);
  CHECK(*graze == Approx(1.0));
  CHECK_FALSE(intersect(ray_towards({-1.0, -1e-9, 0.5}, {1, 0, 0}), box, 10.0, nullptr));
  CHECK_FALSE(intersect(ray_towards({-1.0, 2.0, 0.5}, {1, 0, 0}), box, 10.0, nullptr));
  CHECK_FALSE(intersect(ray_towards({2.0, 0.5, 0.5}, {1, 0, 0}), box, 10.0, nullptr));
  CHECK_FALSE(intersect(ray_towards({-1.0, 0.5, 0.5}, {1, 0, 0}), box, 0.999, nullptr));
  CHECK(intersect(ray_towards({-1.0, 0.5, 0.5}, {1, 0, 0}), box, 1.0, nullptr));
}

TEST_CASE("box: a rotated box against a hand-computed hit", "[sim][primitives]") {
  // Half sizes 1 x 0.5 turned 45 deg: along the x axis the box reaches
  // |x| <= min(1 / cos 45, 0.5 / sin 45) = 0.5 * sqrt(2), on its +v face.
  const double yaw = travkit::deg_to_rad(45.0);
  const Box box = Box::rotated_z({0, 0, 0.5}, {1.0, 0.5, 0.5}, yaw);
  Eigen::Vector3d n;
  const auto t = intersect(ray_towards({-3.0, 0.0, 0.5}, {1, 0, 0}), box, 10.0, &n);
  REQUIRE(t);
  CHECK(*t == Approx(3.0 - 0.5 * std::sqrt(2.0)));
  CHECK(n.isApprox(Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0)));
  CHECK(contains(box, {0.9 * std::cos(yaw), 0.9 * std::sin(yaw), 0.5}));
  CHECK_FALSE(contains(box, {0.9, 0.0, 0.5}));
  CHECK(box.aabb().max().x() == Approx(1.5 / std::sqrt(2.0)));
}

TEST_CASE("box: random rays match a face-by-face reference, rotated and not", "[sim][primitives]") {
  std::mt19937 rng(20240611u);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.2) + draw(rng).cwiseAbs();
    const Eigen::Vector3d center = draw(rng);
    const double yaw = travkit::kPi<double> * draw(rng).x();
    const Box box = Box::rotated_z(center, half, yaw);
    const Eigen::Vector3d origin = center + 3.0 * draw(rng);
    const Ray ray = ray_towards(origin, draw(rng) + 0.01 * Eigen::Vector3d::UnitX());
    const Eigen::Matrix3d R = box.T_world_box.linear();
    const auto expected = face_by_face(R.transpose() * (ray.origin - center), R.transpose() * ray.direction, half);
    const auto got = intersect(ray, box, 100.0, nullptr);
    REQUIRE(got.has_value() == expected.has_value());
    if (got) CHECK(*got == Approx(*expected).margin(1e-9));
  }
  // A quarter turn is the axis-aligned box with x and y swapped.
  const Box turned = Box::rotated_z({0, 0, 0}, {1.0, 0.3, 0.5}, 0.5 * travkit::kPi<double>);
  const Box aligned = Box::axis_aligned({-0.3, -1.0, -0.5}, {0.3, 1.0, 0.5});
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d origin = 3.0 * draw(rng);
    const Ray ray = ray_towards(origin, draw(rng));
    const auto a = intersect(ray, turned, 100.0, nullptr);
    const auto b = intersect(ray, aligned, 100.0, nullptr);
    REQUIRE(a.has_value() == b.has_value());
    if (a) CHECK(*a == Approx(*b).margin(1e-9));
  }
}

TEST_CASE("cylinder: side, caps, inside and oblique hits", "[sim][primitives]") {
  const Cylinder c{{1.0, 2.0}, 0.5, 0.0, 1.0};
  Eigen::Vector3d n;
  auto t = intersect(ray_towards({-1.0, 2.0, 0.5}, {1, 0, 0}), c, 10.0, &n);
  REQUIRE(t);
  CHECK(*t == Approx(1.5));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitX()));

  t = intersect(ray_towards({1.2, 2.0, 3.0}, {0, 0, -1}), c, 10.0, &n);
  REQUIRE(t);
  CHECK(*t == Approx(2.0));
  CHECK(n.isApprox(Eigen::Vector3d::UnitZ()));

  t = intersect(ray_towards({1.0, 2.0, -1.0}, {0, 0, 1}), c, 10.0, &n);
  REQUIRE(t);
  CHECK(*t == Approx(1.0));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitZ()));

  t = intersect(ray_towards({1.0, 2.0, 1.2}, {1, 0, -1}), c, 10.0, &n);  // top cap at x = 1.2
  REQUIRE(t);
  CHECK(*t == Approx(0.2 * std::sqrt(2.0)));

  t = intersect(ray_towards({-1.0, 2.0, 0.0}, {2, 0, 1}), c, 10.0, &n);  // side at x = 0.5, z = 0.75
  REQUIRE(t);
  CHECK(*t == Approx(0.75 * std::sqrt(5.0)));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitX()));

  t = intersect(ray_towards({1.0, 2.0, 0.5}, {1, 0, 0}), c, 10.0, &n);  // from the axis: exit
  REQUIRE(t);
  CHECK(*t == Approx(0.5));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitX()));

  t = intersect(ray_towards({1.0, 2.0, 0.5}, {0, 0, 1}), c, 10.0, &n);  // from inside, up through the cap
  REQUIRE(t);
  CHECK(*t == Approx(0.5));
  CHECK(n.isApprox(-Eigen::Vector3d::UnitZ()));
}

TEST_CASE("cylinder: tangent, misses and range", "[sim][primitives]") {
  const Cylinder c{{1.0, 2.0}, 0.5, 0.0, 1.0};
  const auto tangent = intersect(ray_towards({-1.0, 2.5, 0.5}, {1, 0, 0}), c, 10.0, nullptr);
  REQUIRE(tangent);
  CHECK(*tangent == Approx(2.0).margin(1e-6));
  CHECK_FALSE(intersect(ray_towards({-1.0, 2.5 + 1e-6, 0.5}, {1, 0, 0}), c, 10.0, nullptr));
  CHECK_FALSE(intersect(ray_towards({-1.0, 2.0, 1.5}, {1, 0, 0}), c, 10.0, nullptr));  // above
  CHECK_FALSE(intersect(ray_towards({1.6, 2.0, 3.0}, {0, 0, -1}), c, 10.0, nullptr));  // vertical, outside
  CHECK_FALSE(intersect(ray_towards({-1.0, 2.0, 0.5}, {-1, 0, 0}), c, 10.0, nullptr));  // pointing away
  CHECK_FALSE(intersect(ray_towards({-1.0, 2.0, 0.5}, {1, 0, 0}), c, 1.49, nullptr));
  CHECK(contains(c, {1.0, 2.5, 1.0}));
  CHECK_FALSE(contains(c, {1.0, 2.51, 0.5}));
  CHECK_FALSE(contains(c, {1.0, 2.0, 1.01}));
}

TEST_CASE("cylinder: random rays match a marching reference", "[sim][primitives]") {
  std::mt19937 rng(7u);
  const Cylinder c{{0.2, -0.1}, 0.4, -0.3, 0.5};
  int hits = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Eigen::Vector3d origin = 2.0 * draw(rng).normalized();  // outside: the reference needs it
    const Eigen::Vector3d target = Eigen::Vector3d(0.2, -0.1, 0.1) + 0.5 * draw(rng);
    const Ray ray = ray_towards(origin, target - origin);
    const auto expected = march(ray, c, 4.0);
    const auto got = intersect(ray, c, 4.0, nullptr);
    REQUIRE(got.has_value() == expected.has_value());
    if (got) {
      ++hits;
      CHECK(*got == Approx(*expected).margin(1e-9));
    }
  }
  CHECK(hits > 50);
}

TEST_CASE("primitives: validate names the bad field", "[sim][primitives]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(travkit::sim::validate(Cylinder{{0, 0}, 0.0, 0.0, 1.0}), Contains("radius"));
  CHECK_THROWS_WITH(travkit::sim::validate(Cylinder{{0, 0}, 0.1, 1.0, 0.0}), Contains("z_min"));
  Box bad = Box::axis_aligned({0, 0, 0}, {1, 1, 1});
  bad.half_extents.x() = -0.1;
  CHECK_THROWS_AS(travkit::sim::validate(bad), travkit::Error);
  CHECK_THROWS_WITH(travkit::sim::validate(HorizontalPlane{0.0, {Rect{1, 0, 0, 1}}}), Contains("hole"));
  CHECK_NOTHROW(travkit::sim::validate(HorizontalPlane{0.0, {Rect{0, 1, 0, 1}}}));
}
