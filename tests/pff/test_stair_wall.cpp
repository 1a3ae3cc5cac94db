#include <vector>

#include <catch2/catch.hpp>

#include "travkit/pff/filter.hpp"

using travkit::pff::Filter;
using travkit::pff::PffParams;
using travkit::pff::StairWallPolicy;

namespace {
// Sensor 0.4 m above the floor looking along +x: in the sensor frame the
// floor is z = -0.4. Beam 450 of the default 360 deg / 0.4 deg layout is +x.
// Hole points are placed where the sensor can see them: the ray to a point
// `depth` below the floor at distance d crosses z = 0 at d * 0.4 / (0.4 +
// depth), which must lie past the floor edge (else that floor would hide it).
constexpr std::size_t kAhead = 450;

void add_floor(std::vector<Eigen::Vector3f>& cloud, float from, float to) {
  for (float x = from; x <= to; x += 0.05f) cloud.emplace_back(x, 0.0f, -0.4f);
}
void add_hole(std::vector<Eigen::Vector3f>& cloud, float from, float to, float depth) {
  for (float x = from; x <= to; x += 0.05f) cloud.emplace_back(x, 0.0f, -0.4f - depth);
}
}  // namespace

TEST_CASE("with floor visible the wall stands at the floor border", "[pff][stairs]") {
  std::vector<Eigen::Vector3f> cloud;
  add_floor(cloud, 0.5f, 2.0f);
  add_hole(cloud, 4.6f, 5.0f, 0.5f);  // rays cross z = 0 at 2.04 m and beyond: past the edge
  add_floor(cloud, 5.5f, 6.0f);       // the far side of the stairwell must not move the wall
  Filter filter(PffParams::with_sensor_height(0.4f));
  const auto& scan = filter.process(cloud);
  CHECK(scan.ranges[kAhead] == Approx(cloud[30].x()).margin(1e-6));  // the last floor point, at 2.0
  CHECK(scan.ranges[kAhead] < 2.05f);
  CHECK(filter.stats().wall_bins == 1);
  CHECK(filter.winners()[kAhead] == travkit::pff::BinAccumulator::kVirtualWall);
}

TEST_CASE("without floor the wall follows the chosen policy", "[pff][stairs]") {
  std::vector<Eigen::Vector3f> cloud;
  add_hole(cloud, 2.0f, 2.5f, 0.4f);  // z = -0.8: the ray to x = 2 crosses z = 0 at x = 1
  PffParams p = PffParams::with_sensor_height(0.4f);
  SECTION("at the ray's floor crossing") {
    p.wall_policy = StairWallPolicy::kAtFloorCrossing;
    Filter filter(p);
    CHECK(filter.process(cloud).ranges[kAhead] == Approx(1.0f));
  }
  SECTION("at a fixed distance") {
    p.wall_policy = StairWallPolicy::kFixedDistance;
    p.fixed_wall_distance_m = 0.6f;
    Filter filter(p);
    CHECK(filter.process(cloud).ranges[kAhead] == Approx(0.6f));
  }
}

TEST_CASE("an obstacle nearer than the hole keeps the bin", "[pff][stairs]") {
  std::vector<Eigen::Vector3f> cloud;
  add_floor(cloud, 0.5f, 2.0f);
  add_hole(cloud, 4.6f, 5.0f, 0.5f);
  cloud.emplace_back(1.2f, 0.0f, -0.2f);  // a box in front of the stairs
  Filter filter(PffParams::with_sensor_height(0.4f));
  CHECK(filter.process(cloud).ranges[kAhead] == Approx(1.2f));
  CHECK(filter.stats().wall_bins == 0);
  CHECK(filter.stats().hole_bins == 1);
}

TEST_CASE("too few hole points make no wall (noise vote)", "[pff][stairs]") {
  std::vector<Eigen::Vector3f> cloud;
  add_floor(cloud, 0.5f, 2.0f);
  cloud.emplace_back(5.1f, 0.0f, -1.0f);  // 0.6 m below the floor: crossings at 2.04 and 2.08 m
  cloud.emplace_back(5.2f, 0.0f, -1.0f);
  PffParams p = PffParams::with_sensor_height(0.4f);
  p.min_hole_points = 3;
  Filter filter(p);
  CHECK(std::isinf(filter.process(cloud).ranges[kAhead]));
  p.min_hole_points = 2;
  Filter eager(p);
  CHECK(eager.process(cloud).ranges[kAhead] == Approx(2.0f).margin(0.051f));
}

TEST_CASE("ascending steps are ordinary obstacles; detect_holes=false ignores holes", "[pff][stairs]") {
  std::vector<Eigen::Vector3f> cloud;
  add_floor(cloud, 0.5f, 2.0f);
  for (float z = 0.0f; z < 0.17f; z += 0.02f) cloud.emplace_back(2.0f, 0.0f, -0.4f + 0.17f - z);  // first riser
  add_hole(cloud, 2.3f, 3.0f, 0.5f);
  PffParams p = PffParams::with_sensor_height(0.4f);
  p.detect_holes = false;
  Filter filter(p);
  CHECK(filter.process(cloud).ranges[kAhead] == Approx(2.0f));
  CHECK(filter.stats().wall_bins == 0);
  CHECK(filter.stats().hole_points == 15);
}
