#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "reference_pff.hpp"
#include "travkit/pff/filter.hpp"

using travkit::pff::Filter;
using travkit::pff::PffParams;

namespace {

// Points spread over the bands, with some far away, some NaN, some under
// the floor in clusters so that hole bins reach their vote.
std::vector<Eigen::Vector3f> random_cloud(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> xy(-8.0f, 8.0f), z(-1.2f, 1.2f), pick(0.0f, 1.0f);
  std::vector<Eigen::Vector3f> cloud;
  cloud.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float u = pick(rng);
    if (u < 0.01f) {
      cloud.emplace_back(std::numeric_limits<float>::quiet_NaN(), 1.0f, 0.0f);
    } else if (u < 0.4f) {
      cloud.emplace_back(xy(rng), xy(rng), -0.4f);  // floor, sensor frame at 0.4 m
    } else if (u < 0.5f) {
      // A "stairwell" ahead: points 0.3-0.6 m below the floor, beyond 2 m.
      const float x = 2.0f + 2.0f * pick(rng), y = -1.0f + 2.0f * pick(rng);
      cloud.emplace_back(x, y, -0.7f - 0.3f * pick(rng));
    } else {
      cloud.emplace_back(xy(rng), xy(rng), z(rng));
    }
  }
  return cloud;
}

PffParams random_params(std::mt19937& rng) {
  std::uniform_int_distribution<int> fov_pick(0, 4), res_pick(0, 3), bool_pick(0, 1);
  const float fovs[] = {360.0f, 180.0f, 60.0f, 100.0f, 270.0f};
  const float resolutions[] = {0.4f, 0.25f, 1.0f, 0.7f};
  PffParams p = PffParams::with_sensor_height(0.4f);
  p.fov_deg = fovs[fov_pick(rng)];
  p.resolution_deg = resolutions[res_pick(rng)];
  p.robot_height_m = bool_pick(rng) ? 0.4f : 0.25f;
  p.range_max_m = 9.0f;
  p.wall_policy = bool_pick(rng) ? travkit::pff::StairWallPolicy::kFixedDistance
                                 : travkit::pff::StairWallPolicy::kAtFloorCrossing;
  p.detect_holes = bool_pick(rng) != 0;
  return p;
}

}  // namespace

TEST_CASE("Filter equals the brute-force reference on random clouds and parameters", "[pff][reference]") {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const PffParams params = random_params(rng);
    const auto cloud = random_cloud(rng, 20000);
    Filter filter(params);
    const travkit::LaserScan& scan = filter.process(cloud, 12.5);
    const reference::Result expected = reference::run(cloud, params, filter.transform());
    INFO("trial " << trial << " fov " << params.fov_deg << " res " << params.resolution_deg);
    REQUIRE(scan.ranges.size() == expected.ranges.size());
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      INFO("bin " << b);
      REQUIRE(scan.ranges[b] == expected.ranges[b]);
    }
    const auto& s = filter.stats();
    CHECK(s.input_points == cloud.size());
    CHECK(s.dropped_invalid == expected.invalid);
    CHECK(s.dropped_range == expected.range);
    CHECK(s.dropped_height == expected.height);
    CHECK(s.dropped_fov == expected.fov);
    CHECK(s.floor_points == expected.floor);
    CHECK(s.obstacle_points == expected.obstacle);
    CHECK(s.hole_points == expected.hole);
    CHECK(s.wall_bins == expected.wall_bins);
    CHECK(s.input_points == s.dropped_invalid + s.dropped_range + s.dropped_height + s.dropped_fov + s.floor_points +
                                s.obstacle_points + s.hole_points);
  }
}

TEST_CASE("Filter reports the winning point of every bin", "[pff][reference]") {
  std::mt19937 rng(5);
  PffParams params = PffParams::with_sensor_height(0.4f);
  params.detect_holes = false;
  const auto cloud = random_cloud(rng, 5000);
  Filter filter(params);
  const auto& scan = filter.process(cloud);
  const auto& winners = filter.winners();
  REQUIRE(winners.size() == scan.ranges.size());
  for (std::size_t b = 0; b < winners.size(); ++b) {
    if (winners[b] == travkit::pff::BinAccumulator::kNoPoint) {
      REQUIRE(std::isinf(scan.ranges[b]));
      continue;
    }
    const auto c = filter.classify(cloud[winners[b]].x(), cloud[winners[b]].y(), cloud[winners[b]].z());
    REQUIRE(c.bin == b);
    REQUIRE(c.band == travkit::pff::Band::kObstacle);
    REQUIRE(std::hypot(c.base.x(), c.base.y()) == Approx(scan.ranges[b]).epsilon(1e-6));
  }
}
