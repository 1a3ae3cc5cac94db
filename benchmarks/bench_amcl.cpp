// AMCL on the simulated sales floor (17 m x 12 m at 5 cm): one full filter
// update (motion, 60-beam likelihood field, KLD count, low-variance
// resampling) for 1k, 5k and 10k particles; a replay of the real FHW museum
// log (180-beam scans, raw odometry) at the default settings; the exact
// distance transform up to
// 4000^2 cells against a naive windowed search in the same binary; and
// low-variance resampling against multinomial resampling by binary search.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gzip_text.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/carmen_log.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/localization/distance_transform.hpp"
#include "travkit/localization/particle_resampling.hpp"
#include "travkit/localization/particle_rng.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/sales_floor_scene.hpp"

namespace {

namespace loc = travkit::localization;
using travkit::Pose2;

struct SalesFloor {
  travkit::sim::SceneWithInfo scene = travkit::sim::sales_floor_scene();
  travkit::mapping::OccupancyGrid map = travkit::sim::lidar_truth_map(scene.scene, scene.area, 0.25);
  travkit::LaserScan scan;
  Pose2 robot{5.0, 8.0, 0.4};
  SalesFloor() {
    travkit::sensors::Lidar2dParams lidar;  // 360 beams, 1 deg
    lidar.mount_height_m = 0.25f;
    travkit::sim::simulate_scan(scene.scene, robot, lidar, nullptr, scan);
  }
};

const SalesFloor& sales_floor() {
  static const SalesFloor s;
  return s;
}

// One update per iteration; odometry steps 0.25 m forward and back so every
// call runs. The particle count is pinned (min = max), recovery off.
void BM_AmclUpdate_60Beams(benchmark::State& state) {
  const SalesFloor& s = sales_floor();
  loc::AmclParams params;
  params.min_particles = params.max_particles = static_cast<std::size_t>(state.range(0));
  params.alpha_fast = 0.0;
  params.likelihood.max_beams = 60;
  loc::Amcl amcl(s.map, params, 1);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.diagonal() << 0.3 * 0.3, 0.3 * 0.3, 0.1 * 0.1;
  amcl.initialize(s.robot, cov);
  Pose2 odometry;
  double step = 0.25;
  for (auto _ : state) {
    odometry.x += step;
    step = -step;
    benchmark::DoNotOptimize(amcl.update(odometry, s.scan, Pose2{}));
    benchmark::DoNotOptimize(amcl.estimate().pose.x);
  }
  state.counters["particles"] = double(amcl.particles().size());
  state.counters["beams"] = double(amcl.last_update().beams_used);
}
BENCHMARK(BM_AmclUpdate_60Beams)->Arg(1000)->Arg(5000)->Arg(10000)->Unit(benchmark::kMillisecond);

// A real log, replayed: its map built from the corrected poses at 5 cm,
// its raw odometry at each scan's time, every setting at its default.
struct RealLog {
  travkit::localization::CarmenLog log;
  std::vector<Pose2> odometry;
  std::optional<travkit::mapping::OccupancyGrid> map;
  explicit RealLog(const std::string& path) {
    std::istringstream text(travkit_examples::read_text_maybe_gzip(path));
    log = travkit::localization::read_carmen_log(text);
    if (const auto degrees = travkit::localization::carmen_param(log, "laser_frontlaser_resolution")) {
      travkit::localization::set_beam_spacing(log, travkit::deg_to_rad(*degrees));
    }
    for (const auto& pose : travkit::localization::raw_odometry_at_scans(log)) {
      odometry.push_back(pose.value_or(Pose2{}));
    }
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const auto& laser : log.lasers) {
      for (std::size_t k = 0; k < laser.scan.ranges.size(); ++k) {
        const double r = std::min(double(laser.scan.ranges[k]), 30.0);
        const double a = laser.laser_pose.yaw + double(laser.scan.angle(k));
        const double x = laser.laser_pose.x + r * std::cos(a), y = laser.laser_pose.y + r * std::sin(a);
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
      }
    }
    map.emplace(int((x1 - x0) / 0.05) + 41, int((y1 - y0) / 0.05) + 41, 0.05, Pose2{x0 - 1.0, y0 - 1.0, 0.0});
    for (auto laser : log.lasers) {
      laser.scan.range_max = 30.0f;
      travkit::mapping::insert_scan(*map, laser.scan, laser.laser_pose);
    }
  }
};

// Time per filter run over the FHW museum log (180 beams, 60 used),
// tracking from the first pose at the default settings; scans that move
// the robot less than the update thresholds are fed but not counted.
void BM_AmclLog_FhwDefault(benchmark::State& state) {
  static const RealLog real(std::string(TRAVKIT_TEST_DATA_DIR) + "/laser2d/fhw-corrected.log.gz");
  const loc::AmclParams params;
  loc::Amcl amcl(*real.map, params, 1);
  const auto restart = [&] {
    amcl.initialize(real.log.lasers.front().laser_pose, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  };
  restart();
  std::size_t next = 0, ran = 0, particles = 0;
  for (auto _ : state) {
    bool updated = false;
    while (!updated) {
      if (next == real.log.lasers.size()) {
        state.PauseTiming();
        restart();
        next = 0;
        state.ResumeTiming();
      }
      updated = amcl.update(real.odometry[next], real.log.lasers[next].scan, Pose2{});
      ++next;
    }
    ++ran;
    particles += amcl.particles().size();
  }
  state.counters["particles"] = double(particles) / double(std::max<std::size_t>(ran, 1));
  state.counters["beams"] = double(amcl.last_update().beams_used);
}
BENCHMARK(BM_AmclLog_FhwDefault)->Unit(benchmark::kMillisecond);

// Rooms of 5 m (100 cells) with 1 m doors and 0.1% clutter: a building-sized map.
std::vector<std::uint8_t> building(int n) {
  std::vector<std::uint8_t> f(std::size_t(n) * std::size_t(n), 0);
  loc::ParticleRng rng(7);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const bool wall = (i % 100 == 0 && j % 100 > 20) || (j % 100 == 0 && i % 100 > 20);
      f[std::size_t(j) * std::size_t(n) + std::size_t(i)] = wall || rng.uniform() < 0.001 ? 1 : 0;
    }
  }
  return f;
}

const std::vector<std::uint8_t>& building_cached(int n) {
  static std::map<int, std::vector<std::uint8_t>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, building(n)).first;
  return it->second;
}

constexpr int kCapCells = 40;  // 2 m at 5 cm

void BM_DistanceTransform_Exact(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<std::uint8_t>& f = building_cached(n);
  loc::DistanceTransform dt;
  for (auto _ : state) {
    dt.compute(n, n, kCapCells, [&](int i, int j) { return f[std::size_t(j) * std::size_t(n) + std::size_t(i)] != 0; });
    benchmark::DoNotOptimize(dt.squared_distances().data());
  }
  state.SetComplexityN(state.range(0) * state.range(0));
}
BENCHMARK(BM_DistanceTransform_Exact)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

// The naive method: every cell scans the (2 cap + 1)^2 window around it.
void BM_DistanceTransform_NaiveWindow(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<std::uint8_t>& f = building_cached(n);
  std::vector<std::uint32_t> out(f.size());
  const auto cap2 = std::uint32_t(kCapCells * kCapCells);
  for (auto _ : state) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        std::uint32_t best = cap2;
        for (int dj = -kCapCells; dj <= kCapCells; ++dj) {
          const int y = j + dj;
          if (y < 0 || y >= n) continue;
          for (int di = -kCapCells; di <= kCapCells; ++di) {
            const int x = i + di;
            if (x < 0 || x >= n || !f[std::size_t(y) * std::size_t(n) + std::size_t(x)]) continue;
            best = std::min(best, std::uint32_t(di * di + dj * dj));
          }
        }
        out[std::size_t(j) * std::size_t(n) + std::size_t(i)] = best;
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetComplexityN(state.range(0) * state.range(0));
}
BENCHMARK(BM_DistanceTransform_NaiveWindow)->Arg(250)->Arg(500)->Unit(benchmark::kMillisecond);

std::vector<double> random_weights(std::size_t n) {
  loc::ParticleRng rng(3);
  std::vector<double> w(n);
  for (double& x : w) x = std::exp(-5.0 * rng.uniform());
  return w;
}

void BM_Resample_LowVariance(benchmark::State& state) {
  const std::vector<double> w = random_weights(static_cast<std::size_t>(state.range(0)));
  std::vector<std::uint32_t> out;
  loc::ParticleRng rng(1);
  for (auto _ : state) {
    loc::low_variance_select(w, w.size(), rng.uniform(), out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Resample_LowVariance)->Arg(1000)->Arg(10000)->Arg(100000)->Complexity();

// Baseline: n independent draws, each a binary search of the cumulative sum.
void BM_Resample_Multinomial(benchmark::State& state) {
  const std::vector<double> w = random_weights(static_cast<std::size_t>(state.range(0)));
  std::vector<double> cumulative(w.size());
  std::vector<std::uint32_t> out(w.size());
  loc::ParticleRng rng(1);
  for (auto _ : state) {
    double total = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) cumulative[i] = total += w[i];
    for (std::uint32_t& o : out) {
      const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), rng.uniform() * total);
      o = static_cast<std::uint32_t>(std::min<std::ptrdiff_t>(it - cumulative.begin(), std::ptrdiff_t(w.size()) - 1));
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Resample_Multinomial)->Arg(1000)->Arg(10000)->Arg(100000)->Complexity();

}  // namespace
