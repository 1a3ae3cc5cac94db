#include "experiments/table4.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <optional>

#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/sales_floor_scene.hpp"

using travkit::experiments::run_table4;
using travkit::experiments::Table4Map;
using travkit::experiments::Table4Options;
using travkit::experiments::Table4Result;
using travkit::mapping::CellState;

namespace {

// Each scene is run once per test binary: the runs take about a second.
const Table4Result& office_result() {
  static const Table4Result result = run_table4(travkit::sim::office_scene());
  return result;
}
const Table4Result& stairs_result() {
  static const Table4Result result = run_table4(travkit::sim::stairs_scene());
  return result;
}

// [m^2] of the map's reachable region (robot radius region_radius_m) inside `r`.
double region_inside(const Table4Map& m, const travkit::sim::Rect& r) {
  const auto w = static_cast<std::size_t>(m.map.width());
  std::size_t n = 0;
  for (const std::size_t c : m.reached_cells) {
    const Eigen::Vector2d p = m.map.cell_center(static_cast<int>(c % w), static_cast<int>(c / w));
    n += r.contains(p.x(), p.y());
  }
  return double(n) * m.map.resolution() * m.map.resolution();
}

void check_against_truth(const Table4Result& result) {
  REQUIRE(result.maps.size() == 4);
  for (const Table4Map& m : result.maps) {
    INFO(result.scene << " " << m.sensor << " h_r " << m.h_r_cm.value_or(0) << ": " << m.traversable_m2
                      << " m^2, truth " << m.ground_truth_m2 << " m^2");
    CHECK(m.ground_truth_m2 > 10.0);
    if (m.sensor == "pff") CHECK(std::abs(m.traversable_m2 - m.ground_truth_m2) <= 0.05 * m.ground_truth_m2);
  }
}

}  // namespace

TEST_CASE("Table IV office: area shrinks with h_r, the 2D map overestimates, PFF within 5% of truth",
          "[experiments][table4]") {
  const Table4Result& r = office_result();
  REQUIRE(r.maps.size() == 4);
  const Table4Map &lidar = r.maps[0], &h25 = r.maps[1], &h40 = r.maps[2], &h100 = r.maps[3];
  CHECK(lidar.sensor == "2d");
  CHECK_FALSE(lidar.h_r_cm.has_value());
  CHECK(*h25.h_r_cm == 25);
  CHECK(*h40.h_r_cm == 40);
  CHECK(*h100.h_r_cm == 100);
  CHECK(h25.traversable_m2 > h40.traversable_m2);
  CHECK(h40.traversable_m2 > h100.traversable_m2);
  for (const Table4Map* m : {&h25, &h40, &h100}) {
    CHECK(m->diff_vs_2d_pct > 0.0);
    CHECK(m->diff_vs_2d_pct == Approx((lidar.traversable_m2 - m->traversable_m2) / lidar.traversable_m2 * 100.0));
  }
  // The 100 cm robot loses the desks, counter and shelf: a double-digit difference, as the paper's 19.9%.
  CHECK(h100.diff_vs_2d_pct > 10.0);
  // The 2D map lets a 25 cm robot into chair bases and low boxes it cannot see.
  CHECK(lidar.wrongly_traversable_m2 > 3.0 * h25.wrongly_traversable_m2);
  CHECK(lidar.wrongly_traversable_m2 > 0.5);
  check_against_truth(r);
}

TEST_CASE("Table IV stairs: the 2D region runs into the stairwell, PFF's stops at its wall", "[experiments][table4]") {
  const Table4Result& r = stairs_result();
  const travkit::sim::Rect stairwell{3.0, 5.8, 0.15, 1.15};
  REQUIRE(r.maps.size() == 4);
  const double lidar_in_well = region_inside(r.maps[0], stairwell);
  INFO("2D region in the stairwell: " << lidar_in_well << " m^2");
  CHECK(lidar_in_well > 2.0);  // of its 2.8 m^2
  for (std::size_t k = 1; k < r.maps.size(); ++k) {
    INFO("PFF h_r " << *r.maps[k].h_r_cm);
    CHECK(region_inside(r.maps[k], stairwell) < 0.05);
    CHECK(r.maps[k].traversable_m2 < r.maps[0].traversable_m2);
  }
  // The 2D map claims the stairwell: far above the truth.
  CHECK(r.maps[0].traversable_m2 > 1.08 * r.maps[0].ground_truth_m2);
  check_against_truth(r);
}

TEST_CASE("Table IV runs are repeatable and the routes stay clear of obstacles", "[experiments][table4]") {
  Table4Options options;
  options.robot_heights_m = {0.40f};
  const Table4Result again = run_table4(travkit::sim::stairs_scene(), options);
  CHECK(again.maps[1].traversable_m2 == stairs_result().maps[2].traversable_m2);
  for (const auto& scene : {travkit::sim::office_scene(), travkit::sim::stairs_scene()}) {
    for (const travkit::Pose2& p : travkit::sim::sample_path(travkit::experiments::table4_route(scene), 0.05)) {
      INFO(scene.name << " route at " << p.x << ", " << p.y);
      for (double a = 0.0; a < 6.28; a += 0.2) {
        const double x = p.x + 0.1 * std::cos(a), y = p.y + 0.1 * std::sin(a);
        CHECK_FALSE(scene.scene.column_blocked(x, y, 0.05, 1.0));
      }
    }
  }
}

TEST_CASE("Table IV options and scenes are validated", "[experiments][table4]") {
  Table4Options bad;
  bad.resolution_m = 0.0;
  CHECK_THROWS_WITH(run_table4(travkit::sim::stairs_scene(), bad), Catch::Contains("resolution_m"));
  bad = {};
  bad.robot_heights_m = {};
  CHECK_THROWS_WITH(run_table4(travkit::sim::stairs_scene(), bad), Catch::Contains("robot_heights_m"));
  bad = {};
  bad.robot_heights_m = {-0.4f};
  CHECK_THROWS_WITH(run_table4(travkit::sim::stairs_scene(), bad), Catch::Contains("robot height"));
  CHECK_THROWS_WITH(run_table4(travkit::sim::sales_floor_scene(), Table4Options{}), Catch::Contains("sales_floor"));
}
