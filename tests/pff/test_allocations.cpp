// Counts heap allocations made while the filters run (the counter replaces
// the global operator new for this test program; it only counts).
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "travkit/pff/filter.hpp"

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
  const travkit_testing::AllocationWindow allocations;
  for (int round = 0; round < 3; ++round) {
    for (std::size_t k = 1; k < frames.size(); ++k) {
      filter.process(frames[k], double(k));
      filter.process(frames[k], double(k), gravity);
    }
  }
  CHECK(allocations.count() == 0);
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
  params.T_base_sensor = travkit::make_pose<double>(0.0, 0.0, 0.5, 0.0, 0.3, 0.0) * travkit::sensors::T_body_optical();
  travkit::pff::DepthImageFilter filter(params, k);
  const Eigen::Vector3f g1(0.0f, -9.0f, 3.0f), g2(0.5f, -9.5f, 2.0f);
  filter.process(frames[0].data(), k.width, k.height);
  filter.process(frames_m[0].data(), k.width, k.height);
  filter.process(frames[0].data(), k.width, k.height, 0.0, g1);
  const travkit_testing::AllocationWindow allocations;
  for (int round = 0; round < 2; ++round) {
    for (std::size_t f = 0; f < frames.size(); ++f) {
      filter.process(frames[f].data(), k.width, k.height, double(f));
      filter.process(frames_m[f].data(), k.width, k.height, double(f));
      filter.process(frames[f].data(), k.width, k.height, double(f), g1);
      filter.process(frames_m[f].data(), k.width, k.height, double(f), g2);  // rebuilds the tables
    }
  }
  CHECK(allocations.count() == 0);
  CHECK(filter.stats().obstacle_points > 0);
}
