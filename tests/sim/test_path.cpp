#include "travkit/sim/path.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using travkit::Pose2;
using travkit::sim::sample_path;

TEST_CASE("sample_path steps evenly along the polyline, corners included in the arc length", "[sim][path]") {
  const std::vector<Eigen::Vector2d> route = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  const std::vector<Pose2> poses = sample_path(route, 0.3);
  // Arc positions 0, 0.3, ..., 1.8, then the end at 2.0.
  REQUIRE(poses.size() == 8);
  CHECK(poses[3].x == Approx(0.9));
  CHECK(poses[3].yaw == Approx(0.0));
  CHECK(poses[4].x == Approx(1.0));
  CHECK(poses[4].y == Approx(0.2));
  CHECK(poses[4].yaw == Approx(travkit::kPi<double> / 2));
  CHECK(poses.back().x == Approx(1.0));
  CHECK(poses.back().y == Approx(1.0));
  for (std::size_t k = 1; k + 1 < poses.size(); ++k) {
    const double step = std::abs(poses[k].x - poses[k - 1].x) + std::abs(poses[k].y - poses[k - 1].y);
    CHECK(step == Approx(0.3).margin(1e-9));  // Manhattan = arc length on this route
  }
  CHECK(travkit::sim::path_length(route) == Approx(2.0));
}

TEST_CASE("sample_path edge cases", "[sim][path]") {
  CHECK(sample_path({{1.0, 2.0}}, 0.5).size() == 1);
  // Repeated waypoints are skipped; the heading comes from the first real segment.
  const auto poses = sample_path({{0.0, 0.0}, {0.0, 0.0}, {0.0, 1.0}}, 0.5);
  REQUIRE(poses.size() == 3);
  CHECK(poses[0].yaw == Approx(travkit::kPi<double> / 2));
  CHECK_THROWS_WITH(sample_path({}, 0.5), Catch::Contains("no waypoints"));
  CHECK_THROWS_WITH(sample_path({{0.0, 0.0}, {1.0, 0.0}}, 0.0), Catch::Contains("step_m"));
  CHECK_THROWS_WITH(sample_path({{0.0, 0.0}, {std::nan(""), 0.0}}, 0.5), Catch::Contains("waypoint 1"));
}
