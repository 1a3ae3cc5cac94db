// Long-run soak of Amcl: a robot drives a closed loop round the simulated
// sales floor for 100,000 filter updates (--updates N; --quick: 2,000) with
// noisy odometry and a noisy 360-beam LiDAR, and every 20,000 updates
// (--event-every N) it is either kidnapped (carried a third of the loop on;
// its odometry notices nothing) or its odometry jumps (a wheel slip the
// filter cannot tell from motion). Every update is checked for a particle
// count outside [min_particles, max_particles], a non-finite pose,
// covariance or particle, heap allocations (Amcl's class comment promises
// none once the first scan has sized the end-point buffer) and the pose
// error; resident memory is sampled throughout. The robot leaves its dock,
// whose housing hides the rear 200 deg of the first scan: that scan has
// few hits, which once left the end-point buffer too small for the next.
//
//   soak_amcl [--quick] [--updates N] [--event-every N] [--warmup N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "soak_report.hpp"
#include "travkit/core/angles.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/distance_transform.hpp"
#include "travkit/localization/particle_rng.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/path.hpp"
#include "travkit/sim/sales_floor_scene.hpp"

namespace {

namespace loc = travkit::localization;
using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;

constexpr double kStepM = 0.1;                             // [m] driven between scans
constexpr double kTurnStepRad = travkit::deg_to_rad(10.0);  // [rad] turned in place between scans
constexpr double kLidarHeightM = 0.25;
// Error bounds of a good estimate. The start, a kidnapping or a slip is
// settled once the estimate is this good for kSettleUpdates updates in a
// row (about 5 m of driving); until then its updates are not tracking.
constexpr double kGoodErrorM = 0.2;
constexpr double kGoodErrorDeg = 5.0;
constexpr std::size_t kSettleUpdates = 50;
// A kidnapped or slipped robot must be found again within this many
// updates (100 m of driving; the 100k run's worst was 389): the office
// test allows 15 m, but the sales floor is 3x larger and its random
// particles are that much sparser.
constexpr std::size_t kRecoveryBudget = 1000;
// Tracking bounds (outside the recovery windows). The 100k run's worst
// was 0.057 m and 0.52 deg (median 0.012 m, 0.08 deg): the bounds leave
// room for 4-6x that, yet a filter that has slipped into a wrong pose or
// lost the robot in a turn is off by far more (the floor's look-alike
// places are metres apart).
constexpr double kTrackingBoundM = 0.25;
constexpr double kTrackingBoundDeg = 3.0;
constexpr long kRssGrowthLimitKib = 1024;
constexpr float kDockHousingM = 0.05f;  // [m] below the LiDAR's range_min: "too close"

// The map a 2D LiDAR at 0.25 m would build: the scene's ground truth over
// the floor and its walls, 5 cm cells, as the AMCL bench and tests make it.
OccupancyGrid known_map(const travkit::sim::SceneWithInfo& s) {
  return travkit::sim::lidar_truth_map(s.scene, s.area, kLidarHeightM);
}

// A closed loop through the sales floor: along the south wall, up the east
// side past the island rack, west under the dress racks and the north
// shelf, down the west wall, then round the clothes racks and back.
std::vector<Eigen::Vector2d> loop_waypoints() {
  return {{1.2, 1.2},  {13.0, 1.9}, {16.2, 3.2}, {15.8, 8.3}, {12.5, 7.7}, {10.0, 8.4}, {8.0, 10.6},
          {2.0, 10.6}, {1.2, 8.5},  {1.2, 4.6},  {4.8, 4.6},  {5.0, 1.9},  {1.2, 1.2}};
}

// One lap as the robot's poses at its scans: straight legs every kStepM,
// and at each corner (the start's included, where the lap closes) a turn
// in place in steps of at most kTurnStepRad, as a differential drive turns.
// The last pose of the lap leads back into the first.
std::vector<Pose2> lap_poses(const std::vector<Eigen::Vector2d>& loop) {
  std::vector<Pose2> legs = travkit::sim::sample_path(loop, kStepM);
  legs.pop_back();  // the loop's end is its start again
  std::vector<Pose2> lap;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const Pose2& before = legs[(k + legs.size() - 1) % legs.size()];
    const double turn = travkit::angle_difference(legs[k].yaw, before.yaw);
    const int pieces = static_cast<int>(std::ceil(std::abs(turn) / kTurnStepRad));
    for (int q = 1; q < pieces; ++q) {  // the last piece is legs[k] itself
      lap.push_back({before.x, before.y, travkit::wrap_to_pi(before.yaw + turn * double(q) / double(pieces))});
    }
    lap.push_back(legs[k]);
  }
  return lap;
}

// Smallest distance [m] from the loop (sampled every 5 cm) to a cell that
// is not free, capped at 2 m: the route must stay clear of the furniture.
double loop_clearance(const OccupancyGrid& map, const std::vector<Eigen::Vector2d>& loop) {
  loc::DistanceTransform dt;
  dt.compute(map.width(), map.height(), static_cast<int>(2.0 / map.resolution()),
             [&map](int i, int j) { return map.state(i, j) != CellState::kFree; });
  double best = 2.0;
  for (std::size_t k = 1; k < loop.size(); ++k) {
    const Eigen::Vector2d a = loop[k - 1], d = loop[k] - a;
    const int n = std::max(1, static_cast<int>(d.norm() / 0.05));
    for (int s = 0; s <= n; ++s) {
      const Eigen::Vector2d p = a + d * (double(s) / double(n));
      const auto c = map.world_to_cell(p.x(), p.y());
      if (!c) return 0.0;
      best = std::min(best, std::sqrt(double(dt.squared(c->x(), c->y()))) * map.resolution());
    }
  }
  return best;
}

// Wheel odometry with a 1% scale error, 0.5 deg/m of heading drift, and
// random errors of 2% of each step's translation and rotation plus
// 1 deg/m of heading: each true increment is perturbed and chained onto
// the last reading, in an odometry frame that is not the map frame.
class WheelOdometry {
 public:
  explicit WheelOdometry(std::uint64_t seed) : rng_(seed) {}
  const Pose2& step(const Pose2& truth_before, const Pose2& truth_after) {
    const Pose2 inc = truth_before.inverse() * truth_after;
    const double moved = std::hypot(inc.x, inc.y);
    const double scale = 1.01 + 0.02 * rng_.normal();
    const double turn = inc.yaw * (1.0 + 0.02 * rng_.normal()) +
                        moved * (travkit::deg_to_rad(0.5) + travkit::deg_to_rad(1.0) * rng_.normal());
    reading_ = reading_ * Pose2{scale * inc.x, scale * inc.y, turn};
    return reading_;
  }
  /// A slip: the reading moves by `jump` (in its own frame) while the robot does not.
  void slip(const Pose2& jump) { reading_ = reading_ * jump; }
  [[nodiscard]] const Pose2& reading() const noexcept { return reading_; }

 private:
  loc::ParticleRng rng_;
  Pose2 reading_{-3.0, 7.0, 2.0};
};

// The q-quantile (0..1) of `v` by nth_element (v is reordered).
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::size_t>(q * double(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

bool finite_pose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

// What sets the filter a task: the start (a known pose, its covariance
// still to shrink), a kidnapping or an odometry slip.
enum class Trigger { kStart, kKidnap, kSlip };

const char* name(Trigger t) {
  return t == Trigger::kStart ? "start" : t == Trigger::kKidnap ? "kidnapping" : "odometry slip";
}

// What one trigger did to the filter until it settled again.
struct Event {
  Trigger trigger = Trigger::kStart;
  std::size_t at_update = 0;  // updates done before it
  double error_m = 0.0;       // position error at the first update after it
  std::size_t settled = 0;    // updates until the first of kSettleUpdates good ones in a row
  std::size_t streak = 0;     // good updates in a row so far
  std::size_t random_particles = 0;
  std::size_t most_particles = 0;
  bool closed = false;  // settled: later updates count as tracking
};

std::string format(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  soak::Options options(argc, argv, "soak_amcl");
  const auto target = static_cast<std::size_t>(options.count("updates", 100000, 2000));
  const auto event_every = static_cast<std::size_t>(options.count("event-every", 20000, 500));
  const auto warmup = static_cast<std::size_t>(options.count("warmup", 1000, 200));
  options.finish();
  soak::Verdict verdict("soak_amcl");

  const travkit::sim::SceneWithInfo floor = travkit::sim::sales_floor_scene();
  const OccupancyGrid map = known_map(floor);
  const std::vector<Eigen::Vector2d> loop = loop_waypoints();
  const std::vector<Pose2> route = lap_poses(loop);
  verdict.figure("loop length [m]", format(travkit::sim::path_length(loop), 1));
  const double clearance_m = loop_clearance(map, loop);
  verdict.figure("loop clearance [m]", format(clearance_m, 2));

  // Defaults but the update distance, below the 0.1 m step: every driving
  // step updates, a turn in place every third step (10 deg steps, 30 deg
  // threshold). Updates are counted from update()'s result.
  loc::AmclParams params;
  params.update_min_distance_m = 0.05;
  loc::Amcl amcl(map, params, 42);
  verdict.figure("particles allowed", std::to_string(params.min_particles) + ".." + std::to_string(params.max_particles));
  verdict.figure("beams per update", params.likelihood.max_beams);

  travkit::sensors::Lidar2dParams lidar;  // 360 beams, 1 deg
  lidar.range_max_m = 25.0f;
  lidar.mount_height_m = float(kLidarHeightM);
  travkit::sim::NoiseSource noise(travkit::sim::RangeNoise{true, 0.02, 0.0, 0.005}, 7);
  WheelOdometry odometry(11);
  travkit::LaserScan scan;

  std::size_t at = 0;  // index into route
  Pose2 truth = route[at];
  amcl.initialize(truth, Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal());

  // Pre-filled, so filling them during the run does not show as growth.
  std::vector<double> tracking_error_m(target, 0.0), tracking_error_deg(target, 0.0);
  std::size_t tracked = 0;
  std::vector<Event> events(1);  // the start
  events.reserve(target / event_every + 2);

  soak::ResidentTracker rss;
  std::size_t updates = 0, steps = 0, fewest = std::numeric_limits<std::size_t>::max(), most = 0;
  std::size_t out_of_bounds = 0, non_finite = 0, warm_updates = 0, tracking_at_max = 0, tracking_random = 0;
  long long first_allocations = 0, later_allocations = 0, warm_allocations = 0, warm_allocating_updates = 0;
  double warm_seconds = 0.0, max_update_us = 0.0, warm_particle_sum = 0.0;
  const std::size_t step_limit = 2 * target + 100;
  while (updates < target && steps < step_limit) {
    ++steps;
    const std::size_t next = (at + 1) % route.size();
    odometry.step(truth, route[next]);
    at = next;
    if (updates > 0 && updates % event_every == 0 && events.back().at_update != updates) {
      Event e;
      e.trigger = events.size() % 2 == 1 ? Trigger::kKidnap : Trigger::kSlip;
      e.at_update = updates;
      if (e.trigger == Trigger::kKidnap) {
        at = (at + route.size() / 3) % route.size();
      } else {
        odometry.slip({0.8, -0.4, travkit::deg_to_rad(25.0)});
      }
      events.push_back(e);
    }
    truth = route[at];
    travkit::sim::simulate_scan(floor.scene, truth, lidar, &noise, scan);
    if (updates == 0) {  // still docked
      for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
        if (std::abs(scan.angle(b)) > travkit::deg_to_rad(80.0f)) scan.ranges[b] = kDockHousingM;
      }
    }

    const travkit_testing::AllocationWindow allocations;
    const auto t0 = std::chrono::steady_clock::now();
    const bool ran = amcl.update(odometry.reading(), scan, Pose2{});
    const auto t1 = std::chrono::steady_clock::now();
    const long long allocated = allocations.count();
    if (!ran) continue;
    ++updates;
    (updates == 1 ? first_allocations : later_allocations) += allocated;

    const bool warm = updates > warmup;
    if (updates == warmup) rss.mark_warm();
    if (warm) {
      const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
      warm_seconds += 1e-6 * us;
      max_update_us = std::max(max_update_us, us);
      warm_allocations += allocated;
      warm_allocating_updates += allocated > 0 ? 1 : 0;
      warm_particle_sum += double(amcl.particles().size());
      ++warm_updates;
      if (updates % 100 == 0) rss.sample();
    }

    const std::size_t n = amcl.particles().size();
    fewest = std::min(fewest, n);
    most = std::max(most, n);
    if (n < params.min_particles || n > params.max_particles) ++out_of_bounds;
    const loc::Pose2Estimate& est = amcl.estimate();
    bool finite = finite_pose(est.pose) && est.covariance.allFinite();
    for (const loc::Particle& p : amcl.particles()) finite = finite && finite_pose(p.pose) && std::isfinite(p.weight);
    if (!finite) ++non_finite;

    const double error_m = std::hypot(est.pose.x - truth.x, est.pose.y - truth.y);
    const double error_deg = std::abs(travkit::rad_to_deg(travkit::angle_difference(est.pose.yaw, truth.yaw)));
    const bool good = error_m < kGoodErrorM && error_deg < kGoodErrorDeg;
    if (!events.back().closed) {
      Event& e = events.back();
      const std::size_t since = updates - e.at_update;  // 1 at the first update after it
      if (since == 1) e.error_m = error_m;
      e.random_particles += amcl.last_update().random_particles;
      e.most_particles = std::max(e.most_particles, n);
      e.streak = good ? e.streak + 1 : 0;
      if (e.streak == 1) e.settled = since;
      if (e.streak < kSettleUpdates) continue;  // still settling: not tracking
      e.closed = true;
    }
    tracking_at_max += n == params.max_particles ? 1 : 0;
    tracking_random += amcl.last_update().random_particles;
    tracking_error_m[tracked] = error_m;
    tracking_error_deg[tracked] = error_deg;
    ++tracked;
  }
  tracking_error_m.resize(tracked);
  tracking_error_deg.resize(tracked);

  verdict.figure("steps driven", steps);
  verdict.figure("filter updates", updates);
  verdict.figure("particles seen", std::to_string(fewest) + ".." + std::to_string(most));
  verdict.figure("updates with a count outside the bounds", out_of_bounds);
  verdict.figure("updates with a non-finite pose, covariance or particle", non_finite);
  const double max_m = tracked > 0 ? *std::max_element(tracking_error_m.begin(), tracking_error_m.end()) : 0.0;
  const double max_deg = tracked > 0 ? *std::max_element(tracking_error_deg.begin(), tracking_error_deg.end()) : 0.0;
  verdict.figure("tracking updates (outside recovery windows)", tracked);
  // Figures, not checks: how much recovery runs while the robot is not
  // lost (a turn in place dips w_fast below w_slow, and the random
  // particles it brings keep w_avg down for dozens of updates).
  verdict.figure("tracking updates at max_particles", tracking_at_max);
  verdict.figure("random particles drawn while tracking", tracking_random);
  verdict.figure("position error median / p95 / max [m]", format(quantile(tracking_error_m, 0.5), 3) + " / " +
                                                              format(quantile(tracking_error_m, 0.95), 3) + " / " +
                                                              format(max_m, 3));
  verdict.figure("yaw error median / p95 / max [deg]", format(quantile(tracking_error_deg, 0.5), 2) + " / " +
                                                           format(quantile(tracking_error_deg, 0.95), 2) + " / " +
                                                           format(max_deg, 2));
  bool all_settled = true;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const Event& e = events[k];
    all_settled = all_settled && e.closed && e.settled <= kRecoveryBudget;
    verdict.figure("event " + std::to_string(k),
                   std::string(name(e.trigger)) + " at update " + std::to_string(e.at_update) + ": error " +
                       format(e.error_m, 2) + " m, " +
                       (e.closed ? "good from " + std::to_string(e.settled) + " updates on"
                                 : std::string("never good for long")) +
                       ", " + std::to_string(e.random_particles) + " random particles, up to " +
                       std::to_string(e.most_particles) + " particles");
  }
  verdict.figure("RSS after warm-up [kiB]", rss.warm_kib());
  verdict.figure("RSS max growth [kiB]", rss.growth_kib());
  verdict.figure("allocations in the first update() (docked scan)", first_allocations);
  verdict.figure("allocations in later update() calls", later_allocations);
  verdict.figure("allocations in update() after warm-up", warm_allocations);
  verdict.figure("updates that allocated after warm-up", warm_allocating_updates);
  if (warm_updates > 0) {
    verdict.figure("microseconds per update (mean / max)", format(1e6 * warm_seconds / double(warm_updates), 1) +
                                                               " / " + format(max_update_us, 1));
    verdict.figure("mean particles per update", format(warm_particle_sum / double(warm_updates), 0));
  }

  verdict.check(clearance_m >= 0.4, "the loop keeps 0.4 m from every obstacle");
  verdict.check(updates == target, "ran " + std::to_string(target) + " filter updates");
  verdict.check(out_of_bounds == 0, "particle count always within [min_particles, max_particles]");
  verdict.check(non_finite == 0, "pose, covariance and particles finite at every update");
  verdict.check(all_settled, "the start and each of the " + std::to_string(events.size() - 1) +
                                  " kidnappings and slips good again within " + std::to_string(kRecoveryBudget) +
                                  " updates");
  verdict.check(tracked > 0 && max_m < kTrackingBoundM && max_deg < kTrackingBoundDeg,
                "error below " + format(kTrackingBoundM, 2) + " m and " + format(kTrackingBoundDeg, 1) +
                    " deg outside the recovery windows");
  verdict.check_resident(rss.warm_kib() > 0 && rss.growth_kib() < kRssGrowthLimitKib,
                         "RSS growth after warm-up below " + std::to_string(kRssGrowthLimitKib) + " kiB");
  verdict.check(warm_updates > 0 && warm_allocations == 0, "no allocation inside update() after warm-up");
  verdict.check(updates > 1 && later_allocations == 0, "no allocation inside update() after the first (Amcl's promise)");
  return verdict.exit_code();
}
