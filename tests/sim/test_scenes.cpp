#include "travkit/sim/scenes.hpp"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"

using travkit::sim::free_floor_area;
using travkit::sim::Ray;
using travkit::sim::Scene;
using travkit::sim::SceneWithInfo;

namespace {

constexpr double kLidarHeight = 0.25;  // h_f of paper 000's 2D LiDAR [m]
constexpr double kClearance = 0.01;    // [m] robots' ground clearance

/// The horizontal ray from (0, 0, z) through (x, y, z).
Ray horizontal(double z, double x, double y) {
  return Ray{{0.0, 0.0, z}, Eigen::Vector3d(x, y, 0.0).normalized()};
}

std::string hit_name(const Scene& scene, const Ray& ray) {
  const auto hit = scene.cast(ray, 50.0);
  return hit ? scene.name(hit->object_id) : std::string("<none>");
}

double distance_to(const Scene& scene, const Ray& ray) {
  const auto hit = scene.cast(ray, 50.0);
  return hit ? hit->distance : -1.0;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

/// Every box and cylinder but the walls lies inside the area.
void check_furniture_inside(const SceneWithInfo& s) {
  for (std::uint32_t id = 0; id < s.scene.size(); ++id) {
    const auto box = s.scene.aabb(id);
    if (!box || starts_with(s.scene.name(id), "wall")) continue;
    INFO(s.scene.name(id));
    CHECK(box->min().x() >= s.area.x_min - 1e-9);
    CHECK(box->max().x() <= s.area.x_max + 1e-9);
    CHECK(box->min().y() >= s.area.y_min - 1e-9);
    CHECK(box->max().y() <= s.area.y_max + 1e-9);
  }
}

}  // namespace

TEST_CASE("furniture builders name their parts", "[sim][scenes]") {
  Scene scene;
  const auto table = travkit::sim::add_table(scene, "t", {1.0, 1.0}, 0.3);
  REQUIRE(table.size() == 5u);
  CHECK(scene.name(table[0]) == "t_top");
  CHECK(scene.name(table[4]) == "t_leg_3");
  CHECK(scene.aabb(table[0])->max().z() == Approx(0.72));
  const auto chair = travkit::sim::add_chair(scene, "c", {3.0, 0.0});
  REQUIRE(chair.size() == 4u);
  CHECK(scene.find_prefix("c_").size() == 4u);
  CHECK(travkit::sim::add_walls(scene, "w", {0, 5, 0, 4}).size() == 4u);
  CHECK(travkit::sim::add_clothes_rack(scene, "r", {0, 0}).size() == 6u);
  CHECK(travkit::sim::add_shelving(scene, "s", {0, 0}).size() == 8u);
  CHECK(travkit::sim::add_round_rack(scene, "i", {0, 0}).size() == 3u);
}

TEST_CASE("fig6: a 2D LiDAR at 0.25 m sees the chair's pole, not the box", "[sim][scenes]") {
  const SceneWithInfo s = travkit::sim::fig6_static_scene();
  const Scene& sc = s.scene;
  CHECK(s.robot_start.x == 0.0);
  CHECK(s.robot_start.yaw == 0.0);
  // Box at (2.5, 0), 0.20 m high: the 2D LiDAR ray passes over, a lower one hits.
  CHECK(starts_with(hit_name(sc, horizontal(kLidarHeight, 1.0, 0.0)), "wall"));
  CHECK(hit_name(sc, horizontal(0.10, 1.0, 0.0)) == "box");
  CHECK(distance_to(sc, horizontal(0.10, 1.0, 0.0)) == Approx(2.3));
  // Chair at (2, 1): the pole at 0.25 m, the wide base at 0.10 m.
  const double to_chair = std::sqrt(5.0);
  CHECK(hit_name(sc, horizontal(kLidarHeight, 2.0, 1.0)) == "chair_pole");
  CHECK(distance_to(sc, horizontal(kLidarHeight, 2.0, 1.0)) == Approx(to_chair - 0.025));
  CHECK(hit_name(sc, horizontal(0.10, 2.0, 1.0)) == "chair_base");
  CHECK(distance_to(sc, horizontal(0.10, 2.0, 1.0)) == Approx(to_chair - 0.30));
  // Table at (2, -1): the 2D LiDAR passes under its top between the legs.
  CHECK(starts_with(hit_name(sc, horizontal(kLidarHeight, 2.0, -1.0)), "wall"));
  CHECK(hit_name(sc, horizontal(0.32, 2.0, -1.0)) == "table_top");
  const auto top = *sc.aabb(*sc.find("table_top"));
  CHECK(top.min().z() > 0.25);
  CHECK(top.min().z() < 0.40);
  CHECK_FALSE(sc.column_blocked(2.0, -1.0, kClearance, 0.25));  // h_r = 25 cm passes under
  CHECK(sc.column_blocked(2.0, -1.0, kClearance, 0.40));        // h_r = 40 cm does not
  CHECK(sc.column_blocked(2.0, 1.0 + 0.2, kClearance, 0.25));   // the base stops both robots
  CHECK_FALSE(sc.column_blocked(2.0, 1.0 + 0.2, kLidarHeight, kLidarHeight));
  CHECK(sc.column_blocked(2.5, 0.0, kClearance, 0.25));
  CHECK_FALSE(sc.column_blocked(2.5, 0.0, kLidarHeight, kLidarHeight));
  // The objects are 1-3 m ahead, within +-90 deg, and the robot stands free.
  for (const char* name : {"chair", "box", "table"}) {
    INFO(name);
    Eigen::AlignedBox3d all;
    for (std::uint32_t id : sc.find_prefix(name)) all.extend(*sc.aabb(id));
    const Eigen::Vector3d c = all.center();
    CHECK(c.head<2>().norm() > 1.0);
    CHECK(c.head<2>().norm() < 3.0);
    CHECK(c.x() > 0.0);
  }
  CHECK_FALSE(sc.column_blocked(0.0, 0.0, 0.0, 1.0));
  check_furniture_inside(s);
}

TEST_CASE("office: free floor area follows Table IV", "[sim][scenes]") {
  const SceneWithInfo s = travkit::sim::office_scene();
  const Scene& sc = s.scene;
  CHECK(s.area.area() == Approx(72.0));
  CHECK(sc.size() >= 80u);
  CHECK(sc.size() <= 120u);
  const double lidar_2d = free_floor_area(sc, s.area, kLidarHeight, kLidarHeight, 0.05, false);
  const double h25 = free_floor_area(sc, s.area, kClearance, 0.25);
  const double h40 = free_floor_area(sc, s.area, kClearance, 0.40);
  const double h100 = free_floor_area(sc, s.area, kClearance, 1.00);
  CHECK(lidar_2d > 65.0);
  CHECK(lidar_2d < 70.0);
  CHECK(lidar_2d == Approx(66.8).margin(1.0));
  CHECK(h25 == Approx(64.7).margin(1.0));
  CHECK(h40 == Approx(62.1).margin(1.0));
  CHECK(h100 == Approx(53.5).margin(1.5));
  CHECK(h25 < lidar_2d);
  CHECK(h40 < h25);
  CHECK(h100 < h40);
  // The wide section of low tables, bottom-left: free for the 2D LiDAR, not for h_r = 40 cm.
  const travkit::sim::Rect corner{0.4, 2.6, 0.4, 1.9};
  CHECK(free_floor_area(sc, corner, kLidarHeight, kLidarHeight, 0.05, false) > 0.95 * corner.area());
  CHECK(free_floor_area(sc, corner, kClearance, 0.40) < 0.3 * corner.area());
  for (int i = 0; i < 4; ++i) {
    const double top = sc.aabb(*sc.find("low_table_" + std::to_string(i) + "_top"))->max().z();
    CHECK(top >= 0.35);
    CHECK(top <= 0.45);
  }
  CHECK(sc.aabb(*sc.find("desk_0_top"))->max().z() == Approx(0.72));
  CHECK_FALSE(sc.column_blocked(s.robot_start.x, s.robot_start.y, 0.0, 1.0));
  check_furniture_inside(s);
}

TEST_CASE("stairs: the stairwell is below the floor and invisible at 0.25 m", "[sim][scenes]") {
  const SceneWithInfo s = travkit::sim::stairs_scene();
  const Scene& sc = s.scene;
  CHECK(s.area.area() == Approx(24.0));
  const auto well = *sc.floor_height(4.4, 0.65);
  CHECK(well < 0.0);
  CHECK(*sc.floor_height(3.1, 0.65) == Approx(-0.17));
  CHECK(*sc.floor_height(5.7, 0.65) == Approx(-1.70));
  CHECK(*sc.floor_height(2.0, 2.0) == Approx(0.0));
  // A 2D LiDAR ray at 0.25 m across the stairwell meets only the far wall.
  const Ray across{{1.0, 0.65, kLidarHeight}, Eigen::Vector3d::UnitX()};
  CHECK(starts_with(sc.name(sc.cast(across, 50.0)->object_id), "wall"));
  CHECK_FALSE(sc.column_blocked(4.4, 0.65, 0.0, 2.0));  // nothing stands above the well
  // A ray looking down into the well finds a tread.
  const auto down = sc.cast(Ray{{4.4, 0.65, 0.4}, -Eigen::Vector3d::UnitZ()}, 5.0);
  REQUIRE(down);
  CHECK(starts_with(sc.name(down->object_id), "stairs_step_"));
  const double lidar_2d = free_floor_area(sc, s.area, kLidarHeight, kLidarHeight, 0.05, false);
  const double level = free_floor_area(sc, s.area, kClearance, 0.25);
  CHECK(lidar_2d == Approx(18.42).margin(1.0));
  CHECK(lidar_2d - level > 2.8 - 0.05);  // the stairwell's 2.8 m^2 at least
  CHECK_FALSE(sc.column_blocked(s.robot_start.x, s.robot_start.y, 0.0, 1.0));
  check_furniture_inside(s);
}

TEST_CASE("sales floor: 17 m x 12 m with the named obstacles of paper 003", "[sim][scenes]") {
  const SceneWithInfo s = travkit::sim::sales_floor_scene();
  const Scene& sc = s.scene;
  CHECK(s.area.width() == Approx(17.0));
  CHECK(s.area.height() == Approx(12.0));
  CHECK(s.area.area() == Approx(204.0));
  const auto bounds = *sc.bounds();  // the walls stand outside the area
  CHECK(bounds.width() == Approx(17.0 + 2 * 0.1));
  CHECK(bounds.height() == Approx(12.0 + 2 * 0.1));
  for (const char* name : {"metal_shelf", "wooden_shelf", "lingerie_table", "controller_table", "rack_1", "rack_2",
                           "island_rack", "shoe_rack", "seating"}) {
    INFO(name);
    CHECK_FALSE(sc.find_prefix(name).empty());
  }
  // The lingerie table: legs only at 0.25 m, its top at 0.75 m.
  const Ray under{{1.0, 3.0, kLidarHeight}, Eigen::Vector3d::UnitX()};
  CHECK_FALSE(starts_with(hit_name(sc, under), "lingerie_table"));
  const Ray top{{1.0, 3.0, 0.73}, Eigen::Vector3d::UnitX()};
  CHECK(hit_name(sc, top) == "lingerie_table_top");
  CHECK(sc.aabb(*sc.find("lingerie_table_top"))->max().z() == Approx(0.75));
  // The clothes on a rack start at 0.6 m: a low LiDAR sees under them, a tall robot is blocked.
  CHECK_FALSE(sc.column_blocked(3.0, 6.1, kLidarHeight, kLidarHeight));
  CHECK(sc.column_blocked(3.0, 6.1, kClearance, 1.0));
  const auto bar = *sc.aabb(*sc.find("rack_1_bar"));
  CHECK(bar.center().z() > 1.2);
  CHECK(bar.center().z() < 1.5);
  CHECK(*sc.floor_height(8.0, 8.0) == Approx(0.0));
  CHECK_FALSE(sc.column_blocked(s.robot_start.x, s.robot_start.y, 0.0, 1.0));
  check_furniture_inside(s);
}
