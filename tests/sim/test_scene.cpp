#include "travkit/sim/scene.hpp"

#include <cmath>
#include <optional>
#include <random>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/sim/scenes.hpp"

using travkit::sim::Box;
using travkit::sim::Cylinder;
using travkit::sim::HorizontalPlane;
using travkit::sim::ObjectType;
using travkit::sim::Ray;
using travkit::sim::Rect;
using travkit::sim::Scene;
using travkit::sim::SurfaceKind;

namespace {

/// x, then y, then z uniform in [-1, 1), in a fixed order (see test_primitives.cpp).
Eigen::Vector3d draw(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double x = u(rng);
  const double y = u(rng);
  const double z = u(rng);
  return {x, y, z};
}

Ray ray_towards(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  return Ray{origin, direction.normalized()};
}

/// A floor, a box 2-3 m ahead on x and a pole at x = 5.
struct Fixture {
  Scene scene;
  std::uint32_t floor, box, pole;
  Fixture() {
    floor = scene.add_plane({0.0, {}});
    box = scene.add_box(Box::axis_aligned({2.0, -0.5, 0.0}, {3.0, 0.5, 1.0}));
    pole = scene.add_cylinder({{5.0, 0.0}, 0.1, 0.0, 2.0});
    scene.set_name(floor, "floor");
    scene.set_name(box, "box");
    scene.set_name(pole, "pole");
  }
};

}  // namespace

TEST_CASE("scene: ids count up across types, names and lookups", "[sim][scene]") {
  Fixture f;
  CHECK(f.floor == 0u);
  CHECK(f.box == 1u);
  CHECK(f.pole == 2u);
  CHECK(f.scene.size() == 3u);
  CHECK(f.scene.type(f.box) == ObjectType::kBox);
  CHECK(f.scene.type(f.pole) == ObjectType::kCylinder);
  CHECK(f.scene.kind(f.box) == SurfaceKind::kObstacle);
  CHECK(f.scene.name(f.pole) == "pole");
  CHECK(f.scene.find("box") == f.box);
  CHECK_FALSE(f.scene.find("nothing"));
  CHECK(f.scene.find_prefix("po") == std::vector<std::uint32_t>{f.pole});
  CHECK_FALSE(f.scene.aabb(f.floor));
  CHECK(f.scene.aabb(f.pole)->min().isApprox(Eigen::Vector3d(4.9, -0.1, 0.0)));
  const std::uint32_t unnamed = f.scene.add_box(Box::axis_aligned({0, 0, 0}, {1, 1, 1}), SurfaceKind::kWalkable);
  CHECK(unnamed == 3u);
  CHECK(f.scene.name(unnamed).empty());
  CHECK(f.scene.kind(unnamed) == SurfaceKind::kWalkable);
}

TEST_CASE("scene: invalid objects and ids throw travkit::Error", "[sim][scene]") {
  Fixture f;
  CHECK_THROWS_AS(f.scene.add_cylinder({{0, 0}, -1.0, 0.0, 1.0}), travkit::Error);
  CHECK_THROWS_AS(f.scene.add_plane({std::nan(""), {}}), travkit::Error);
  CHECK_THROWS_AS(f.scene.set_name(99, "x"), travkit::Error);
  CHECK_THROWS_AS(f.scene.add_hole(f.box, Rect{0, 1, 0, 1}), travkit::Error);
  CHECK_THROWS_AS(f.scene.add_hole(f.floor, Rect{1, 0, 0, 1}), travkit::Error);
  CHECK(f.scene.size() == 3u);
}

TEST_CASE("scene: cast returns the closest hit over all primitives", "[sim][scene]") {
  Fixture f;
  auto hit = f.scene.cast(ray_towards({0, 0, 0.5}, {1, 0, 0}), 20.0);
  REQUIRE(hit);
  CHECK(hit->object_id == f.box);
  CHECK(hit->distance == Approx(2.0));
  CHECK(hit->point.isApprox(Eigen::Vector3d(2.0, 0.0, 0.5)));
  CHECK(hit->normal.isApprox(-Eigen::Vector3d::UnitX()));

  hit = f.scene.cast(ray_towards({0, 0, 1.5}, {1, 0, 0}), 20.0);  // over the box
  REQUIRE(hit);
  CHECK(hit->object_id == f.pole);
  CHECK(hit->distance == Approx(4.9));

  hit = f.scene.cast(ray_towards({0, 0, 0.5}, {1, 0, -0.5}), 20.0);  // floor at x = 1
  REQUIRE(hit);
  CHECK(hit->object_id == f.floor);
  CHECK(hit->point.isApprox(Eigen::Vector3d(1.0, 0.0, 0.0)));

  hit = f.scene.cast(ray_towards({4.0, 0, 1.0}, {-1, 0, 0}), 20.0);  // the box from behind
  REQUIRE(hit);
  CHECK(hit->object_id == f.box);
  CHECK(hit->distance == Approx(1.0));
  CHECK(hit->normal.isApprox(Eigen::Vector3d::UnitX()));

  CHECK_FALSE(f.scene.cast(ray_towards({0, 0, 1.5}, {1, 0, 0}), 4.8));
  CHECK_FALSE(f.scene.cast(ray_towards({0, 0, 0.5}, {0, 0, 1}), 20.0));
  CHECK_FALSE(Scene{}.cast(ray_towards({0, 0, 0}, {1, 0, 0}), 20.0));
}

TEST_CASE("scene: cast agrees with the per-primitive minimum on random scenes", "[sim][scene]") {
  std::mt19937 rng(42u);
  Scene scene;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  const HorizontalPlane floor{0.0, {Rect{-1.0, 1.0, -1.0, 1.0}}};
  scene.add_plane(floor);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d c = Eigen::Vector3d(0.0, 0.0, 1.0) + draw(rng).cwiseProduct(Eigen::Vector3d(4, 4, 1));
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(0.1) + 0.3 * draw(rng).cwiseAbs();
    const Eigen::Vector3d r = draw(rng);
    boxes.push_back(i % 2 == 0 ? Box::axis_aligned(c - h, c + h) : Box::rotated_z(c, h, 3.0 * r.x()));
    scene.add_box(boxes.back());
    cylinders.push_back({{4.0 * r.y(), 4.0 * r.z()}, 0.05 + 0.2 * std::abs(c.x() / 4.0), 0.0, 1.0 + h.z()});
    scene.add_cylinder(cylinders.back());
  }
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d origin = Eigen::Vector3d(0.0, 0.0, 1.0) + draw(rng).cwiseProduct(Eigen::Vector3d(2, 2, 1));
    const Ray ray = ray_towards(origin, draw(rng));
    std::optional<double> best = travkit::sim::intersect(ray, floor, 30.0, nullptr);
    auto take = [&](std::optional<double> t) {
      if (t && (!best || *t < *best)) best = t;
    };
    for (const Box& b : boxes) take(travkit::sim::intersect(ray, b, 30.0, nullptr));
    for (const Cylinder& c : cylinders) take(travkit::sim::intersect(ray, c, 30.0, nullptr));
    const auto hit = scene.cast(ray, 30.0);
    REQUIRE(hit.has_value() == best.has_value());
    if (hit) {
      CHECK(hit->distance == Approx(*best).margin(1e-12));
      CHECK(hit->normal.dot(ray.direction) <= 1e-12);
      CHECK(std::abs(hit->normal.norm() - 1.0) < 1e-9);
    }
  }
}

TEST_CASE("scene: is_occupied and column_blocked", "[sim][scene]") {
  Scene scene;
  scene.add_plane({0.0, {}});
  // A low table top from 0.30 to 0.34 m, a rotated block and a pole.
  scene.add_box(Box::axis_aligned({0.0, 0.0, 0.30}, {1.0, 1.0, 0.34}));
  scene.add_box(Box::rotated_z({3.0, 0.0, 0.5}, {0.5, 0.1, 0.5}, travkit::deg_to_rad(45.0)));
  scene.add_cylinder({{5.0, 0.0}, 0.1, 0.0, 2.0});
  CHECK(scene.is_occupied({0.5, 0.5, 0.32}));
  CHECK_FALSE(scene.is_occupied({0.5, 0.5, 0.20}));
  CHECK_FALSE(scene.is_occupied({0.5, 0.5, -0.01}));  // the floor is a surface, not a solid
  CHECK(scene.is_occupied({3.3, 0.3, 0.5}));          // along the rotated box's long axis
  CHECK_FALSE(scene.is_occupied({3.3, -0.3, 0.5}));
  CHECK(scene.is_occupied({5.05, 0.0, 1.9}));

  CHECK_FALSE(scene.column_blocked(0.5, 0.5, 0.01, 0.25));  // a 25 cm robot passes under
  CHECK(scene.column_blocked(0.5, 0.5, 0.01, 0.40));        // a 40 cm robot does not
  CHECK(scene.column_blocked(0.5, 0.5, 0.32, 0.32));        // a single height: a 2D slice
  CHECK(scene.column_blocked(0.5, 0.5, 0.34, 2.0));         // closed: touching the top counts
  CHECK_FALSE(scene.column_blocked(0.5, 0.5, 0.40, 0.30));  // empty segment
  CHECK(scene.column_blocked(3.3, 0.3, 0.9, 1.2));
  CHECK_FALSE(scene.column_blocked(3.3, -0.3, 0.0, 2.0));
  CHECK_FALSE(scene.column_blocked(3.3, 0.3, 1.01, 2.0));
  CHECK(scene.column_blocked(5.0, 0.09, 1.5, 3.0));
  CHECK_FALSE(scene.column_blocked(5.0, 0.11, 0.0, 3.0));
}

TEST_CASE("scene: floor_height over planes, holes and walkable boxes", "[sim][scene]") {
  Scene scene;
  const std::uint32_t floor = scene.add_plane({0.0, {}});
  scene.add_hole(floor, Rect{2.0, 3.0, 0.0, 1.0});
  scene.add_box(Box::axis_aligned({-1.0, -1.0, 0.0}, {0.0, 0.0, 0.15}), SurfaceKind::kWalkable);
  scene.add_box(Box::rotated_z({5.0, 0.0, 0.1}, {0.5, 0.2, 0.1}, 0.3), SurfaceKind::kWalkable);
  scene.add_box(Box::axis_aligned({6.0, 0.0, 0.0}, {7.0, 1.0, 0.7}));  // a table: not walkable
  CHECK(scene.floor_height(1.0, 0.5) == Approx(0.0));
  CHECK_FALSE(scene.floor_height(2.5, 0.5));  // over the hole, nothing below
  CHECK(scene.floor_height(2.0, 0.5) == Approx(0.0));
  CHECK(*scene.floor_height(-0.5, -0.5) == Approx(0.15));
  CHECK(*scene.floor_height(5.0 + 0.4 * std::cos(0.3), 0.4 * std::sin(0.3)) == Approx(0.2));
  CHECK(*scene.floor_height(5.0 + 0.4 * std::cos(0.3), -0.4 * std::sin(0.3) - 0.2) == Approx(0.0));
  CHECK(*scene.floor_height(6.5, 0.5) == Approx(0.0));
  CHECK(scene.plane(floor).holes.size() == 1u);
  CHECK_FALSE(Scene{}.floor_height(0.0, 0.0));
}

TEST_CASE("scene: bounds of the finite objects", "[sim][scene]") {
  Scene scene;
  CHECK_FALSE(scene.bounds());
  scene.add_plane({0.0, {}});
  CHECK_FALSE(scene.bounds());
  scene.add_box(Box::axis_aligned({-1.0, 2.0, 0.0}, {0.0, 3.0, 1.0}));
  scene.add_cylinder({{4.0, 0.0}, 0.5, 0.0, 1.0});
  const Rect b = *scene.bounds();
  CHECK(b.x_min == Approx(-1.0));
  CHECK(b.x_max == Approx(4.5));
  CHECK(b.y_min == Approx(-0.5));
  CHECK(b.y_max == Approx(3.0));
}
