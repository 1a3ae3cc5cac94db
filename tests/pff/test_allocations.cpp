// Counts heap allocations made while the filter runs. Replacing the global
// operator new is program-wide; it only counts, so other tests are unaffected.
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "travkit/pff/filter.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// The replacement new takes memory from malloc, so its delete frees it;
// GCC cannot see that pairing across the replacement.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// The array and nothrow forms are replaced too: every unaligned new and delete must
// pair through malloc and free, or AddressSanitizer (rightly) reports an
// operator new[] freed by our delete as a mismatch.
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("process() allocates nothing after the first frame", "[pff][allocation]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> xy(-6.0f, 6.0f), z(-1.0f, 0.8f);
  std::vector<std::vector<Eigen::Vector3f>> frames(5);
  for (auto& frame : frames) {
    frame.resize(20000);
    for (auto& p : frame) p = {xy(rng), xy(rng), z(rng)};
  }
  travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(0.4f);
  travkit::pff::Filter filter(params);
  filter.process(frames[0]);
  const Eigen::Vector3f gravity(0.1f, -0.2f, 9.8f);
  filter.process(frames[0], 0.0, gravity);
  const long before = g_allocations.load();
  for (int round = 0; round < 3; ++round) {
    for (std::size_t k = 1; k < frames.size(); ++k) {
      filter.process(frames[k], double(k));
      filter.process(frames[k], double(k), gravity);
    }
  }
  CHECK(g_allocations.load() == before);
  CHECK(filter.stats().wall_bins > 0);  // the stair stage ran too
}

// DepthImageFilter owns the same kind of buffers plus its per-pixel tables;
// after the first frame nothing may allocate, not even when a new gravity
// reading makes it rebuild the tables (they keep their size).
#include "travkit/pff/depth_image_filter.hpp"

TEST_CASE("DepthImageFilter::process() allocates nothing after the first frame", "[pff][allocation][depth_image]") {
  const travkit::sensors::PinholeIntrinsics k = travkit::sensors::kinect_preset();
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> depth_mm(0, 6000);  // 0 and > 5000 mm are invalid pixels
  std::vector<std::vector<std::uint16_t>> frames(3, std::vector<std::uint16_t>(std::size_t(k.width) * k.height));
  std::vector<std::vector<float>> frames_m(3, std::vector<float>(frames[0].size()));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t i = 0; i < frames[f].size(); ++i) {
      frames[f][i] = static_cast<std::uint16_t>(depth_mm(rng));
      frames_m[f][i] = 0.001f * float(frames[f][i]);
    }
  }
  travkit::pff::PffParams params;
  params.T_base_sensor = travkit::make_pose<float>(0.0f, 0.0f, 0.5f, 0.0f, 0.3f, 0.0f) * travkit::sensors::T_body_optical();
  travkit::pff::DepthImageFilter filter(params, k);
  const Eigen::Vector3f g1(0.0f, -9.0f, 3.0f), g2(0.5f, -9.5f, 2.0f);
  filter.process(frames[0].data(), k.width, k.height);
  filter.process(frames_m[0].data(), k.width, k.height);
  filter.process(frames[0].data(), k.width, k.height, 0.0, g1);
  const long before = g_allocations.load();
  for (int round = 0; round < 2; ++round) {
    for (std::size_t f = 0; f < frames.size(); ++f) {
      filter.process(frames[f].data(), k.width, k.height, double(f));
      filter.process(frames_m[f].data(), k.width, k.height, double(f));
      filter.process(frames[f].data(), k.width, k.height, double(f), g1);
      filter.process(frames_m[f].data(), k.width, k.height, double(f), g2);  // rebuilds the tables
    }
  }
  CHECK(g_allocations.load() == before);
  CHECK(filter.stats().obstacle_points > 0);
}
