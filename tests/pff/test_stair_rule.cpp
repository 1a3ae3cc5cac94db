// The stair rule on ground that is not the paper's flat floor: sloped
// ground, a wrong sensor height, a kerb, a ramp, and rays that cross the
// floor where the sensor sees none. Each case also runs with the paper's
// plain rule (every point below the band is a hole, no floor needed before
// it), to show what the additions change. The paper's stairs are in
// test_paper_scenes.cpp and test_stair_wall.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/sim/sim.hpp"

using travkit::deg_to_rad;
using travkit::make_pose;
using travkit::pff::Filter;
using travkit::pff::PffParams;
using travkit::pff::WallReason;
using travkit::sim::Scene;

namespace {

/// The paper's rule: any point below the band votes, a wall needs no floor before it.
PffParams paper_rule(PffParams p) {
  p.ground_slope_deg = 0.0f;
  p.blind_hole_depth_m = p.hole_depth_m;
  p.skip_blind_zone_rays = false;
  return p;
}

Scene open_ground() {
  Scene scene;
  scene.add_plane(travkit::sim::HorizontalPlane{0.0, {}});
  travkit::sim::add_walls(scene, "walls", travkit::sim::Rect{-12.0, 12.0, -12.0, 12.0}, 2.0, 0.2);
  travkit::sim::add_block(scene, "car", {4.0, 2.0}, {4.0, 1.8, 1.4});
  return scene;
}

std::vector<travkit::sim::LidarPoint> vlp16(const Scene& scene, const travkit::Pose3d& T_world_sensor,
                                           std::uint64_t seed) {
  travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                     travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), seed);
  std::vector<travkit::sim::LidarPoint> points;
  lidar.simulate(scene, T_world_sensor, points);
  return points;
}

std::uint32_t walls(const PffParams& p, const std::vector<travkit::sim::LidarPoint>& cloud) {
  Filter filter(p);
  filter.process(cloud);
  return filter.stats().wall_bins;
}

}  // namespace

TEST_CASE("stair rule: ground sloping up to 5 deg away from the sensor gets no wall", "[pff][stair_rule]") {
  // A level sensor on ground that falls away by s deg is a sensor pitched
  // (or rolled) by s deg on level ground, read without levelling.
  const Scene scene = open_ground();
  const PffParams p = PffParams::with_sensor_height(0.5f);
  std::uint64_t seed = 1;
  for (const auto& [roll, pitch] : {std::pair{0.0, -5.0}, {5.0, 0.0}, {-3.5, -3.5}, {0.0, -2.0}}) {
    CAPTURE(roll, pitch);
    const auto cloud = vlp16(scene, make_pose<double>(0.0, 0.0, 0.5, deg_to_rad(roll), deg_to_rad(pitch), 0.0), seed++);
    CHECK(walls(p, cloud) == 0);
    if (pitch <= -3.5) CHECK(walls(paper_rule(p), cloud) > 20);  // measured: 118-372
  }
}

TEST_CASE("stair rule: a sensor height 10 cm off gets no wall", "[pff][stair_rule]") {
  const Scene scene = open_ground();
  const auto cloud = vlp16(scene, make_pose<double>(0.0, 0.0, 0.5), 7);
  // Assumed 10 cm too low: the ground reads 10 cm below the floor.
  const PffParams low = PffParams::with_sensor_height(0.4f);
  Filter filter(low);
  filter.process(cloud);
  CHECK(filter.stats().wall_bins == 0);
  CHECK(filter.stats().hole_points > 10000);  // the whole ground is below the band
  CHECK(walls(paper_rule(low), cloud) > 800);  // the paper's rule walls the robot in
  // Assumed 10 cm too high, the ground reads 10 cm above the floor, in the
  // obstacle band: no wall, but obstacles; only a calibrated height helps
  // there (floor_calibration.hpp).
  Filter high(PffParams::with_sensor_height(0.6f));
  high.process(cloud);
  CHECK(high.stats().wall_bins == 0);
  CHECK(high.stats().obstacle_points > 1000);
}

TEST_CASE("stair rule: a kerb is walled at its edge, a 5 deg ramp is not", "[pff][stair_rule]") {
  // The robot on a loading dock 25 cm above the yard; its edge runs across,
  // 2 m ahead. To the left a ramp leads down to the yard at 5 deg. (A 15 cm
  // kerb 2 m ahead is not found by a VLP-16 0.5 m up: its rings land 0.9 m
  // apart there, and a 15 cm step over 0.9 m is a 9.5 deg slope or less;
  // docs/pff.md, "The stair rule".)
  Scene scene;
  scene.add_plane(travkit::sim::HorizontalPlane{0.0, {}});
  const double kerb = 0.25;
  travkit::sim::add_block(scene, "pavement", {-3.0, 0.0}, {10.0, 6.0, kerb});  // x in [-8, 2]
  const double slope = std::tan(deg_to_rad(5.0));
  const double step = 0.05;
  for (int i = 0; kerb - double(i + 1) * step * slope > 0.0; ++i) {
    // The ramp, in 5 cm steps of 4 mm, from the pavement's edge on to the road, for y in [3, 6].
    const double top = kerb - double(i + 1) * step * slope;
    travkit::sim::add_block(scene, "ramp", {2.0 + (double(i) + 0.5) * step, 4.5}, {step, 3.0, top});
  }
  const double h = 0.5;  // above the pavement
  const auto cloud = vlp16(scene, make_pose<double>(0.0, 0.0, kerb + h), 11);
  PffParams p = PffParams::with_sensor_height(float(h));
  Filter filter(p);
  const travkit::LaserScan& scan = filter.process(cloud);
  const auto& reasons = filter.wall_reasons();
  std::size_t kerb_beams = 0, walled_at_kerb = 0, ramp_walls = 0;
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double a = double(scan.angle_min) + double(b) * double(scan.angle_increment);
    // Beams that meet the dock's edge x = 2 within 2.5 m. (Farther along
    // the edge, the rings land too far apart for a 25 cm drop to stand out
    // from a 5 deg slope.) The last dock return can lie a few centimetres
    // past the edge: range noise.
    const double to_edge = 2.0 / std::cos(a);
    if (std::cos(a) > 0.0 && to_edge < 2.5) {
      ++kerb_beams;
      const double range = double(scan.ranges[b]);
      if (reasons[b] == WallReason::kFloorBorder && range > to_edge - 0.35 && range <= to_edge + 0.08)
        ++walled_at_kerb;
    }
    // Beams towards the ramp (y in [3, 6], x in [2, 3.7]).
    if (std::sin(a) > 0.0 && std::cos(a) > 0.0) {
      const double y_at_ramp = 2.2 * std::tan(a);
      if (y_at_ramp > 3.3 && y_at_ramp < 5.7 && filter.winners()[b] == travkit::pff::BinAccumulator::kVirtualWall)
        ++ramp_walls;
    }
  }
  INFO(walled_at_kerb << " of " << kerb_beams << " kerb beams walled at the edge; " << ramp_walls << " ramp walls");
  CHECK(kerb_beams > 100);  // 185
  // The sensor sees the pavement up to some centimetres before the edge:
  // the wall stands at the last pavement return, within 0.35 m of the edge.
  CHECK(walled_at_kerb >= kerb_beams * 9 / 10);
  CHECK(ramp_walls == 0);
}

TEST_CASE("stair rule: a ray crossing the floor nearer than any floor return does not vote", "[pff][stair_rule]") {
  // A sensor 5 cm above a polished floor that returns floor only from
  // 0.5 m on; its steeper rays come back from 2 m, 30 cm below the floor
  // (a reflection): they crossed the floor plane at 0.3 m, where this
  // sensor reports no floor at all.
  const float h = 0.05f;
  std::vector<Eigen::Vector3f> cloud;
  for (int k = 0; k < 200; ++k) {
    const float a = float(deg_to_rad(-20.0 + 0.2 * double(k)));
    for (float d = 0.5f; d < 3.0f; d += 0.25f) cloud.emplace_back(d * std::cos(a), d * std::sin(a), -h);
    cloud.emplace_back(2.0f * std::cos(a), 2.0f * std::sin(a), -h - 0.30f);
  }
  const PffParams p = PffParams::with_sensor_height(h);
  Filter filter(p);
  filter.process(cloud);
  CHECK(filter.stats().wall_bins == 0);
  CHECK(filter.stats().hole_points_in_blind_zone == 200);
  Filter paper(paper_rule(p));
  paper.process(cloud);
  CHECK(paper.stats().wall_bins > 50);
  // With the floor seen from 0.2 m on, the same points are a drop beyond
  // the floor the sensor saw: walled at its border.
  for (int k = 0; k < 200; ++k) {
    const float a = float(deg_to_rad(-20.0 + 0.2 * double(k)));
    cloud.emplace_back(0.2f * std::cos(a), 0.2f * std::sin(a), -h);
  }
  filter.process(cloud);
  CHECK(filter.stats().hole_points_in_blind_zone == 0);
  CHECK(filter.stats().wall_bins > 50);
  CHECK(filter.stats().walls_at_floor_border == filter.stats().wall_bins);
}

TEST_CASE("stair rule: a deep hole with no floor before it still gets a wall", "[pff][stair_rule]") {
  // A stairwell right in front: no floor return before it in these bins,
  // steps 0.3-0.9 m below the floor.
  std::vector<Eigen::Vector3f> cloud;
  const float h = 0.4f;
  for (int k = 0; k < 100; ++k) {
    const float a = float(deg_to_rad(-10.0 + 0.2 * double(k)));
    for (int s = 2; s <= 5; ++s) {
      const float depth = 0.17f * float(s), d = 0.6f + 0.28f * float(s);
      cloud.emplace_back(d * std::cos(a), d * std::sin(a), -h - depth);
    }
  }
  // Floor elsewhere, behind the sensor, so the frame has floor returns.
  for (float d = 0.3f; d < 3.0f; d += 0.2f) cloud.emplace_back(-d, 0.0f, -h);
  PffParams p = PffParams::with_sensor_height(h);
  Filter filter(p);
  const travkit::LaserScan& scan = filter.process(cloud);
  CHECK(filter.stats().walls_without_floor > 40);
  const auto& reasons = filter.wall_reasons();
  const auto ahead = std::size_t(std::lround((0.0 - double(scan.angle_min)) / double(scan.angle_increment)));
  CHECK(reasons[ahead] == WallReason::kNoFloorFixed);
  CHECK(scan.ranges[ahead] == Approx(p.fixed_wall_distance_m));
  p.wall_policy = travkit::pff::StairWallPolicy::kAtFloorCrossing;
  Filter crossing(p);
  crossing.process(cloud);
  CHECK(crossing.wall_reasons()[ahead] == WallReason::kNoFloorCrossing);
  // Shallower than blind_hole_depth_m (0.2 m) but deeper than the slope
  // allowance (0.08 + 0.8 tan 5 deg = 0.15 m at 0.8 m), the bin is a hole
  // bin with no floor before it: left open.
  std::vector<Eigen::Vector3f> shallow;
  for (int k = 0; k < 100; ++k) {
    const float a = float(deg_to_rad(-10.0 + 0.2 * double(k)));
    for (int i = 0; i < 3; ++i) shallow.emplace_back(0.8f * std::cos(a), 0.8f * std::sin(a), -h - 0.18f);
  }
  for (float d = 0.3f; d < 3.0f; d += 0.2f) shallow.emplace_back(-d, 0.0f, -h);
  filter.process(shallow);
  CHECK(filter.stats().wall_bins == 0);
  CHECK(filter.stats().shallow_holes_ignored > 40);
  CHECK(filter.wall_reasons()[ahead] == WallReason::kShallowIgnored);
}

TEST_CASE("stair rule: parameters", "[pff][stair_rule]") {
  PffParams p;
  p.ground_slope_deg = 45.0f;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("ground_slope_deg"));
  p = {};
  p.ground_slope_deg = -1.0f;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("ground_slope_deg"));
  p = {};
  p.blind_hole_depth_m = 0.05f;  // shallower than hole_depth_m
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("blind_hole_depth_m"));
  p.blind_hole_depth_m = std::numeric_limits<float>::infinity();
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("blind_hole_depth_m"));
}
