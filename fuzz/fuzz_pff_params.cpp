// pff::Filter with PffParams from the input (validate() may throw
// travkit::Error) and a cloud of raw floats, NaN and inf bit patterns
// included, processed as a std::vector of points, with and without IMU
// levelling; every point must be counted once, and classify() and the
// ScanVector must work on whatever the frame left.
//
// Input: the PffParams of pff_params_input.hpp, u8 flags (bit 0: a gravity
// vector of 3 raw floats follows), then x, y, z floats per point (at most
// 4096 points).
#include <array>
#include <cstdint>
#include <vector>

#include "fuzz_input.hpp"
#include "pff_params_input.hpp"
#include "travkit/pff/filter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const travkit::pff::PffParams params = travkit_fuzz::take_pff_params(in);
  const std::uint8_t flags = in.take<std::uint8_t>();
  const bool levelled = (flags & 1u) != 0;
  Eigen::Vector3f gravity(0.0f, 0.0f, 9.81f);
  if (levelled) gravity = Eigen::Vector3f(in.take<float>(), in.take<float>(), in.take<float>());
  std::vector<std::array<float, 3>> cloud;
  while (in.remaining() >= 3 * sizeof(float) && cloud.size() < 4096) {
    cloud.push_back({in.take<float>(), in.take<float>(), in.take<float>()});
  }

  try {
    travkit::pff::Filter filter(params);
    try {
      const travkit::LaserScan& scan = levelled ? filter.process(cloud, 2.0, gravity) : filter.process(cloud, 2.0);
      travkit_fuzz::check(scan.ranges.size() == filter.bins().size());
      travkit_fuzz::check(filter.stats().input_points == cloud.size());
      travkit_fuzz::check_frame_stats(filter.stats());
      for (const std::uint32_t w : filter.winners()) {
        travkit_fuzz::check(w < cloud.size() || w == travkit::pff::BinAccumulator::kNoPoint ||
                            w == travkit::pff::BinAccumulator::kVirtualWall);
      }
      for (const float r : scan.ranges) {
        // A hit is never nearer than range_min_m, nor is a wall; the filter
        // compares squares, so the check does too (with rounding slack).
        const float min2 = params.range_min_m * params.range_min_m;
        if (std::isfinite(r) && r != params.range_max_m + 1.0f) travkit_fuzz::check(r * r >= min2 * 0.998f);
      }
      (void)filter.scan_vector();
      for (std::size_t i = 0; i < cloud.size() && i < 64; ++i) {
        const auto c = filter.classify(cloud[i][0], cloud[i][1], cloud[i][2]);
        travkit_fuzz::check(c.bin == travkit::pff::AngleBins::kOutside || c.bin < filter.bins().size());
      }
    } catch (const travkit::Error&) {
      // A zero, non-finite or forward-pointing gravity vector: documented.
      travkit_fuzz::check(levelled);
    }
  } catch (const travkit::Error&) {
    // Invalid parameters: documented.
  }
  return 0;
}
