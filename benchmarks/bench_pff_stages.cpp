// Where a PFF frame's time goes, stage by stage, on the Table II frames of
// bench_pff: each benchmark runs the stages of pff::Filter's block loop up
// to one more than the last (stage 1: classify; + keep: the compaction of
// the kept points; + angles: their fast angle and bin; + exact edges: the
// exact rule where the fast angle is too near an edge; + bins: the nearest
// obstacle, floor and hole points per bin), and BM_Pff the whole frame
// (with the stair rule and the scan). The stream read is the same run's
// memory floor. Cumulative times, so the difference of two neighbours is
// one stage's cost.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <memory>

#include "pff_baselines.hpp"
#include "pff_frames.hpp"
#include "travkit/pff/pff.hpp"

namespace {

using bench::Row;
using bench::Sensor;
using travkit::pff::AngleBins;
using travkit::pff::BlockKernel;

const bench::Frame& frame(const Row& row) { return bench::cached_frame(row); }

template <class Cloud>
void per_point(benchmark::State& state, const Cloud& cloud) {
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(cloud.size()) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

enum class Stage { kClassify, kKeep, kAngles, kExactEdges, kBins };

/// The stages of Filter's block loop through `last`, over the whole blocks
/// of the cloud (the last, partial one is left out: at most 255 points).
template <class Cloud>
void run_stages(benchmark::State& state, const Row& row, const Cloud& cloud, Stage last) {
  const travkit::pff::PffParams& p = frame(row).params;
  const travkit::pff::Filter filter(p);
  const AngleBins& bins = filter.bins();
  const AngleBins::FastPath fast = bins.fast_path();
  const travkit::pff::PointTransform transform = travkit::pff::PointTransform::from(p.T_base_sensor);
  const travkit::pff::BlockSetup setup{transform,        p.range_min_m * p.range_min_m, p.range_max_m * p.range_max_m,
                                       p.robot_height_m, p.min_obstacle_height_m,       -p.hole_depth_m,
                                       p.floor_tolerance_m, p.detect_holes};
  const auto kernel = std::make_unique<BlockKernel>();
  BlockKernel& k = *kernel;
  travkit::pff::BinAccumulator accumulator;
  const travkit::StridedFloatReader reader = travkit::array_reader(cloud.data());
  const std::size_t blocks = cloud.size() / BlockKernel::kSize;
  for (auto _ : state) {
    accumulator.reset(bins.size(), p.detect_holes ? cloud.size() : 0, p, float(transform.translation().z()));
    std::size_t kept = 0;
    travkit::StridedFloatReader in = reader;
    for (std::size_t b = 0; b < blocks; ++b, in.first += BlockKernel::kSize * in.step) {
      k.classify(in, setup);
      kept += k.obstacles;
      if (last == Stage::kClassify) continue;
      k.keep(BlockKernel::kSize);
      kept += k.kept_count;
      if (last == Stage::kKeep) continue;
      k.bin_kept(fast);
      if (last == Stage::kAngles) continue;
      for (std::size_t j = 0; j < k.kept_count; ++j) {
        if (k.kept_bin[j] >= 0) continue;
        const std::uint32_t bin = bins.bin_from_u(k.kept_u[j], k.kept_x[j], k.kept_y[j]);
        k.kept_bin[j] = bin == AngleBins::kOutside ? -1 : static_cast<std::int32_t>(bin);
      }
      if (last == Stage::kExactEdges) continue;
      accumulator.add_kept(k.kept_count, k.slot, k.kept_bin, k.kind, k.d2, k.z,
                           static_cast<std::uint32_t>(b * BlockKernel::kSize));
    }
    benchmark::DoNotOptimize(kept);
    benchmark::DoNotOptimize(accumulator.nearest_d2(0));
  }
  per_point(state, cloud);
}

template <class Cloud>
void run_pff(benchmark::State& state, const Row& row, const Cloud& cloud) {
  travkit::pff::Filter filter(frame(row).params);
  for (auto _ : state) benchmark::DoNotOptimize(filter.process(cloud).ranges.data());
  per_point(state, cloud);
}

template <class Cloud>
void run_stream(benchmark::State& state, const Cloud& cloud) {
  for (auto _ : state) benchmark::DoNotOptimize(bench::stream_read(cloud));
  per_point(state, cloud);
}

constexpr Row kCamera60_NoStairs{Sensor::kCamera, 60.0f, false}, kCamera60_Stairs{Sensor::kCamera, 60.0f, true},
    kVlp360_NoStairs{Sensor::kVlp16, 360.0f, false}, kVlp360_Stairs{Sensor::kVlp16, 360.0f, true};

// Numbered so the default (alphabetical within a row) order is the stage order.
#define TRAVKIT_STAGE_ROW(name, row, member)                                                                        \
  void BM_##name##_0_StreamRead(benchmark::State& s) { run_stream(s, frame(row).member); }                         \
  void BM_##name##_1_Classify(benchmark::State& s) { run_stages(s, row, frame(row).member, Stage::kClassify); }    \
  void BM_##name##_2_Keep(benchmark::State& s) { run_stages(s, row, frame(row).member, Stage::kKeep); }            \
  void BM_##name##_3_Angles(benchmark::State& s) { run_stages(s, row, frame(row).member, Stage::kAngles); }        \
  void BM_##name##_4_ExactEdges(benchmark::State& s) { run_stages(s, row, frame(row).member, Stage::kExactEdges); } \
  void BM_##name##_5_Bins(benchmark::State& s) { run_stages(s, row, frame(row).member, Stage::kBins); }            \
  void BM_##name##_6_Pff(benchmark::State& s) { run_pff(s, row, frame(row).member); }                              \
  BENCHMARK(BM_##name##_0_StreamRead);                                                                            \
  BENCHMARK(BM_##name##_1_Classify);                                                                              \
  BENCHMARK(BM_##name##_2_Keep);                                                                                  \
  BENCHMARK(BM_##name##_3_Angles);                                                                                \
  BENCHMARK(BM_##name##_4_ExactEdges);                                                                            \
  BENCHMARK(BM_##name##_5_Bins);                                                                                  \
  BENCHMARK(BM_##name##_6_Pff)

TRAVKIT_STAGE_ROW(Camera60_NoStairs, kCamera60_NoStairs, camera);
TRAVKIT_STAGE_ROW(Camera60_Stairs, kCamera60_Stairs, camera);
TRAVKIT_STAGE_ROW(Vlp360_NoStairs, kVlp360_NoStairs, lidar);
TRAVKIT_STAGE_ROW(Vlp360_Stairs, kVlp360_Stairs, lidar);

}  // namespace
