// AMCL's per-call data contract: NaN or infinite odometry, a broken scan
// header or sensor pose is skipped with a status saying so, the particles
// stay finite, and the next good input carries on tracking.
#include "travkit/localization/amcl.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "amcl_test_world.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::localization::Amcl;
using travkit::localization::AmclParams;
using travkit::localization::AmclStatus;
using travkit::mapping::OccupancyGrid;

namespace {

// A 6 m x 4 m room with an L-shaped partition, so a scan fixes the pose.
OccupancyGrid partitioned_room() {
  OccupancyGrid map(120, 80, 0.05);
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      const bool wall = i == 0 || j == 0 || i == 119 || j == 79 || (i == 40 && j < 50) || (j == 50 && i >= 40 && i < 70);
      map.set_probability(i, j, wall ? 1.0f : 0.0f);
    }
  }
  return map;
}

// A small particle set: these tests are about statuses, not accuracy.
AmclParams small_set(std::size_t max_particles) {
  AmclParams params;
  params.min_particles = 300;
  params.max_particles = max_particles;
  return params;
}

bool finite_particles(const Amcl& amcl) {
  for (const auto& p : amcl.particles()) {
    if (!travkit::is_finite(p.pose) || !std::isfinite(p.weight)) return false;
  }
  return travkit::is_finite(amcl.estimate().pose) && amcl.estimate().covariance.allFinite();
}

}  // namespace

TEST_CASE("AMCL skips non-finite odometry with a status and keeps tracking", "[localization][amcl][contract]") {
  const OccupancyGrid map = partitioned_room();
  const AmclParams params = small_set(2000);
  Amcl amcl(map, params, 3);
  REQUIRE_FALSE(amcl.update(Pose2{}, LaserScan{}, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kNotInitialized);

  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.diagonal() << 0.01, 0.01, 0.005;
  Pose2 truth{1.0, 1.0, 0.3};
  amcl.initialize(truth, cov);
  const amcl_test::World world = amcl_test::grid_world(map);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.01, 0.0, 0.0}, 9);
  LaserScan scan;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::size_t rejected = 0;
  for (int k = 0; k < 60; ++k) {
    truth = truth * Pose2{0.05, 0.0, 0.02};  // odometry = truth in this test
    world.scan(truth, noise, scan);
    scan.stamp = 0.1 * k;
    if (k == 20 || k == 21 || k == 40) {
      // Three bad odometry lines, as a real log had them.
      const Pose2 bad = k == 20 ? Pose2{nan, truth.y, truth.yaw} : k == 21 ? Pose2{truth.x, inf, truth.yaw}
                                                                          : Pose2{truth.x, truth.y, nan};
      CHECK_FALSE(amcl.update(bad, scan, Pose2{}));
      CHECK(amcl.last_status() == AmclStatus::kOdometryRejected);
      ++rejected;
      continue;
    }
    amcl.update(truth, scan, Pose2{});
    CHECK(amcl.last_status() != AmclStatus::kOdometryRejected);
    REQUIRE(finite_particles(amcl));
  }
  CHECK(amcl.rejected_updates() == rejected);
  // Still tracking after the bad lines, not dead and not jumped.
  CHECK(std::hypot(amcl.estimate().pose.x - truth.x, amcl.estimate().pose.y - truth.y) < 0.15);
  CHECK(amcl.state() == travkit::localization::LocalizationState::kConverged);
  CHECK(amcl.last_update().cluster_weight >= params.converged_cluster_weight);
  CHECK(std::string(travkit::localization::to_string(AmclStatus::kOdometryRejected)).find("odometry") !=
        std::string::npos);
}

TEST_CASE("AMCL skips a broken scan header or sensor pose with a status", "[localization][amcl][contract]") {
  const OccupancyGrid map = partitioned_room();
  const AmclParams params = small_set(1000);
  Amcl amcl(map, params, 5);
  amcl.initialize(Pose2{1.0, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01);
  const amcl_test::World world = amcl_test::grid_world(map);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{}, 1);
  LaserScan scan;
  world.scan(Pose2{1.0, 1.0, 0.0}, noise, scan);

  LaserScan broken = scan;
  broken.range_max = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(amcl.update(Pose2{}, broken, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kScanRejected);
  broken = scan;
  broken.angle_increment = std::numeric_limits<float>::infinity();
  CHECK_FALSE(amcl.update(Pose2{}, broken, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kScanRejected);
  CHECK_FALSE(amcl.update(Pose2{}, scan, Pose2{0.0, std::nan(""), 0.0}));
  CHECK(amcl.last_status() == AmclStatus::kScanRejected);
  CHECK(amcl.rejected_updates() == 3u);

  // Finite poses whose increment overflows are refused too.
  CHECK(amcl.update(Pose2{1e308, 0.0, 0.0}, scan, Pose2{}));  // the first pose only anchors odometry
  CHECK_FALSE(amcl.update(Pose2{-1e308, 0.0, 0.0}, scan, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kOdometryRejected);
  REQUIRE(finite_particles(amcl));

  // A scan with no usable beam moves the particles only.
  LaserScan empty = scan;
  for (float& r : empty.ranges) r = std::numeric_limits<float>::infinity();
  amcl.force_update();
  CHECK(amcl.update(Pose2{1e308, 0.0, 0.0}, empty, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kMotionOnly);
  CHECK_FALSE(amcl.update(Pose2{1e308, 0.0, 0.0}, scan, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kBelowMotionThreshold);
}

TEST_CASE("KLD bins take poses far off any map without overflow", "[localization][amcl][contract]") {
  travkit::localization::KldBins bins(64, 0.5, 0.2);
  CHECK(bins.add(Pose2{1e300, -1e300, 0.0}));
  CHECK_FALSE(bins.add(Pose2{1e300, -1e300, 0.0}));
  CHECK(bins.add(Pose2{std::nan(""), 0.0, 0.0}));
}

TEST_CASE("AMCL re-anchors after an odometry jump and refuses a start far off the map", "[localization][amcl][contract]") {
  const OccupancyGrid map = partitioned_room();
  const AmclParams params = small_set(1000);
  Amcl amcl(map, params, 8);
  CHECK_THROWS_WITH(amcl.initialize(Pose2{1e248, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01),
                    Catch::Contains("off the map"));
  CHECK_THROWS_WITH(amcl.initialize(Pose2{1.0, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 1e300),
                    Catch::Contains("covariance"));
  amcl.initialize(Pose2{1.0, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01);
  const amcl_test::World world = amcl_test::grid_world(map);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{}, 2);
  LaserScan scan;
  world.scan(Pose2{1.0, 1.0, 0.0}, noise, scan);
  CHECK(amcl.update(Pose2{}, scan, Pose2{}));
  // A finite but absurd odometry reading (a reset, a corrupt line): rejected, particles kept.
  const std::vector<travkit::localization::Particle> before = amcl.particles();
  CHECK_FALSE(amcl.update(Pose2{1e200, 0.0, 0.0}, scan, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kOdometryJump);
  CHECK(amcl.particles().size() == before.size());
  CHECK(amcl.particles()[0].pose.x == before[0].pose.x);
  // Re-anchored there: the next small step is motion again, and the estimate stays finite.
  CHECK(amcl.update(Pose2{1e200, 0.0, 0.0} * Pose2{0.0, 0.0, 0.6}, scan, Pose2{}));
  REQUIRE(finite_particles(amcl));
  CHECK(std::hypot(amcl.estimate().pose.x - 1.0, amcl.estimate().pose.y - 1.0) < 0.3);
  AmclParams bad = params;
  bad.max_odometry_step_m = 0.1;  // below update_min_distance_m
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("max_odometry_step_m"));
}

TEST_CASE("AMCL skips a scan stamped before the last one, takes other beam counts, copes with no free cell",
          "[localization][amcl][contract]") {
  const OccupancyGrid map = partitioned_room();
  Amcl amcl(map, small_set(1000), 11);
  Pose2 truth{1.0, 1.0, 0.0};
  amcl.initialize(truth, Eigen::Matrix3d::Identity() * 0.01);
  const amcl_test::World world = amcl_test::grid_world(map);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{}, 2);
  LaserScan scan;
  world.scan(truth, noise, scan);
  scan.stamp = 10.0;
  REQUIRE(amcl.update(truth, scan, Pose2{}));
  truth = truth * Pose2{0.3, 0.0, 0.0};
  world.scan(truth, noise, scan);
  scan.stamp = 9.0;  // older than the last scan used
  CHECK_FALSE(amcl.update(truth, scan, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kScanOutOfOrder);
  CHECK(amcl.rejected_updates() == 1u);
  // Half the beams, same span: used, the end points re-selected.
  LaserScan half = scan;
  half.stamp = 11.0;
  half.ranges.resize(scan.ranges.size() / 2);
  for (std::size_t k = 0; k < half.ranges.size(); ++k) half.ranges[k] = scan.ranges[2 * k];
  half.angle_increment = 2.0f * scan.angle_increment;
  half.angle_max = half.angle_min + half.angle_increment * float(half.ranges.size() - 1);
  CHECK(amcl.update(truth, half, Pose2{}));
  CHECK(amcl.last_status() == AmclStatus::kUpdated);
  CHECK(std::hypot(amcl.estimate().pose.x - truth.x, amcl.estimate().pose.y - truth.y) < 0.2);
  REQUIRE(finite_particles(amcl));

  // A map with no free cell: a global start is refused, a local one
  // runs, and recovery has nothing to draw from instead of reading past
  // an empty list.
  OccupancyGrid walls(40, 40, 0.05);
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 40; ++i) walls.set_probability(i, j, 1.0f);
  }
  AmclParams eager = small_set(500);
  eager.recovery_min_p = 0.0;
  Amcl blocked(walls, eager, 1);
  CHECK(blocked.free_cell_count() == 0u);
  CHECK_THROWS_WITH(blocked.initialize_global(), Catch::Contains("no free cell"));
  blocked.initialize(Pose2{1.0, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01);
  for (int k = 0; k < 5; ++k) {
    LaserScan far = scan;
    far.stamp = 20.0 + k;
    blocked.force_update();
    blocked.update(Pose2{0.1 * k, 0.0, 0.0}, far, Pose2{});
    CHECK(blocked.last_update().random_particles == 0u);
  }
  REQUIRE(finite_particles(blocked));

  // An empty map (a nav_msgs/OccupancyGrid of 0 x 0 cells) is refused by name.
  const travkit::RosGridView empty{};
  CHECK_THROWS_WITH(Amcl(empty, small_set(500), 1), Catch::Contains("grid size 0 x 0"));
}
