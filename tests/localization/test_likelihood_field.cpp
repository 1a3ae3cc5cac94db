#include "travkit/localization/likelihood_field.hpp"

#include <catch2/catch.hpp>

#include "travkit/mapping/occupancy_grid.hpp"

#include <cmath>
#include <limits>
#include <vector>

using travkit::LaserScan;
using travkit::Pose2;
using travkit::localization::BeamEndpoint;
using travkit::localization::LikelihoodField;
using travkit::localization::LikelihoodFieldParams;
using travkit::mapping::OccupancyGrid;

namespace {

constexpr double kPi = travkit::kPi<double>;

// A 4 m x 3 m room of 0.1 m cells whose walls are the border cells.
OccupancyGrid room(const Pose2& origin = {}) {
  OccupancyGrid grid(40, 30, 0.1, origin);
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 40; ++i) {
      const bool wall = i == 0 || j == 0 || i == 39 || j == 29;
      grid.set_probability(i, j, wall ? 1.0f : 0.0f);
    }
  }
  return grid;
}

double expected_log_p(const LikelihoodFieldParams& p, double d) {
  return std::log(p.z_hit / (std::sqrt(2.0 * kPi) * p.sigma_hit_m) * std::exp(-0.5 * d * d / (p.sigma_hit_m * p.sigma_hit_m)) +
                  p.z_rand / p.max_range_m);
}

}  // namespace

TEST_CASE("likelihood field: log p from the distance to the nearest wall", "[localization][likelihood]") {
  const LikelihoodFieldParams params;
  const LikelihoodField field(room(), params);
  REQUIRE(field.log_p(0.0) == Approx(expected_log_p(params, 0.0)));
  REQUIRE(field.log_p(0.3) == Approx(expected_log_p(params, 0.3)));
  // Centre of cell (0, 5) is on the wall; cell (3, 5) is 3 cells from it.
  REQUIRE(field.log_p_at(0.05, 0.55) == Approx(expected_log_p(params, 0.0)));
  REQUIRE(field.log_p_at(0.35, 0.55) == Approx(expected_log_p(params, 0.3)));
  // Far from every wall, and off the map: capped at max_distance_m.
  REQUIRE(field.log_p_at(-5.0, 1.0) == Approx(expected_log_p(params, params.max_distance_m)));
  LikelihoodFieldParams near = params;
  near.max_distance_m = 0.5;
  REQUIRE(LikelihoodField(room(), near).log_p_at(2.0, 1.5) == Approx(expected_log_p(near, 0.5)));
}

TEST_CASE("likelihood field follows a rotated, shifted map origin", "[localization][likelihood]") {
  const Pose2 origin{5.0, -2.0, kPi / 2};  // the room's x runs along world +y
  const LikelihoodField field(room(origin), LikelihoodFieldParams{});
  const LikelihoodField plain(room(), LikelihoodFieldParams{});
  for (const auto& p : {Eigen::Vector2d(0.35, 0.55), Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(3.87, 0.12)}) {
    const Eigen::Vector2d w = origin.transform(p);
    REQUIRE(field.log_p_at(w.x(), w.y()) == plain.log_p_at(p.x(), p.y()));
  }
}

TEST_CASE("likelihood field end points: subsampling and no-return beams", "[localization][likelihood]") {
  LikelihoodFieldParams params;
  params.max_beams = 5;
  params.max_range_m = 8.0;
  const LikelihoodField field(room(), params);
  LaserScan scan;
  scan.angle_min = 0.0f;
  scan.angle_increment = 0.1f;
  scan.range_min = 0.2f;
  scan.range_max = 10.0f;
  scan.ranges.assign(9, 1.0f);  // beams 0, 2, 4, 6, 8 are selected
  scan.ranges[2] = std::numeric_limits<float>::infinity();
  scan.ranges[4] = 9.0f;   // beyond max_range_m: no return
  scan.ranges[6] = std::numeric_limits<float>::quiet_NaN();
  scan.ranges[1] = 0.1f;   // below range_min, but not selected anyway
  std::vector<BeamEndpoint> points;
  REQUIRE(field.endpoints(scan, Pose2{0.5, 0.0, kPi / 2}, points) == 5);
  REQUIRE(points.size() == 2);  // beams 0 and 8
  // Beam 0 points along the sensor's x = the base's +y; end point in cells (resolution 0.1).
  REQUIRE(points[0].x == Approx(5.0));
  REQUIRE(points[0].y == Approx(10.0));
  REQUIRE(points[1].x == Approx((0.5 - std::sin(0.8)) / 0.1));
  REQUIRE(points[1].y == Approx(std::cos(0.8) / 0.1));
  scan.ranges[0] = 0.1f;  // too close
  REQUIRE(field.endpoints(scan, Pose2{}, points) == 5);
  REQUIRE(points.size() == 1);
}

TEST_CASE("likelihood field end points: the first scan sizes the buffer for every selected beam",
          "[localization][likelihood]") {
  // A first scan with few hits (the robot starts with most of its view
  // blocked closer than range_min) must not leave a buffer that the next,
  // fuller scan has to grow: Amcl promises no allocation after its first
  // scan. Regression: the buffer grew by push_back to the hits alone.
  LikelihoodFieldParams params;
  params.max_beams = 60;
  const LikelihoodField field(room(), params);
  LaserScan scan;
  scan.angle_min = float(-kPi);
  scan.angle_increment = float(2.0 * kPi / 360.0);
  scan.range_min = 0.1f;
  scan.range_max = 20.0f;
  scan.ranges.assign(360, 0.05f);  // too close
  for (std::size_t k = 0; k < 30; ++k) scan.ranges[k] = 1.0f;
  std::vector<BeamEndpoint> points;
  REQUIRE(field.endpoints(scan, Pose2{}, points) == 60);
  REQUIRE(points.size() == 5);  // selected beams 0, 6, 12, 18, 24
  REQUIRE(points.capacity() >= 60);
  const BeamEndpoint* buffer = points.data();
  scan.ranges.assign(360, 1.0f);
  REQUIRE(field.endpoints(scan, Pose2{}, points) == 60);
  REQUIRE(points.size() == 60);
  REQUIRE(points.data() == buffer);  // not reallocated
}

TEST_CASE("likelihood field scores the true pose above displaced ones", "[localization][likelihood]") {
  const LikelihoodField field(room(), LikelihoodFieldParams{});
  // A 360-beam scan of the room's inner wall faces from (1.5, 1.2): ranges to x = 0.1, 3.9, y = 0.1, 2.9.
  const Pose2 truth{1.5, 1.2, 0.3};
  LaserScan scan;
  scan.angle_min = float(-kPi);
  scan.angle_increment = float(2.0 * kPi / 360.0);
  scan.range_max = 20.0f;
  for (int k = 0; k < 360; ++k) {
    const double a = truth.yaw + double(scan.angle_min) + k * double(scan.angle_increment);
    const double c = std::cos(a), s = std::sin(a);
    double r = 1e9;
    if (c > 1e-9) r = std::min(r, (3.9 - truth.x) / c);
    if (c < -1e-9) r = std::min(r, (0.1 - truth.x) / c);
    if (s > 1e-9) r = std::min(r, (2.9 - truth.y) / s);
    if (s < -1e-9) r = std::min(r, (0.1 - truth.y) / s);
    scan.ranges.push_back(float(r));
  }
  std::vector<BeamEndpoint> points;
  field.endpoints(scan, Pose2{}, points);
  REQUIRE(points.size() == 60);
  const double at_truth = field.log_likelihood(truth, points);
  for (const Pose2& off : {Pose2{1.6, 1.2, 0.3}, Pose2{1.5, 1.1, 0.3}, Pose2{1.5, 1.2, 0.35}, Pose2{2.4, 1.8, 0.3 + kPi}}) {
    REQUIRE(field.log_likelihood(off, points) < at_truth - 1.0);
  }
}

TEST_CASE("likelihood field params validate each field", "[localization][likelihood]") {
  REQUIRE_NOTHROW(LikelihoodFieldParams{}.validate());
  const auto bad = [](auto change) {
    LikelihoodFieldParams p;
    change(p);
    return p;
  };
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.z_hit = 1.5; }).validate(), Catch::Contains("z_hit"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.z_rand = -0.1; }).validate(), Catch::Contains("z_rand"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.z_hit = 0.8; p.z_rand = 0.5; }).validate(), Catch::Contains("z_hit + z_rand"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.z_hit = 0.0; p.z_rand = 0.0; }).validate(), Catch::Contains("z_hit + z_rand"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.sigma_hit_m = 0.0; }).validate(), Catch::Contains("sigma_hit_m"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.max_distance_m = -1.0; }).validate(), Catch::Contains("max_distance_m"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.max_range_m = std::numeric_limits<double>::infinity(); }).validate(),
                      Catch::Contains("max_range_m"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.max_beams = -1; }).validate(), Catch::Contains("max_beams"));
  REQUIRE_THROWS_WITH(bad([](auto& p) { p.beam_exponent = 0.0; }).validate(), Catch::Contains("beam_exponent"));
  REQUIRE_THROWS_AS(LikelihoodField(room(), bad([](auto& p) { p.sigma_hit_m = -1.0; })), travkit::Error);
}

TEST_CASE("Beams that see through a mapped wall are counted, short ones are not", "[localization][likelihood]") {
  // A wall at x = 2 m across a 5 m x 5 m map of 5 cm cells.
  travkit::mapping::OccupancyGrid map(100, 100, 0.05);
  for (int j = 0; j < 100; ++j) {
    for (int i = 0; i < 100; ++i) map.set_probability(i, j, i == 40 ? 1.0f : 0.0f);
  }
  travkit::localization::LikelihoodFieldParams params;
  params.max_beams = 0;
  const travkit::localization::LikelihoodField field(map, params);
  travkit::LaserScan scan;
  scan.angle_min = 0.0f;
  scan.angle_max = 0.0f;
  scan.angle_increment = 0.0f;
  scan.range_min = 0.05f;
  scan.range_max = 20.0f;
  std::vector<travkit::localization::BeamEndpoint> points;
  const auto see_through = [&](float range, const travkit::Pose2& robot, const travkit::Pose2& sensor) {
    scan.ranges = {range};
    field.endpoints(scan, sensor, points);
    return field.count_see_through(robot, sensor, points, 0.5);
  };
  const travkit::Pose2 robot{1.0, 2.5, 0.0}, none{};
  CHECK(see_through(1.0f, robot, none) == 0u);   // ends on the wall
  CHECK(see_through(0.6f, robot, none) == 0u);   // short: someone in front of it
  CHECK(see_through(1.4f, robot, none) == 0u);   // 0.4 m past it: within the 0.5 m margin
  CHECK(see_through(2.5f, robot, none) == 1u);   // 1.5 m past it: through the wall
  CHECK(see_through(2.5f, {1.0, 2.5, travkit::kPi<double>}, none) == 0u);  // facing away: free
  // The sensor's own offset counts: mounted 0.8 m ahead, a 0.9 m reading
  // from x = 1.8 crosses the wall at 2.0 and ends at 2.7.
  CHECK(see_through(0.9f, robot, {0.8, 0.0, 0.0}) == 1u);
  // Off the map nothing blocks.
  CHECK(see_through(3.0f, {-5.0, 2.5, 0.0}, none) == 0u);
}
