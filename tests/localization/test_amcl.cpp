#include "travkit/localization/amcl.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "amcl_test_world.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/sales_floor_scene.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::localization::Amcl;
using travkit::localization::AmclParams;
using travkit::localization::MotionModel;
using travkit::mapping::OccupancyGrid;

namespace {

AmclParams test_params(std::size_t max_particles) {
  AmclParams p;
  p.min_particles = 300;
  p.max_particles = max_particles;
  return p;
}

struct Errors {
  std::size_t updates = 0;
  double rms_m = 0.0, rms_deg = 0.0, max_m = 0.0;
  double odometry_error_m = 0.0;  ///< the odometry's own position error at the end
};

/// Drives `truth`, feeding AMCL the simulated odometry and scans; errors
/// of the estimate at every update.
Errors run(Amcl& amcl, const amcl_test::World& world, const std::vector<Pose2>& truth, std::uint64_t seed) {
  amcl_test::OdometrySim odometry(seed);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, seed + 1);
  LaserScan scan;
  Errors e;
  double se = 0.0, sa = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Pose2 odom = k == 0 ? odometry.pose() : odometry.step(truth[k - 1], truth[k]);
    world.scan(truth[k], noise, scan);
    if (!amcl.update(odom, scan, Pose2{})) continue;
    const Pose2 est = amcl.estimate().pose;
    const double d = std::hypot(est.x - truth[k].x, est.y - truth[k].y);
    const double a = travkit::angle_difference(est.yaw, truth[k].yaw);
    se += d * d;
    sa += a * a;
    e.max_m = std::max(e.max_m, d);
    ++e.updates;
  }
  e.rms_m = std::sqrt(se / double(e.updates));
  e.rms_deg = travkit::rad_to_deg(std::sqrt(sa / double(e.updates)));
  return e;
}

/// The odometry's position error after the route, in the frame of its first pose.
double odometry_drift(const std::vector<Pose2>& truth, std::uint64_t seed) {
  amcl_test::OdometrySim odometry(seed);
  const Pose2 first = odometry.pose();
  for (std::size_t k = 1; k < truth.size(); ++k) odometry.step(truth[k - 1], truth[k]);
  const Pose2 rel_odom = first.inverse() * odometry.pose(), rel_truth = truth.front().inverse() * truth.back();
  return std::hypot(rel_odom.x - rel_truth.x, rel_odom.y - rel_truth.y);
}

Errors track(const OccupancyGrid& map, const amcl_test::World& world, const Eigen::Vector2d& start,
             std::uint32_t seed, MotionModel model = MotionModel::kDifferential, bool keep_heading = false) {
  const std::vector<Eigen::Vector2d> route = amcl_test::random_route(map, start, 100.0, 0.4, seed);
  REQUIRE(travkit::sim::path_length(route) >= 100.0);
  std::vector<Pose2> truth = travkit::sim::sample_path(route, 0.1);
  if (keep_heading) {
    for (Pose2& p : truth) p.yaw = 0.3;  // a holonomic base strafing along the route
  }
  AmclParams params = test_params(2000);
  params.motion_model = model;
  Amcl amcl(map, params, seed);
  amcl.initialize(truth.front(), Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal());
  Errors e = run(amcl, world, truth, seed);
  e.odometry_error_m = odometry_drift(truth, seed);
  return e;
}

/// What tracking a 100 m route means: the estimate stays within 10 cm and
/// 3 deg RMS over more than 400 updates, where the odometry alone is lost.
void require_tracked(const Errors& e) {
  INFO("updates " << e.updates << ", RMS " << e.rms_m << " m " << e.rms_deg << " deg, max " << e.max_m
                  << " m; odometry alone ends " << e.odometry_error_m << " m off");
  CHECK(e.odometry_error_m > 1.0);  // the odometry alone would be lost
  REQUIRE(e.updates > 400);
  REQUIRE(e.rms_m <= 0.10);
  REQUIRE(e.rms_deg <= 3.0);
}

}  // namespace

TEST_CASE("AMCL tracks a 100 m route in the office scene", "[localization][amcl]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  require_tracked(track(map, amcl_test::scene_world(office.scene), {6.0, 3.2}, 1));
}

TEST_CASE("AMCL tracks a 100 m route on the sales floor", "[localization][amcl]") {
  const travkit::sim::SceneWithInfo sales = travkit::sim::sales_floor_scene();
  const OccupancyGrid map = amcl_test::scene_map(sales);
  require_tracked(track(map, amcl_test::scene_world(sales.scene), {1.0, 6.0}, 2));
}

TEST_CASE("AMCL tracks a 100 m route on the real Willow Garage map", "[localization][amcl]") {
  const OccupancyGrid map = amcl_test::willow_map();
  require_tracked(track(map, amcl_test::grid_world(map), {9.0, 30.0}, 3));
}

TEST_CASE("AMCL with the omnidirectional model tracks a strafing base", "[localization][amcl]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const Errors e = track(map, amcl_test::scene_world(office.scene), {6.0, 3.2}, 4, MotionModel::kOmni, true);
  INFO("updates " << e.updates << ", RMS " << e.rms_m << " m " << e.rms_deg << " deg, max " << e.max_m << " m");
  REQUIRE(e.rms_m <= 0.10);
  REQUIRE(e.rms_deg <= 3.0);
}

TEST_CASE("AMCL global localisation converges in 50 seeded office trials", "[localization][amcl]") {
  // The office is a rectangle whose furniture is sparse at the LiDAR's
  // height, so the pose turned by 180 deg about the room's centre fits the
  // walls nearly as well as the truth does at first sight: the particles
  // must be dense enough (50,000 over 67 m^2, 25 m LiDAR) for some to start
  // near the truth, or the filter settles in the mirror image, where
  // augmented MCL cannot see that it is wrong (w_slow was learnt while the
  // particles were spread).
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const amcl_test::World world = amcl_test::scene_world(office.scene);
  const amcl_test::Clearance clearance(map);
  constexpr double kDrive = 8.0;
  int converged = 0;
  double drive_to_converge = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    travkit::localization::ParticleRng pick(1000 + std::uint64_t(trial));
    std::vector<Eigen::Vector2d> route;
    do {  // a start with room around it and a route of the full length from it
      Eigen::Vector2d start;
      do {
        start = {pick.uniform(0.0, 9.0), pick.uniform(0.0, 8.0)};
      } while (clearance.at(start.x(), start.y()) < 0.5);
      route = amcl_test::random_route(map, start, kDrive, 0.4, std::uint32_t(trial + 1));
    } while (travkit::sim::path_length(route) < kDrive);
    const std::vector<Pose2> truth = travkit::sim::sample_path(route, 0.1);
    Amcl amcl(map, test_params(50000), std::uint64_t(trial));
    amcl.initialize_global();
    REQUIRE(amcl.particles().size() == 50000);
    amcl_test::OdometrySim odometry(std::uint64_t(trial) + 7);
    travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, std::uint64_t(trial) + 9);
    LaserScan scan;
    double driven = 0.0, good_since = -1.0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Pose2 odom = k == 0 ? odometry.pose() : odometry.step(truth[k - 1], truth[k]);
      if (k > 0) driven += std::hypot(truth[k].x - truth[k - 1].x, truth[k].y - truth[k - 1].y);
      world.scan(truth[k], noise, scan);
      if (!amcl.update(odom, scan, Pose2{})) continue;
      const Pose2 est = amcl.estimate().pose;
      const bool good = std::hypot(est.x - truth[k].x, est.y - truth[k].y) < 0.2 &&
                        std::abs(travkit::angle_difference(est.yaw, truth[k].yaw)) < travkit::deg_to_rad(5.0);
      if (!good) good_since = -1.0;
      if (good && good_since < 0.0) good_since = driven;
    }
    // Converged: within 0.2 m and 5 deg at every update of the last 3 m.
    if (good_since >= 0.0 && good_since <= kDrive - 3.0) {
      ++converged;
      drive_to_converge += good_since;
    }
  }
  INFO(converged << " of 50 converged, after " << drive_to_converge / converged << " m on average");
  REQUIRE(converged >= 48);  // 95%
}

TEST_CASE("AMCL recovers from a kidnapping", "[localization][amcl]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const amcl_test::World world = amcl_test::scene_world(office.scene);
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    // 20 m of tracking, then the robot is carried to another place and
    // drives on; its odometry notices nothing.
    const auto before = travkit::sim::sample_path(amcl_test::random_route(map, {6.0, 3.2}, 20.0, 0.4, seed), 0.1);
    const auto after = travkit::sim::sample_path(amcl_test::random_route(map, {2.0, 4.5}, 30.0, 0.4, seed + 100), 0.1);
    Amcl amcl(map, test_params(10000), seed);
    amcl.initialize(before.front(), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal());
    amcl_test::OdometrySim odometry(seed);
    travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, seed);
    LaserScan scan;
    std::size_t random_particles = 0;
    double driven_after = 0.0, good_since = -1.0;
    bool tracked_before = true;
    const std::size_t n = before.size() + after.size();
    for (std::size_t k = 0; k < n; ++k) {
      const bool kidnapped = k >= before.size();
      const Pose2& truth = kidnapped ? after[k - before.size()] : before[k];
      Pose2 odom = odometry.pose();
      if (k > 0 && k != before.size()) odom = odometry.step(kidnapped ? after[k - before.size() - 1] : before[k - 1], truth);
      if (k > before.size()) {
        const Pose2& prev = after[k - before.size() - 1];
        driven_after += std::hypot(truth.x - prev.x, truth.y - prev.y);
      }
      world.scan(truth, noise, scan);
      if (k == before.size()) amcl.force_update();  // the kidnapping shows in the first scan
      if (!amcl.update(odom, scan, Pose2{})) continue;
      const Pose2 est = amcl.estimate().pose;
      const bool good = std::hypot(est.x - truth.x, est.y - truth.y) < 0.2 &&
                        std::abs(travkit::angle_difference(est.yaw, truth.yaw)) < travkit::deg_to_rad(5.0);
      if (!kidnapped) {
        tracked_before = tracked_before && good;
        continue;
      }
      random_particles += amcl.last_update().random_particles;
      if (!good) good_since = -1.0;
      if (good && good_since < 0.0) good_since = driven_after;
    }
    INFO("seed " << seed << ": recovered after " << good_since << " m, " << random_particles << " random particles");
    REQUIRE(tracked_before);
    REQUIRE(random_particles > 0);  // augmented MCL injected them
    REQUIRE(good_since >= 0.0);     // good from there to the end ...
    REQUIRE(good_since <= 15.0);    // ... within 15 m of the kidnapping
  }
}

TEST_CASE("AMCL update thresholds, initialisation and the particle set", "[localization][amcl]") {
  OccupancyGrid map(60, 40, 0.1);
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 60; ++i) {
      const bool wall = i == 0 || j == 0 || i == 59 || j == 39 || (i == 20 && j < 25);
      map.set_probability(i, j, wall ? 1.0f : 0.0f);
    }
  }
  AmclParams params = test_params(1000);
  Amcl amcl(map, params, 5);
  LaserScan scan = travkit::sensors::make_empty_scan(amcl_test::lidar());
  for (std::size_t k = 0; k < scan.ranges.size(); k += 2) scan.ranges[k] = 1.0f;
  REQUIRE_FALSE(amcl.update(Pose2{}, scan, Pose2{}));  // not initialised
  REQUIRE_THROWS_AS(amcl.initialize(Pose2{}, -Eigen::Matrix3d::Identity()), travkit::Error);
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.5;
  REQUIRE_THROWS_AS(amcl.initialize(Pose2{}, asymmetric), travkit::Error);
  REQUIRE_THROWS_AS(amcl.initialize(Pose2{std::nan(""), 0.0, 0.0}, Eigen::Matrix3d::Identity()), travkit::Error);

  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.diagonal() << 0.04, 0.01, 0.02;
  cov(0, 1) = cov(1, 0) = 0.01;
  amcl.initialize(Pose2{3.0, 2.0, 3.0}, cov);
  REQUIRE(amcl.particles().size() == 1000);
  REQUIRE(amcl.estimate().pose.x == Approx(3.0).margin(0.03));
  REQUIRE(std::abs(travkit::angle_difference(amcl.estimate().pose.yaw, 3.0)) < 0.03);  // across the +-pi seam
  REQUIRE(amcl.estimate().covariance(0, 0) == Approx(0.04).epsilon(0.15));
  REQUIRE(amcl.estimate().covariance(0, 1) == Approx(0.01).epsilon(0.25));
  REQUIRE(amcl.estimate().covariance(2, 2) == Approx(0.02).epsilon(0.15));

  const Pose2 odom0{1.0, 1.0, 0.0};
  scan.stamp = 12.5;
  REQUIRE(amcl.update(odom0, scan, Pose2{}));  // the first update after initialising always runs
  REQUIRE(amcl.estimate().stamp == 12.5);
  REQUIRE(amcl.last_update().beams_used == 30);  // 60 selected, every other one a hit
  REQUIRE_FALSE(amcl.update({1.1, 1.0, 0.0}, scan, Pose2{}));   // 0.1 m < 0.2 m
  REQUIRE_FALSE(amcl.update({1.1, 1.0, 0.25}, scan, Pose2{}));  // 0.25 rad < 0.3 rad
  REQUIRE(amcl.update({1.1, 1.0, 0.35}, scan, Pose2{}));         // 0.35 rad
  REQUIRE(amcl.update({1.1, 1.25, 0.35}, scan, Pose2{}));        // 0.25 m
  amcl.force_update();
  REQUIRE(amcl.update({1.1, 1.25, 0.35}, scan, Pose2{}));
  double total = 0.0;
  for (const auto& p : amcl.particles()) total += p.weight;
  REQUIRE(total == Approx(1.0));
  REQUIRE(amcl.particles().size() >= params.min_particles);
  REQUIRE(amcl.particles().size() <= params.max_particles);

  // Global: every particle on a free cell.
  amcl.initialize_global();
  REQUIRE(amcl.particles().size() == 1000);
  for (const auto& p : amcl.particles()) {
    const auto c = map.world_to_cell(p.pose.x, p.pose.y);
    REQUIRE(c);
    REQUIRE(map.state(c->x(), c->y()) == travkit::mapping::CellState::kFree);
  }
  OccupancyGrid unknown(10, 10, 0.1);
  Amcl blind(unknown, params, 1);
  REQUIRE(blind.free_cell_count() == 0);
  REQUIRE_THROWS_AS(blind.initialize_global(), travkit::Error);
}
