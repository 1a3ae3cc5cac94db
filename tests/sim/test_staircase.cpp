#include "travkit/sim/staircase.hpp"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"

using travkit::sim::add_staircase;
using travkit::sim::Ray;
using travkit::sim::Scene;
using travkit::sim::StaircaseSpec;
using travkit::sim::SurfaceKind;

namespace {

StaircaseSpec flight(bool descending) {
  StaircaseSpec spec;
  spec.start = {1.0, 0.0};
  spec.yaw = 0.0;
  spec.steps = 5;
  spec.rise = 0.2;
  spec.run = 0.3;
  spec.width = 1.0;
  spec.descending = descending;
  return spec;
}

Ray ray_towards(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  return Ray{origin, direction.normalized()};
}

}  // namespace

TEST_CASE("staircase: validate names the field and its range", "[sim][staircase]") {
  using Catch::Matchers::Contains;
  StaircaseSpec spec = flight(false);
  CHECK_NOTHROW(spec.validate());
  spec.steps = 0;
  CHECK_THROWS_WITH(spec.validate(), Contains("steps") && Contains("[1, 200]"));
  spec = flight(false);
  spec.rise = 0.0;
  CHECK_THROWS_WITH(spec.validate(), Contains("rise") && Contains("(0, 1]"));
  spec = flight(false);
  spec.run = -0.1;
  CHECK_THROWS_WITH(spec.validate(), Contains("run"));
  spec = flight(false);
  spec.width = std::nan("");
  CHECK_THROWS_WITH(spec.validate(), Contains("width"));
  spec = flight(true);
  spec.yaw = 0.3;  // a stairwell must be an axis-aligned hole
  CHECK_THROWS_AS(spec.validate(), travkit::Error);
  spec.descending = false;
  CHECK_NOTHROW(spec.validate());
}

TEST_CASE("staircase: ascending steps stack up from the floor", "[sim][staircase]") {
  Scene scene;
  scene.add_plane({0.0, {}});
  const StaircaseSpec spec = flight(false);
  const auto parts = add_staircase(scene, spec, "up");
  REQUIRE(parts.steps.size() == 5u);
  CHECK(parts.walls.empty());
  CHECK(parts.footprint.x_min == Approx(1.0));
  CHECK(parts.footprint.x_max == Approx(2.5));
  CHECK(parts.footprint.y_max == Approx(0.5));
  for (int k = 0; k < spec.steps; ++k) {
    const double x = 1.0 + (k + 0.5) * spec.run;
    CHECK(*scene.floor_height(x, 0.2) == Approx((k + 1) * spec.rise));
    CHECK(scene.kind(parts.steps[std::size_t(k)]) == SurfaceKind::kWalkable);
    CHECK(scene.is_occupied({x, 0.0, (k + 0.5) * spec.rise}));
    // Dropped from above, a ray lands on tread k.
    const auto hit = scene.cast(ray_towards({x, 0.0, 3.0}, {0, 0, -1}), 10.0);
    REQUIRE(hit);
    CHECK(hit->object_id == parts.steps[std::size_t(k)]);
    CHECK(hit->point.z() == Approx((k + 1) * spec.rise));
  }
  CHECK(scene.name(parts.steps[2]) == "up_step_2");
  CHECK(*scene.floor_height(0.5, 0.0) == Approx(0.0));
  // A horizontal ray at half a rise meets the first riser.
  const auto riser = scene.cast(ray_towards({0.0, 0.0, 0.1}, {1, 0, 0}), 10.0);
  REQUIRE(riser);
  CHECK(riser->distance == Approx(1.0));
}

TEST_CASE("staircase: ascending along any yaw", "[sim][staircase]") {
  Scene scene;
  scene.add_plane({0.0, {}});
  StaircaseSpec spec = flight(false);
  spec.yaw = travkit::deg_to_rad(30.0);
  add_staircase(scene, spec);
  const Eigen::Vector2d along(std::cos(spec.yaw), std::sin(spec.yaw));
  const Eigen::Vector2d across(-along.y(), along.x());
  for (int k = 0; k < spec.steps; ++k) {
    const Eigen::Vector2d p = spec.start + (k + 0.5) * spec.run * along + 0.4 * across;
    CHECK(*scene.floor_height(p.x(), p.y()) == Approx((k + 1) * spec.rise));
  }
  const Eigen::Vector2d beside = spec.start + 0.5 * spec.run * along + 0.6 * across;
  CHECK(*scene.floor_height(beside.x(), beside.y()) == Approx(0.0));
}

TEST_CASE("staircase: descending cuts the floor and goes down step by step", "[sim][staircase]") {
  Scene scene;
  const std::uint32_t floor = scene.add_plane({0.0, {}});
  const StaircaseSpec spec = flight(true);
  const auto parts = add_staircase(scene, spec, "down");
  REQUIRE(parts.steps.size() == 5u);
  REQUIRE(parts.walls.size() == 4u);
  CHECK(parts.steps.back() == parts.lower_floor);
  CHECK(scene.name(parts.lower_floor) == "down_lower_floor");
  CHECK(scene.kind(parts.lower_floor) == SurfaceKind::kWalkable);
  REQUIRE(scene.plane(floor).holes.size() == 1u);
  const auto& hole = scene.plane(floor).holes[0];
  CHECK(hole.x_min == Approx(1.0));
  CHECK(hole.x_max == Approx(2.5));
  CHECK(hole.y_min == Approx(-0.5));
  CHECK(hole.y_max == Approx(0.5));

  for (int k = 0; k < spec.steps; ++k) {
    const double x = 1.0 + (k + 0.5) * spec.run;
    const double tread = -(k + 1) * spec.rise;
    CHECK(*scene.floor_height(x, 0.3) == Approx(tread));
    // The hole lets a dropped ray through to the tread.
    const auto hit = scene.cast(ray_towards({x, 0.0, 1.0}, {0, 0, -1}), 10.0);
    REQUIRE(hit);
    CHECK(hit->object_id == parts.steps[std::size_t(k)]);
    CHECK(hit->distance == Approx(1.0 - tread));
    CHECK_FALSE(scene.column_blocked(x, 0.0, 0.01, 0.40));  // nothing above the floor
  }
  CHECK(*scene.floor_height(0.9, 0.0) == Approx(0.0));
  CHECK(*scene.floor_height(1.5, 0.6) == Approx(0.0));
  const auto outside = scene.cast(ray_towards({0.9, 0.0, 1.0}, {0, 0, -1}), 10.0);
  REQUIRE(outside);
  CHECK(outside->object_id == floor);
  // The walls close the stairwell below the floor.
  CHECK(scene.is_occupied({1.5, -0.55, -0.5}));
  CHECK(scene.is_occupied({2.55, 0.0, -0.9}));
}

TEST_CASE("staircase: every ray into the stairwell hits inside it", "[sim][staircase]") {
  Scene scene;
  scene.add_plane({0.0, {}});
  StaircaseSpec spec = flight(true);
  spec.yaw = 0.5 * travkit::kPi<double>;  // the flight runs along +y
  const auto parts = add_staircase(scene, spec);
  CHECK(parts.footprint.y_min == Approx(0.0));
  CHECK(parts.footprint.y_max == Approx(1.5));
  CHECK(parts.footprint.x_min == Approx(0.5));
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double bottom = -spec.steps * spec.rise - travkit::sim::kStairwellSlab;
  for (int trial = 0; trial < 500; ++trial) {
    // Braced lists evaluate in order, so the draws are reproducible.
    const Eigen::Vector3d target{0.5 + u(rng), 1.5 * u(rng), 0.0};  // a point of the hole
    const Eigen::Vector3d origin{1.0 + 2.0 * (u(rng) - 0.5), 0.75 + 2.0 * (u(rng) - 0.5), 0.5 + u(rng)};
    const auto hit = scene.cast(ray_towards(origin, target - origin), 50.0);
    REQUIRE(hit);
    CHECK(hit->point.z() >= bottom - 1e-9);
    CHECK(hit->point.z() <= 1e-9);
    CHECK(hit->point.x() >= 0.5 - travkit::sim::kStairwellWall - 1e-9);
    CHECK(hit->point.x() <= 1.5 + travkit::sim::kStairwellWall + 1e-9);
  }
  CHECK(*scene.floor_height(1.0, 0.15) == Approx(-0.2));
}

TEST_CASE("staircase: descending without a floor at z = 0 throws", "[sim][staircase]") {
  Scene scene;
  scene.add_plane({-1.0, {}});
  CHECK_THROWS_AS(add_staircase(scene, flight(true)), travkit::Error);
}
