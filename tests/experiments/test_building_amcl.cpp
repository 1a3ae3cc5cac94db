// AMCL across the floors of the simulated building: the maps FloorMapSet
// made on the paper-like route (experiments/building_floors.hpp), then the
// same walk again with noisy odometry, each scan given to MultiFloorAmcl and
// each barometer sample to a fresh floor estimator, whose events switch the
// localiser's floor.
#include "experiments/building_floors.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "../localization/amcl_test_world.hpp"  // OdometrySim: the odometry errors of test_amcl.cpp
#include "experiments/building_floors_scoring.hpp"
#include "travkit/localization/multi_floor_amcl.hpp"
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_route.hpp"

using travkit::Pose2;
using travkit::localization::FloorEntry;
using travkit::localization::FloorPhase;
using Localiser = travkit::localization::MultiFloorAmcl<travkit::mapping::FloorMapSet>;

namespace {

struct Mapped {
  travkit::sim::Building building = travkit::sim::make_building();
  travkit::sim::BuildingRoute route = travkit::sim::make_building_route(building);
  travkit::experiments::BuildingFloorsOptions options;
  travkit::experiments::BuildingFloorsRun run = travkit::experiments::run_building_floors(building, route, options);
  std::map<int, int> levels = travkit::experiments::levels_of_floors(run.maps, building, 0);
};
const Mapped& mapped() {
  static const Mapped m;
  return m;
}

/// One stay on a floor: the localiser's errors on it.
struct Visit {
  int level = -1;
  std::optional<FloorEntry> entry;
  std::size_t updates = 0;
  double max_m = 0.0;                            ///< [m] worst error after settling
  std::optional<std::size_t> settled_after;         ///< updates until within 0.2 m and 5 deg to the end
  std::vector<std::pair<double, double>> errors;    ///< (m, rad) per update
};

struct Walk {
  std::vector<Visit> visits;
  std::size_t updates = 0, arrivals = 0, at_link = 0;
};

Walk walk(std::uint64_t seed, bool floor_events, std::size_t replay_scans = 400) {
  const Mapped& m = mapped();
  const travkit::sim::BuildingRoute& route = m.route;
  travkit::localization::AmclParams amcl;
  amcl.min_particles = 300;
  amcl.max_particles = 3000;
  travkit::localization::MultiFloorAmclParams params;
  params.max_replay_scans = replay_scans;
  Localiser loc(m.run.maps, amcl, params, seed);
  const int start_level = route.nearest_level(0.0);
  int start_floor = -1;
  for (const auto& [id, level] : m.levels) {
    if (level == start_level) start_floor = id;
  }
  REQUIRE(start_floor >= 0);
  loc.initialize(start_floor, route.pose_at(0.0), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal());

  travkit::floors::BarometricFloorEstimator estimator(m.options.estimator);
  travkit::sim::NoiseSource noise(m.options.noise, seed + 100);
  amcl_test::OdometrySim odometry(seed);
  travkit::LaserScan scan;
  Walk out;
  Pose2 previous = route.pose_at(0.0);
  const auto visit = [&]() -> Visit& {
    const std::optional<int> floor = loc.current_floor();
    const int level = floor ? m.levels.at(*floor) : -1;
    if (out.visits.empty() || out.visits.back().level != level || loc.status().entry != out.visits.back().entry) {
      out.visits.push_back({});
      out.visits.back().level = level;
      out.visits.back().entry = loc.status().entry;
    }
    return out.visits.back();
  };
  const auto scan_at = [&](double t_s) {
    const Pose2 truth = route.pose_at(t_s);
    const Pose2 odom = t_s == 0.0 ? odometry.pose() : odometry.step(previous, truth);
    previous = truth;
    const int level = route.nearest_level(t_s);
    const double above = route.height_at(t_s) - route.level_heights_m[static_cast<std::size_t>(level)];
    travkit::sim::simulate_scan(m.building.floors[static_cast<std::size_t>(level)].scene,
                                truth.to_pose3(above + double(m.options.lidar.mount_height_m)), m.options.lidar, &noise,
                                scan);
    scan.stamp = t_s;
    if (!loc.update(odom, scan, Pose2{}) || loc.phase() != FloorPhase::kOnFloor) return;
    ++out.updates;
    const Pose2 estimate = loc.pose();
    Visit& v = visit();
    ++v.updates;
    v.errors.emplace_back(std::hypot(estimate.x - truth.x, estimate.y - truth.y),
                          travkit::angle_difference(estimate.yaw, truth.yaw));
  };
  double next_scan_s = 0.0;
  for (const travkit::sim::TimedValue& sample : route.trace.pressure) {
    for (; next_scan_s <= sample.t_s; next_scan_s += m.options.scan_period_s) scan_at(next_scan_s);
    const travkit::floors::FloorEstimate estimate = estimator.update(sample.t_s, sample.value);
    if (!floor_events) continue;
    loc.update_floor(estimate);
    if (estimate.transition) {
      ++out.arrivals;
      if (loc.status().entry == FloorEntry::kAtLink) ++out.at_link;
    }
  }
  // Each visit settles when its error stays within 0.2 m and 5 deg.
  for (Visit& v : out.visits) {
    std::size_t first_good = v.errors.size();
    for (std::size_t k = 0; k < v.errors.size(); ++k) {
      const bool good = v.errors[k].first < 0.2 && std::abs(v.errors[k].second) < travkit::deg_to_rad(5.0);
      if (!good) first_good = v.errors.size();
      if (good && first_good == v.errors.size()) first_good = k;
    }
    if (first_good == v.errors.size()) continue;
    v.settled_after = first_good;
    for (std::size_t k = first_good; k < v.errors.size(); ++k) v.max_m = std::max(v.max_m, v.errors[k].first);
  }
  return out;
}

}  // namespace

TEST_CASE("building AMCL: the localiser follows the walker across 18 changes of floor on the mapped floors",
          "[experiments][building][amcl]") {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Walk w = walk(seed, true);
    INFO("seed " << seed << ": " << w.updates << " updates on floors, " << w.visits.size() << " visits, "
                 << w.arrivals << " arrivals, " << w.at_link << " at a link");
    CHECK(w.arrivals == 18);
    // Each floor's first arrival has no link yet (a global start on that
    // floor); the others come through a link.
    CHECK(w.at_link >= 18 - 2);
    // Every update on a floor counts, the first ones after each arrival too.
    double sum_d2 = 0.0, sum_a2 = 0.0, worst_m = 0.0;
    std::size_t updates = 0;
    for (std::size_t k = 0; k < w.visits.size(); ++k) {
      const Visit& v = w.visits[k];
      INFO("visit " << k << " level " << v.level << ": " << v.updates << " updates, settled after "
                    << (v.settled_after ? int(*v.settled_after) : -1) << ", max " << v.max_m << " m after");
      if (v.updates >= 10) REQUIRE(v.settled_after.has_value());  // shorter: the walk leaves again at once
      for (const auto& e : v.errors) {
        sum_d2 += e.first * e.first;
        sum_a2 += e.second * e.second;
        worst_m = std::max(worst_m, e.first);
        ++updates;
      }
    }
    REQUIRE(updates > 2000);
    const double rms_m = std::sqrt(sum_d2 / double(updates));
    const double rms_deg = travkit::rad_to_deg(std::sqrt(sum_a2 / double(updates)));
    UNSCOPED_INFO("seed " << seed << ": RMS " << rms_m << " m, " << rms_deg << " deg over all " << updates
                          << " updates on floors; worst " << worst_m << " m");
    CHECK(worst_m < 0.5);
    // The tracking measures of the AMCL issue (tests/localization/test_amcl.cpp).
    CHECK(rms_m <= 0.10);
    CHECK(rms_deg <= 3.0);
  }
}

TEST_CASE("building AMCL: without the floor events the localiser stays on the first floor's map and is lost",
          "[experiments][building][amcl]") {
  const Walk w = walk(1, false);
  // Every update is on the start floor's filter, whatever floor the walker is on.
  REQUIRE(w.visits.size() == 1);
  const Visit& v = w.visits.front();
  double worst = 0.0;
  for (const auto& e : v.errors) worst = std::max(worst, e.first);
  CHECK(worst > 1.0);
}

TEST_CASE("building AMCL: without the replay of the scans since the landing, late stairs events start metres off",
          "[experiments][building][amcl]") {
  // The estimator reports a climb 10-40 s after the landing; moved on by
  // dead reckoning alone over that walk, some arrivals start beyond the
  // arrival spread (0.5 m), which the replay avoids (the first case).
  const Walk w = walk(1, true, 0);
  double worst_first = 0.0;
  for (const Visit& v : w.visits) {
    if (!v.errors.empty()) worst_first = std::max(worst_first, v.errors.front().first);
  }
  CHECK(worst_first > 1.0);
}
