#include "travkit/sim/exploration/sim_exploration_config.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using travkit::exploration::SimExplorationParams;

TEST_CASE("the default robot and LiDAR are valid and as documented", "[exploration][config]") {
  const SimExplorationParams p;
  REQUIRE_NOTHROW(p.validate());
  CHECK(p.lidar.range_max_m == 8.0f);
  CHECK(p.lidar.mount_height_m == 0.25f);
  // 720 beams of 0.5 deg, the last one short of +pi so no direction is scanned twice.
  CHECK(std::lround((p.lidar.angle_max_rad - p.lidar.angle_min_rad) / p.lidar.angle_increment_rad) + 1 == 720);
}

TEST_CASE("SimExplorationParams names the field out of range", "[exploration][config]") {
  const auto fails = [](auto mutate, const char* field) {
    SimExplorationParams p;
    mutate(p);
    REQUIRE_THROWS_WITH(p.validate(), Catch::Contains(field));
  };
  fails([](auto& p) { p.resolution_m = 0.0; }, "resolution_m");
  fails([](auto& p) { p.speed_mps = std::nan(""); }, "speed_mps");
  fails([](auto& p) { p.scan_spacing_m = -1.0; }, "scan_spacing_m");
  fails([](auto& p) { p.map_margin_m = -0.1; }, "map_margin_m");
  fails([](auto& p) { p.robot_radius_m = HUGE_VAL; }, "robot_radius_m");
  fails([](auto& p) { p.dwell_s = -1.0; }, "dwell_s");
  fails([](auto& p) { p.blacklist_radius_m = std::nan(""); }, "blacklist_radius_m");
  fails([](auto& p) { p.max_goals = 0; }, "max_goals");
  fails([](auto& p) { p.frontiers.median_size = 2; }, "median_size");
}
