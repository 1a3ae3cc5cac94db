// AMCL under the conditions that broke it on real CARMEN logs, simulated
// so each one is known exactly: fast turns in place with odometry as poor
// as the real logs' (yaw errors of several degrees per scan, a scan taken
// between two odometry messages), people blocking half the beams, and a
// global start on the first scan.
#include "travkit/localization/amcl.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "amcl_test_world.hpp"
#include "travkit/sim/paper000_scenes.hpp"

using travkit::LaserScan;
using travkit::Pose2;
using travkit::localization::Amcl;
using travkit::localization::AmclParams;
using travkit::localization::LocalizationState;
using travkit::mapping::OccupancyGrid;

namespace {

/// A route through the office with a turn in place of 90-270 deg at the end
/// of every leg, at 1.5 rad/s, sampled at the 10 Hz of the odometry.
std::vector<Pose2> route_with_spins(const OccupancyGrid& map, std::uint32_t seed) {
  const std::vector<Eigen::Vector2d> legs = amcl_test::random_route(map, {6.0, 3.2}, 40.0, 0.4, seed);
  travkit::localization::ParticleRng pick(seed);
  std::vector<Pose2> truth;
  constexpr double kStep = 0.05;  // [m] 0.5 m/s at 10 Hz
  constexpr double kTurn = 0.15;  // [rad] 1.5 rad/s at 10 Hz
  for (std::size_t leg = 0; leg + 1 < legs.size(); ++leg) {
    const Eigen::Vector2d a = legs[leg], b = legs[leg + 1];
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    if (!truth.empty()) {
      // Spin on the spot: an extra 0-1 full turns on top of the turn to the new heading.
      double yaw = truth.back().yaw;
      const double target = yaw + travkit::angle_difference(heading, yaw) +
                            (pick.uniform() < 0.5 ? 1.0 : -1.0) * pick.uniform(0.5, 1.0) * travkit::kPi<double>;
      const int steps = int(std::ceil(std::abs(target - yaw) / kTurn));
      for (int s = 1; s <= steps; ++s) truth.push_back({a.x(), a.y(), yaw + (target - yaw) * s / steps});
      yaw = target;
      const int back = int(std::ceil(std::abs(travkit::angle_difference(heading, yaw)) / kTurn));
      for (int s = 1; s <= back; ++s) {
        truth.push_back({a.x(), a.y(), yaw + travkit::angle_difference(heading, yaw) * s / back});
      }
    }
    const double length = (b - a).norm();
    const int steps = std::max(1, int(std::ceil(length / kStep)));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (double(s) / steps);
      truth.push_back({p.x(), p.y(), heading});
    }
  }
  return truth;
}

/// Odometry as poor as the real logs': per 10 Hz step 5 % of the
/// translation and 8 % of the rotation as random error, a 2 % scale error,
/// and during turns a slip of N(0, 3 deg) on one step in five.
class PoorOdometry {
 public:
  explicit PoorOdometry(std::uint64_t seed) : rng_(seed) {}
  Pose2 step(const Pose2& before, const Pose2& after) {
    const Pose2 inc = before.inverse() * after;
    const double t = std::hypot(inc.x, inc.y);
    const double scale = 1.02 + 0.05 * rng_.normal();
    double dyaw = inc.yaw * (1.0 + 0.08 * rng_.normal()) + t * travkit::deg_to_rad(1.0) * rng_.normal();
    if (std::abs(inc.yaw) > 0.05 && rng_.uniform() < 0.2) dyaw += travkit::deg_to_rad(3.0) * rng_.normal();
    pose_ = pose_ * Pose2{inc.x * scale, inc.y * scale, dyaw};
    return pose_;
  }
  [[nodiscard]] const Pose2& pose() const noexcept { return pose_; }

 private:
  travkit::localization::ParticleRng rng_;
  Pose2 pose_{-3.0, 7.0, -0.5};
};

}  // namespace

TEST_CASE("AMCL holds through 1.5 rad/s turns in place with real-log odometry and scan timing",
          "[localization][amcl][real-like]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const amcl_test::World world = amcl_test::scene_world(office.scene);
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const std::vector<Pose2> truth = route_with_spins(map, seed);
    Amcl amcl(map, AmclParams{}, seed);
    amcl.initialize(truth.front(), Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal());
    PoorOdometry odometry(seed);
    travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, seed + 1);
    LaserScan scan;
    std::size_t updates = 0, off = 0, spin_updates = 0, random_while_tracking = 0;
    double se = 0.0, sa = 0.0;
    Pose2 previous_odometry = odometry.pose();
    // One scan per 4 odometry messages (2.5 Hz), and each scan gets the
    // odometry message before it: up to 0.1 s, 8.6 deg of turn, stale.
    for (std::size_t k = 1; k < truth.size(); ++k) {
      const Pose2 latest = odometry.step(truth[k - 1], truth[k]);
      if (k % 4 != 0) {
        previous_odometry = latest;
        continue;
      }
      world.scan(truth[k], noise, scan);
      const Pose2 stale = previous_odometry;
      previous_odometry = latest;
      if (!amcl.update(stale, scan, Pose2{})) continue;
      ++updates;
      const Pose2 est = amcl.estimate().pose;
      const double d = std::hypot(est.x - truth[k].x, est.y - truth[k].y);
      const double a = travkit::angle_difference(est.yaw, truth[k].yaw);
      se += d * d;
      sa += a * a;
      off += d > 0.5 ? 1 : 0;
      const bool spinning = std::abs(travkit::angle_difference(truth[k].yaw, truth[k - 4].yaw)) > 0.3;
      spin_updates += spinning ? 1 : 0;
      if (d < 0.2) random_while_tracking += amcl.last_update().random_particles;
    }
    const double rms_m = std::sqrt(se / double(updates)), rms_deg = travkit::rad_to_deg(std::sqrt(sa / double(updates)));
    INFO("seed " << seed << ": " << updates << " updates (" << spin_updates << " while spinning), RMS " << rms_m
                 << " m, " << rms_deg << " deg, " << off << " more than 0.5 m off, " << random_while_tracking
                 << " random particles while within 0.2 m");
    REQUIRE(spin_updates > 20);
    CHECK(off == 0u);
    CHECK(rms_m <= 0.10);
    CHECK(rms_deg <= 3.0);
    CHECK(amcl.state() == LocalizationState::kConverged);
  }
}

TEST_CASE("AMCL draws no random particles while people block half the beams", "[localization][amcl][real-like]") {
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const amcl_test::World world = amcl_test::scene_world(office.scene);
  const std::vector<Pose2> truth =
      travkit::sim::sample_path(amcl_test::random_route(map, {6.0, 3.2}, 30.0, 0.4, 5), 0.1);
  const auto run = [&](double see_through_gate) {
    AmclParams params;
    params.recovery_see_through = see_through_gate;
    Amcl amcl(map, params, 5);
    amcl.initialize(truth.front(), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal());
    amcl_test::OdometrySim odometry(5);
    travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, 6);
    travkit::localization::ParticleRng crowd(7);
    LaserScan scan;
    std::size_t random_in_crowd = 0;
    double worst_in_crowd = 0.0;
    bool lost_in_crowd = false;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Pose2 odom = k == 0 ? odometry.pose() : odometry.step(truth[k - 1], truth[k]);
      world.scan(truth[k], noise, scan);
      // From 10 m on, people stand around the robot: every other beam ends
      // 0.4-1.2 m away, as half the beams did on the FHW museum log.
      const bool in_crowd = k > truth.size() / 3;
      if (in_crowd) {
        for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
          const float person = float(crowd.uniform(0.4, 1.2));
          if (b % 2 == 0 && !(person > scan.ranges[b])) scan.ranges[b] = person;
        }
      }
      if (!amcl.update(odom, scan, Pose2{})) continue;
      if (!in_crowd) continue;
      random_in_crowd += amcl.last_update().random_particles;
      lost_in_crowd = lost_in_crowd || amcl.state() == LocalizationState::kLost;
      const Pose2 est = amcl.estimate().pose;
      worst_in_crowd = std::max(worst_in_crowd, std::hypot(est.x - truth[k].x, est.y - truth[k].y));
    }
    struct Result {
      std::size_t random;
      double worst_m;
      bool lost;
    };
    return Result{random_in_crowd, worst_in_crowd, lost_in_crowd};
  };
  const auto gated = run(AmclParams{}.recovery_see_through);
  INFO("gated: " << gated.random << " random particles, worst " << gated.worst_m << " m");
  CHECK(gated.random == 0u);
  CHECK_FALSE(gated.lost);
  CHECK(gated.worst_m < 0.5);
  // Without the gate (the book's rule on the fit alone) the crowd's drop in
  // fit reads as being lost: random particles are drawn.
  const auto ungated = run(0.0);
  INFO("ungated: " << ungated.random << " random particles, worst " << ungated.worst_m << " m");
  CHECK(ungated.random > 0u);
}

TEST_CASE("AMCL's global start draws its first set from the first scan", "[localization][amcl][real-like]") {
  // With the default 5,000 particles over the 67 m^2 office (the global
  // test of test_amcl.cpp needs 50,000 for plain uniform starts), the first
  // scan alone should put the heaviest cluster on the truth.
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const amcl_test::World world = amcl_test::scene_world(office.scene);
  const amcl_test::Clearance clearance(map);
  const auto first_scan_hits = [&](std::size_t candidates) {
    int hits = 0;
    for (int trial = 0; trial < 10; ++trial) {
      travkit::localization::ParticleRng pick(500 + std::uint64_t(trial));
      Eigen::Vector2d start;
      do {
        start = {pick.uniform(0.0, 9.0), pick.uniform(0.0, 8.0)};
      } while (clearance.at(start.x(), start.y()) < 0.5);
      const Pose2 truth{start.x(), start.y(), pick.uniform(-3.1, 3.1)};
      AmclParams params;
      params.global_start_candidates = candidates;
      Amcl amcl(map, params, std::uint64_t(trial));
      amcl.initialize_global();
      travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, std::uint64_t(trial));
      LaserScan scan;
      world.scan(truth, noise, scan);
      REQUIRE(amcl.update(Pose2{}, scan, Pose2{}));
      const Pose2 est = amcl.estimate().pose;
      hits += std::hypot(est.x - truth.x, est.y - truth.y) < 0.5 &&
                      std::abs(travkit::angle_difference(est.yaw, truth.yaw)) < travkit::deg_to_rad(10.0)
                  ? 1
                  : 0;
    }
    return hits;
  };
  const int searched = first_scan_hits(AmclParams{}.global_start_candidates);
  const int uniform = first_scan_hits(1);
  INFO("first-scan estimate on the truth: " << searched << " of 10 searched, " << uniform << " of 10 uniform");
  CHECK(searched >= 8);
  CHECK(searched > uniform);
}

TEST_CASE("AMCL finds at once a 25 deg turn that the odometry did not report", "[localization][amcl][real-like]") {
  // Scans 0.3 m apart, as on a real log that kept one scan per 0.3-1 m; at
  // one of them the odometry reports 25 deg of turn that the robot did not
  // make (or, alike, misses one it did): the motion model's 2-4 deg of
  // spread cannot reach it, a second draw three times wider can.
  const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  const OccupancyGrid map = amcl_test::scene_map(office);
  const amcl_test::World world = amcl_test::scene_world(office.scene);
  const std::vector<Pose2> truth =
      travkit::sim::sample_path(amcl_test::random_route(map, {6.0, 3.2}, 12.0, 0.4, 3), 0.3);
  REQUIRE(truth.size() > 30);
  const std::size_t slip = 20;
  const auto run = [&](double retry_fit_ratio) {
    AmclParams params;
    params.retry_fit_ratio = retry_fit_ratio;
    Amcl amcl(map, params, 3);
    amcl.initialize(truth.front(), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal());
    travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.0}, 4);
    LaserScan scan;
    Pose2 odometry = truth.front();
    double error_at_slip_deg = 0.0;
    bool retried = false;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (k > 0) {
        Pose2 increment = truth[k - 1].inverse() * truth[k];
        if (k == slip) increment.yaw += travkit::deg_to_rad(25.0);
        odometry = odometry * increment;
      }
      world.scan(truth[k], noise, scan);
      amcl.force_update();
      REQUIRE(amcl.update(odometry, scan, Pose2{}));
      if (k == slip) {
        error_at_slip_deg = std::abs(travkit::rad_to_deg(travkit::angle_difference(amcl.estimate().pose.yaw, truth[k].yaw)));
        retried = amcl.last_update().motion_retried;
      }
    }
    struct Result {
      double error_deg;
      bool retried;
    };
    return Result{error_at_slip_deg, retried};
  };
  const auto with = run(AmclParams{}.retry_fit_ratio);
  const auto without = run(0.0);
  INFO("yaw error at the slip: " << with.error_deg << " deg with the second draw, " << without.error_deg << " without");
  CHECK(with.retried);
  CHECK(with.error_deg < 3.0);
  CHECK_FALSE(without.retried);
  CHECK(without.error_deg > 5.0);
}
