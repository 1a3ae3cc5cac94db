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

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
