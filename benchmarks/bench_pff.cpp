// Paper 000 Table II on simulated frames: PFF per frame for a camera (60 deg,
// 307,200 points) and a VLP-16 (360 and 180 deg, ~28,800 points), h_r = 40
// cm, without and with stairs. In the same binary and on the same frames:
// the streaming read of the cloud (the memory floor) and the naive
// converter most ROS users run today (pointcloud_to_laserscan's loop).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include "pff_baselines.hpp"
#include "pff_frames.hpp"
#include "travkit/pff/pff.hpp"

namespace {

using bench::Row;
using bench::Sensor;

const bench::Frame& frame(const Row& row) { return bench::cached_frame(row); }

template <class Cloud>
void report(benchmark::State& state, const Cloud& cloud) {
  const auto n = static_cast<std::int64_t>(cloud.size());
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["points"] = static_cast<double>(n);
  // Inverted rate of n * 1e-9 items per second: nanoseconds per point.
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Cloud>
void run_pff(benchmark::State& state, const Row& row, const Cloud& cloud) {
  travkit::pff::Filter filter(frame(row).params);
  for (auto _ : state) benchmark::DoNotOptimize(filter.process(cloud).ranges.data());
  state.counters["filled_beams"] = filter.stats().filled_bins;
  state.counters["wall_beams"] = filter.stats().wall_bins;
  report(state, cloud);
}

template <class Cloud>
void run_stream(benchmark::State& state, const Cloud& cloud) {
  for (auto _ : state) benchmark::DoNotOptimize(bench::stream_read(cloud));
  report(state, cloud);
}

template <class Cloud>
void run_naive(benchmark::State& state, const Row& row, const Cloud& cloud) {
  bench::NaiveScan naive(frame(row).params);
  for (auto _ : state) benchmark::DoNotOptimize(naive.process(cloud).data());
  report(state, cloud);
}

constexpr Row kCamera60_NoStairs{Sensor::kCamera, 60.0f, false}, kCamera60_Stairs{Sensor::kCamera, 60.0f, true},
    kVlp360_NoStairs{Sensor::kVlp16, 360.0f, false}, kVlp360_Stairs{Sensor::kVlp16, 360.0f, true},
    kVlp180_NoStairs{Sensor::kVlp16, 180.0f, false}, kVlp180_Stairs{Sensor::kVlp16, 180.0f, true};

#define TRAVKIT_TABLE2_ROW(name, row, member)                                                   \
  void BM_Pff_##name(benchmark::State& s) { run_pff(s, row, frame(row).member); }             \
  void BM_StreamRead_##name(benchmark::State& s) { run_stream(s, frame(row).member); }         \
  void BM_Naive_##name(benchmark::State& s) { run_naive(s, row, frame(row).member); }         \
  BENCHMARK(BM_Pff_##name);                                                                   \
  BENCHMARK(BM_StreamRead_##name);                                                            \
  BENCHMARK(BM_Naive_##name)

TRAVKIT_TABLE2_ROW(Camera60_NoStairs, kCamera60_NoStairs, camera);
TRAVKIT_TABLE2_ROW(Vlp360_NoStairs, kVlp360_NoStairs, lidar);
TRAVKIT_TABLE2_ROW(Vlp180_NoStairs, kVlp180_NoStairs, lidar);
TRAVKIT_TABLE2_ROW(Camera60_Stairs, kCamera60_Stairs, camera);
TRAVKIT_TABLE2_ROW(Vlp360_Stairs, kVlp360_Stairs, lidar);
TRAVKIT_TABLE2_ROW(Vlp180_Stairs, kVlp180_Stairs, lidar);

// The depth-image path against building the cloud first, on the camera
// frame with stairs.
void BM_PffDepth_Camera60(benchmark::State& state) {
  const bench::Frame& f = frame(kCamera60_Stairs);
  travkit::pff::DepthImageFilter filter(f.params, bench::camera_intrinsics());
  for (auto _ : state) benchmark::DoNotOptimize(filter.process(f.depth_mm.data(), 640, 480).ranges.data());
  report(state, f.depth_mm);
}
BENCHMARK(BM_PffDepth_Camera60);

void BM_DepthToCloudThenPff_Camera60(benchmark::State& state) {
  const bench::Frame& f = frame(kCamera60_Stairs);
  const travkit::sensors::DepthRays rays(bench::camera_intrinsics());
  travkit::pff::Filter filter(f.params);
  std::vector<Eigen::Vector3f> cloud;
  for (auto _ : state) {
    travkit::sensors::back_project(rays, f.depth_mm.data(), 640, 480, cloud);
    benchmark::DoNotOptimize(filter.process(cloud).ranges.data());
  }
  report(state, f.depth_mm);
}
BENCHMARK(BM_DepthToCloudThenPff_Camera60);

// Levelled by an IMU whose reading changes every frame, as on a moving
// robot: the depth path rebuilds its per-pixel tables each time, the cloud
// path transforms every point anyway.
Eigen::Vector3f camera_gravity(const bench::Frame& f, benchmark::IterationCount i) {
  const Eigen::Vector3f up = f.params.T_base_sensor.linear().cast<float>().transpose() * Eigen::Vector3f(0.0f, 0.0f, 9.81f);
  return up + Eigen::Vector3f(i % 2 == 0 ? 0.02f : -0.02f, 0.0f, 0.0f);
}

void BM_PffDepthLevelled_Camera60(benchmark::State& state) {
  const bench::Frame& f = frame(kCamera60_Stairs);
  travkit::pff::DepthImageFilter filter(f.params, bench::camera_intrinsics());
  benchmark::IterationCount i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(filter.process(f.depth_mm.data(), 640, 480, 0.0, camera_gravity(f, i++)).ranges.data());
  report(state, f.depth_mm);
}
BENCHMARK(BM_PffDepthLevelled_Camera60);

void BM_DepthToCloudThenPffLevelled_Camera60(benchmark::State& state) {
  const bench::Frame& f = frame(kCamera60_Stairs);
  const travkit::sensors::DepthRays rays(bench::camera_intrinsics());
  travkit::pff::Filter filter(f.params);
  std::vector<Eigen::Vector3f> cloud;
  benchmark::IterationCount i = 0;
  for (auto _ : state) {
    travkit::sensors::back_project(rays, f.depth_mm.data(), 640, 480, cloud);
    benchmark::DoNotOptimize(filter.process(cloud, 0.0, camera_gravity(f, i++)).ranges.data());
  }
  report(state, f.depth_mm);
}
BENCHMARK(BM_DepthToCloudThenPffLevelled_Camera60);

// PFF's cost against cloud size: VLP-16 frames of the stairs room repeated
// to N points, to show it is linear.
void BM_Pff_Complexity(benchmark::State& state) {
  const bench::Frame& f = frame(kVlp360_Stairs);
  std::vector<travkit::sim::LidarPoint> cloud;
  while (cloud.size() < std::size_t(state.range(0))) cloud.insert(cloud.end(), f.lidar.begin(), f.lidar.end());
  cloud.resize(std::size_t(state.range(0)));
  travkit::pff::Filter filter(f.params);
  for (auto _ : state) benchmark::DoNotOptimize(filter.process(cloud).ranges.data());
  state.SetComplexityN(state.range(0));
  report(state, cloud);
}
BENCHMARK(BM_Pff_Complexity)->RangeMultiplier(4)->Range(1 << 12, 1 << 20)->Complexity(benchmark::oN);

}  // namespace
