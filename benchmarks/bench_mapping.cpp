// The map blocks against the straightforward code they replace, in one
// binary so the ratios hold on a noisy machine:
// - scan insertion (exact cell traversal) vs ray marching in quarter-cell steps;
// - traversable area (disc stamping around occupied cells, array BFS) vs
//   checking every free cell's neighbourhood and a std::queue BFS;
// - paper 004's stepper pipeline (tabulated trigonometry, slice candidates
//   quantised with a hash set) vs Eq. 1 per reading and sort-and-unique of
//   the whole quantised scan.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/stepper_slice_map.hpp"
#include "travkit/mapping/traversable_area.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/stepper_lidar_sim.hpp"

namespace {

using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;

// --- Scan insertion -------------------------------------------------------

struct ScanFixture {
  travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
  travkit::LaserScan scan;
  Pose2 pose = office.robot_start;
  ScanFixture() {
    travkit::sensors::Lidar2dParams lidar = travkit::sensors::hokuyo_utm30lx();
    lidar.mount_height_m = 0.25f;
    travkit::sim::simulate_scan(office.scene, pose, lidar, nullptr, scan);
  }
};

const ScanFixture& scan_fixture() {
  static const ScanFixture f;
  return f;
}

void BM_InsertScan_Hokuyo(benchmark::State& state) {
  const ScanFixture& f = scan_fixture();
  OccupancyGrid grid = travkit::sim::grid_covering(f.office.area, 0.05, 0.5);
  std::size_t cells = 0;
  for (auto _ : state) {
    cells += travkit::mapping::insert_scan(grid, f.scan, f.pose).cells_updated;
    benchmark::DoNotOptimize(grid.log_odds_at(0, 0));
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(f.scan.ranges.size()));
  state.counters["cells_per_scan"] = double(cells) / double(state.iterations());
}
BENCHMARK(BM_InsertScan_Hokuyo);

// Quarter-cell ray marching, updating each cell once when the march enters it.
void BM_InsertScanNaive_Hokuyo(benchmark::State& state) {
  const ScanFixture& f = scan_fixture();
  OccupancyGrid grid = travkit::sim::grid_covering(f.office.area, 0.05, 0.5);
  const travkit::LaserScan& scan = f.scan;
  for (auto _ : state) {
    for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
      const float r = scan.ranges[k];
      const bool hit = std::isfinite(r) && r >= scan.range_min && r < scan.range_max;
      const double length = hit ? double(r) : 3.0;
      const double angle = double(scan.angle(k)) + f.pose.yaw;
      const double step = grid.resolution() / 4.0;
      int last_i = -1, last_j = -1;
      for (double s = 0.0; s < length; s += step) {
        const auto cell = grid.world_to_cell(f.pose.x + s * std::cos(angle), f.pose.y + s * std::sin(angle));
        if (!cell) break;
        if (cell->x() == last_i && cell->y() == last_j) continue;
        last_i = cell->x();
        last_j = cell->y();
        grid.update_miss(last_i, last_j);
      }
      if (hit) {
        const auto end = grid.world_to_cell(f.pose.x + length * std::cos(angle), f.pose.y + length * std::sin(angle));
        if (end) grid.update_hit(end->x(), end->y());
      }
    }
    benchmark::DoNotOptimize(grid.log_odds_at(0, 0));
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(scan.ranges.size()));
}
BENCHMARK(BM_InsertScanNaive_Hokuyo);

// --- Traversable area -----------------------------------------------------

// An office-like grid of n x n cells at 5 cm: free space, border walls,
// a wall every 10 m with doors, 1% of cells random clutter, a few unknown patches.
OccupancyGrid make_area_grid(int n) {
  OccupancyGrid g(n, n, 0.05);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const bool wall = i == 0 || j == 0 || i == n - 1 || j == n - 1 || ((i % 200 == 0) && (j % 200) > 30);
      const bool clutter = u(rng) < 0.01;
      const bool unknown = ((i / 100) % 7 == 3) && ((j / 100) % 5 == 2);
      if (unknown) continue;
      g.set_probability(i, j, wall || clutter ? 0.97f : 0.12f);
    }
  }
  return g;
}

const OccupancyGrid& area_grid(int n) {
  static const OccupancyGrid g1000 = make_area_grid(1000);
  static const OccupancyGrid g4000 = make_area_grid(4000);
  return n == 1000 ? g1000 : g4000;
}

constexpr double kRobotRadius = 0.2;  // [m] 4 cells at 5 cm

void BM_TraversableArea(benchmark::State& state) {
  const OccupancyGrid& g = area_grid(int(state.range(0)));
  travkit::mapping::TraversableAreaSolver solver;
  const Eigen::Vector2d robot = g.cell_center(g.width() / 2 + 7, g.height() / 2 + 7);
  std::size_t cells = 0;
  for (auto _ : state) {
    cells = solver.solve(g, robot, kRobotRadius).cells;
    benchmark::DoNotOptimize(cells);
  }
  state.counters["reached_cells"] = double(cells);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * g.width() * g.height());
}
BENCHMARK(BM_TraversableArea)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

// Every free cell looks for an occupied cell within the radius; then a
// std::queue breadth-first search with a separate visited array.
void BM_TraversableAreaNaive(benchmark::State& state) {
  const OccupancyGrid& g = area_grid(int(state.range(0)));
  const int w = g.width(), h = g.height();
  const double r_cells = kRobotRadius / g.resolution();
  const int reach = static_cast<int>(r_cells);
  const Eigen::Vector2i robot(w / 2 + 7, h / 2 + 7);
  std::size_t cells = 0;
  for (auto _ : state) {
    std::vector<char> ok(std::size_t(w) * std::size_t(h), 0);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        if (g.state(i, j) != CellState::kFree) continue;
        bool blocked = false;
        for (int dj = -reach; dj <= reach && !blocked; ++dj) {
          for (int di = -reach; di <= reach && !blocked; ++di) {
            if (double(di * di + dj * dj) > r_cells * r_cells * (1.0 + 1e-9)) continue;
            blocked = g.contains(i + di, j + dj) && g.state(i + di, j + dj) == CellState::kOccupied;
          }
        }
        ok[std::size_t(j) * std::size_t(w) + std::size_t(i)] = blocked ? 0 : 1;
      }
    }
    std::vector<char> seen(ok.size(), 0);
    std::queue<std::pair<int, int>> queue;
    cells = 0;
    if (ok[std::size_t(robot.y()) * std::size_t(w) + std::size_t(robot.x())]) {
      queue.emplace(robot.x(), robot.y());
      seen[std::size_t(robot.y()) * std::size_t(w) + std::size_t(robot.x())] = 1;
    }
    while (!queue.empty()) {
      const auto [i, j] = queue.front();
      queue.pop();
      ++cells;
      const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
      for (int k = 0; k < 4; ++k) {
        if (!g.contains(ni[k], nj[k])) continue;
        const std::size_t c = std::size_t(nj[k]) * std::size_t(w) + std::size_t(ni[k]);
        if (!ok[c] || seen[c]) continue;
        seen[c] = 1;
        queue.emplace(ni[k], nj[k]);
      }
    }
    benchmark::DoNotOptimize(cells);
  }
  state.counters["reached_cells"] = double(cells);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * w * h);
}
BENCHMARK(BM_TraversableAreaNaive)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

// --- Paper 004's stepper pipeline -----------------------------------------

struct StepperFixture {
  travkit::sim::SceneWithInfo room = travkit::sim::office_scene();
  travkit::sensors::StepperLidar lidar{travkit::sensors::StepperLidarParams{}};
  travkit::Pose3d T_map_sensor = travkit::make_pose<double>(1.0, 4.0, 0.95);
  std::vector<travkit::sensors::StepperReading> readings;
  travkit::mapping::LogOddsParams one_shot;
  StepperFixture() {
    travkit::sim::simulate_stepper_scan(room.scene, T_map_sensor, lidar, nullptr, readings);
    one_shot.miss = 0.15f;
  }
};

const StepperFixture& stepper_fixture() {
  static const StepperFixture f;
  return f;
}

void BM_StepperSlice_320k(benchmark::State& state) {
  const StepperFixture& f = stepper_fixture();
  travkit::mapping::StepperSliceMapper mapper(f.lidar);
  OccupancyGrid grid = travkit::sim::grid_covering(f.room.area, 0.05, 0.5, f.one_shot);
  for (auto _ : state) {
    benchmark::DoNotOptimize(mapper.build(f.readings, f.T_map_sensor, grid).insertion.obstacle_cells);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(f.readings.size()));
}
BENCHMARK(BM_StepperSlice_320k)->Unit(benchmark::kMillisecond);

// The paper's order done plainly: Eq. 1 with four trigonometric calls per
// reading, the whole scan quantised and de-duplicated by sort-and-unique,
// then the slice inserted.
void BM_StepperSliceNaive_320k(benchmark::State& state) {
  const StepperFixture& f = stepper_fixture();
  const travkit::sensors::StepperLidarParams& p = f.lidar.params();
  OccupancyGrid grid = travkit::sim::grid_covering(f.room.area, 0.05, 0.5, f.one_shot);
  travkit::mapping::CloudBandInserter inserter(travkit::mapping::SliceParams{}.band());
  for (auto _ : state) {
    std::vector<std::uint64_t> keys;
    for (const auto& reading : f.readings) {
      const Eigen::Vector3f point = f.lidar.to_cartesian(reading);
      if (!point.allFinite()) continue;
      const auto q = [](float v) { return std::uint64_t(std::int64_t(std::floor(double(v) * 1000.0)) + (1 << 20)); };
      keys.push_back((q(point.x()) << 42) | (q(point.y()) << 21) | q(point.z()));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<Eigen::Vector3f> points;
    points.reserve(keys.size());
    const std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    for (const std::uint64_t key : keys) {
      const auto back = [](std::uint64_t v) { return float(double(std::int64_t(v) - (1 << 20)) / 1000.0); };
      points.emplace_back(back(key >> 42), back((key >> 21) & mask), back(key & mask));
    }
    benchmark::DoNotOptimize(inserter.insert(grid, points, f.T_map_sensor).obstacle_cells);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(p.azimuth_steps) * p.elevation_steps);
}
BENCHMARK(BM_StepperSliceNaive_320k)->Unit(benchmark::kMillisecond);

}  // namespace
