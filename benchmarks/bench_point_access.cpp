// How fast travkit reads points from each input type, against a streaming
// read of a plain float array: the memory floor that any filter over the
// same cloud has to pay.
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <vector>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/pointcloud2_view.hpp"

namespace {

struct Vlp16LikePoint {  // 32 bytes, the layout of the real VLP-16 recording
  float x, y, z;
  std::uint8_t intensity, return_type;
  std::uint16_t channel;
  float azimuth, elevation, distance;
  std::uint32_t time_stamp;
};
static_assert(sizeof(Vlp16LikePoint) == 32);

std::vector<Vlp16LikePoint> make_points(std::size_t n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coordinate(-20.0f, 20.0f);
  std::vector<Vlp16LikePoint> points(n);
  for (auto& p : points) {
    p = Vlp16LikePoint{};
    p.x = coordinate(rng);
    p.y = coordinate(rng);
    p.z = coordinate(rng);
  }
  return points;
}

travkit::PointCloud2Layout vlp16_layout(std::size_t n) {
  travkit::PointCloud2Layout layout;
  layout.width = static_cast<std::uint32_t>(n);
  layout.point_step = 32;
  layout.row_step = static_cast<std::uint32_t>(32 * n);
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  return layout;
}

// Every benchmark sums x, y and z into three independent accumulators, so
// each measures access cost rather than one long floating-point add chain.

/// x + y + z over `cloud`, read through travkit::for_each_point.
template <class Cloud>
float sum_by_for_each(const Cloud& cloud) {
  float sx = 0, sy = 0, sz = 0;
  travkit::for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
    sx += x;
    sy += y;
    sz += z;
  });
  return sx + sy + sz;
}

/// One item per point, and the point count as N for Complexity().
void count_points(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}

void BM_StreamRead_StridedFloats(benchmark::State& state) {
  const auto points = make_points(static_cast<std::size_t>(state.range(0)));
  const float* raw = &points[0].x;
  const std::size_t n = points.size();
  for (auto _ : state) {
    float sx = 0, sy = 0, sz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sx += raw[8 * i];
      sy += raw[8 * i + 1];
      sz += raw[8 * i + 2];
    }
    benchmark::DoNotOptimize(sx + sy + sz);
  }
  count_points(state);
}

void BM_ForEachPoint_VectorOfStructs(benchmark::State& state) {
  const auto points = make_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(sum_by_for_each(points));
  count_points(state);
}

void BM_ForEachPoint_PointCloud2View(benchmark::State& state) {
  const auto points = make_points(static_cast<std::size_t>(state.range(0)));
  const auto layout = vlp16_layout(points.size());
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(points.data());
  for (auto _ : state) {
    const travkit::PointCloud2View view(layout, bytes, points.size() * sizeof(Vlp16LikePoint));
    benchmark::DoNotOptimize(sum_by_for_each(view));
  }
  count_points(state);
}

// What a caller gets by indexing the view point by point (bounds check and
// row/column division per point): the baseline for_each avoids.
void BM_IndexedAt_PointCloud2View(benchmark::State& state) {
  const auto points = make_points(static_cast<std::size_t>(state.range(0)));
  const auto layout = vlp16_layout(points.size());
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(points.data());
  for (auto _ : state) {
    const travkit::PointCloud2View view(layout, bytes, points.size() * sizeof(Vlp16LikePoint));
    float sx = 0, sy = 0, sz = 0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const Eigen::Vector3f p = view.at(i);
      sx += p.x();
      sy += p.y();
      sz += p.z();
    }
    benchmark::DoNotOptimize(sx + sy + sz);
  }
  count_points(state);
}

}  // namespace

BENCHMARK(BM_StreamRead_StridedFloats)->RangeMultiplier(10)->Range(3000, 300000)->Complexity(benchmark::oN);
BENCHMARK(BM_ForEachPoint_VectorOfStructs)->RangeMultiplier(10)->Range(3000, 300000)->Complexity(benchmark::oN);
BENCHMARK(BM_ForEachPoint_PointCloud2View)->RangeMultiplier(10)->Range(3000, 300000)->Complexity(benchmark::oN);
BENCHMARK(BM_IndexedAt_PointCloud2View)->RangeMultiplier(10)->Range(3000, 300000)->Complexity(benchmark::oN);
