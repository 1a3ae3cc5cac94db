// Frontier detection on half-explored maps of 2000^2 and 4000^2 cells
// (100 m and 200 m squares at 5 cm): the full detection (median filter,
// frontier cells, blob colouring), the incremental update after one scan,
// and in the same binary the naive detector most ROS explorers run: a
// breadth-first search from the robot over free cells that checks each
// cell's neighbours and grows a region from every new frontier cell.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "travkit/exploration/classified_grid.hpp"
#include "travkit/exploration/frontier_cells.hpp"
#include "travkit/exploration/frontier_detector.hpp"

namespace {

namespace ex = travkit::exploration;
using ex::CellClass;
using ex::ClassifiedGrid;

constexpr double kResolution = 0.05;  // [m]
constexpr int kScanWindow = 321;      // [cells] an 8 m scan seen from its centre: 2 * 160 + 1

// The left half explored up to a wavy border, rooms of 5 m with 1 m doors,
// 1% noise of both kinds; the robot in the middle of the explored part.
const ClassifiedGrid& half_explored(int n) {
  static std::map<int, ClassifiedGrid> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  ClassifiedGrid g(n, n, kResolution);
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int j = 0; j < n; ++j) {
    const int border = n / 2 + static_cast<int>(0.05 * n * std::sin(j * 0.01) + 0.02 * n * std::sin(j * 0.07));
    for (int i = 0; i < n; ++i) {
      CellClass c = i < border ? CellClass::kOpen : CellClass::kUnknown;
      const bool wall = (i % 100 == 0 && j % 100 > 20) || (j % 100 == 0 && i % 100 > 20);
      if (c == CellClass::kOpen && wall) c = CellClass::kOccupied;
      const double x = u(rng);
      if (x < 0.01) c = c == CellClass::kOpen ? CellClass::kUnknown : CellClass::kOpen;
      g.set(i, j, c);
    }
  }
  return cache.emplace(n, std::move(g)).first->second;
}

void report(benchmark::State& state, std::size_t cells, std::size_t frontier_cells, std::size_t regions) {
  state.counters["cells"] = double(cells);
  state.counters["frontier_cells"] = double(frontier_cells);
  state.counters["regions"] = double(regions);
}

void run_full(benchmark::State& state, int n) {
  const ClassifiedGrid& map = half_explored(n);
  ex::FrontierDetector detector;
  for (auto _ : state) {
    const ex::FrontierSet& f = detector.detect(map);
    benchmark::DoNotOptimize(f.regions.data());
  }
  report(state, map.size(), detector.frontiers().frontier_cells, detector.frontiers().regions.size());
}

// The common ROS explorer: BFS from the robot over open cells (4-connected),
// every open cell checked for an unknown 8-neighbour, each new frontier
// cell grown into its region by a second BFS; fresh flags per call. No
// median filter: it would only add to this side's time.
std::size_t naive_frontiers(const ClassifiedGrid& map, int robot_i, int robot_j, std::size_t& regions_out) {
  const int w = map.width(), h = map.height();
  std::vector<bool> visited(map.size(), false), frontier_seen(map.size(), false);
  std::deque<std::size_t> queue{map.index(robot_i, robot_j)};
  visited[queue.front()] = true;
  std::size_t frontier_cells = 0, regions = 0;
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(c % std::size_t(w)), j = static_cast<int>(c / std::size_t(w));
    if (!frontier_seen[c] && ex::is_frontier_cell(map, i, j)) {
      ++regions;
      std::deque<std::size_t> region{c};
      frontier_seen[c] = true;
      while (!region.empty()) {
        const std::size_t f = region.front();
        region.pop_front();
        ++frontier_cells;
        const int fi = static_cast<int>(f % std::size_t(w)), fj = static_cast<int>(f / std::size_t(w));
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            if (!map.contains(fi + di, fj + dj)) continue;
            const std::size_t nf = map.index(fi + di, fj + dj);
            if (frontier_seen[nf] || !ex::is_frontier_cell(map, fi + di, fj + dj)) continue;
            frontier_seen[nf] = true;
            region.push_back(nf);
          }
      }
    }
    const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
    for (int k = 0; k < 4; ++k) {
      if (ni[k] < 0 || nj[k] < 0 || ni[k] >= w || nj[k] >= h) continue;
      const std::size_t n = map.index(ni[k], nj[k]);
      if (visited[n] || map.at(ni[k], nj[k]) != CellClass::kOpen) continue;
      visited[n] = true;
      queue.push_back(n);
    }
  }
  regions_out = regions;
  return frontier_cells;
}

void run_naive(benchmark::State& state, int n) {
  const ClassifiedGrid& map = half_explored(n);
  int ri = n / 4, rj = n / 2;
  while (map.at(ri, rj) != CellClass::kOpen) ++ri;
  std::size_t frontier_cells = 0, regions = 0;
  for (auto _ : state) {
    frontier_cells = naive_frontiers(map, ri, rj, regions);
    benchmark::DoNotOptimize(frontier_cells);
  }
  report(state, map.size(), frontier_cells, regions);
}

// One scan's worth of change per iteration: a window of kScanWindow cells
// square on the explored border is overwritten (alternately with what a
// scan would add, open cells pushing the border right, and back), then
// update() runs on exactly that window.
void run_incremental(benchmark::State& state, int n) {
  ClassifiedGrid map = half_explored(n);
  ex::FrontierDetector detector;
  detector.detect(map);
  const ex::CellWindow window{n / 2 - kScanWindow / 2, n / 2 - kScanWindow / 2, n / 2 + kScanWindow / 2 + 1,
                              n / 2 + kScanWindow / 2 + 1};
  std::vector<CellClass> before, after;
  for (int j = window.j_begin; j < window.j_end; ++j)
    for (int i = window.i_begin; i < window.i_end; ++i) {
      before.push_back(map.at(i, j));
      after.push_back(std::hypot(i - window.i_begin, j - (window.j_begin + window.j_end) / 2) < kScanWindow * 0.75
                          ? CellClass::kOpen
                          : map.at(i, j));
    }
  bool flip = false;
  for (auto _ : state) {
    state.PauseTiming();
    const std::vector<CellClass>& src = flip ? before : after;
    std::size_t k = 0;
    for (int j = window.j_begin; j < window.j_end; ++j)
      for (int i = window.i_begin; i < window.i_end; ++i) map.set(i, j, src[k++]);
    flip = !flip;
    state.ResumeTiming();
    const ex::FrontierSet& f = detector.update(map, window);
    benchmark::DoNotOptimize(f.regions.data());
  }
  report(state, window.cell_count(), detector.frontiers().frontier_cells, detector.frontiers().regions.size());
}

}  // namespace

// One function per name, so the names are exactly BM_Frontiers_<Kind>_<N>
// (Arg() would append "/N"); the cells counter gives the size instead of Complexity().
#define TRAVKIT_FRONTIER_BENCHMARK(kind, run, n)                                   \
  void BM_Frontiers_##kind##_##n(benchmark::State& state) { run(state, n); } \
  BENCHMARK(BM_Frontiers_##kind##_##n)->Unit(benchmark::kMillisecond)

namespace {
TRAVKIT_FRONTIER_BENCHMARK(Full, run_full, 2000);
TRAVKIT_FRONTIER_BENCHMARK(Full, run_full, 4000);
TRAVKIT_FRONTIER_BENCHMARK(Naive, run_naive, 2000);
TRAVKIT_FRONTIER_BENCHMARK(Naive, run_naive, 4000);
TRAVKIT_FRONTIER_BENCHMARK(Incremental, run_incremental, 2000);
TRAVKIT_FRONTIER_BENCHMARK(Incremental, run_incremental, 4000);
}  // namespace
