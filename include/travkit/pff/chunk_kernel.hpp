#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "travkit/core/multiversion.hpp"
#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/fast_atan2.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/pff/point_transform.hpp"

namespace travkit::pff {


/// Stage 1 of PFF over a block of points in structure-of-arrays form: the
/// fused sensor-to-scan transform, the vertical bands and the range test,
/// without branches so the compiler vectorises the loop (SSE2 on any x86-64,
/// AVX2 where TRAVKIT_MULTIVERSION finds it, NEON on ARM: no CPU-specific
/// flags needed). The angle is left to the caller: in indoor frames most
/// points fall above h_r or on the floor, and only the kept ones need one,
/// so computing it for every lane cost more than it saved.
struct ChunkKernel {
  static constexpr std::size_t kSize = 256;

  // Inputs, filled by the caller.
  alignas(64) float x[kSize];
  alignas(64) float y[kSize];
  alignas(64) float z[kSize];
  // Outputs.
  alignas(64) float bx[kSize];     ///< base-frame x [m]
  alignas(64) float by[kSize];     ///< base-frame y [m]
  alignas(64) float d2[kSize];     ///< squared horizontal distance in the base frame [m^2]
  alignas(64) std::int32_t code[kSize];  ///< a PointCode up to kObstacle..kHole; the caller bins kept points

  /// Frame constants, set once per frame.
  struct Setup {
    PointTransform transform;
    float range_min2, range_max2;
    float robot_height, min_obstacle, floor_tolerance, hole_depth;
    bool holes;
  };

  /// Always runs the whole block: a constant trip count lets compilers
  /// vectorise even at -O2. Entries past the caller's count are ignored.
  TRAVKIT_MULTIVERSION void run(const Setup& s) noexcept {
    const Eigen::Matrix3f& r = s.transform.rotation();
    const float r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2),
                r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
    const float tx = s.transform.translation().x(), ty = s.transform.translation().y(),
                tz = s.transform.translation().z();
    // Every frame constant in a local, so the loop body reads no memory but
    // its own arrays.
    const float range_min2 = s.range_min2, range_max2 = s.range_max2;
    const float min_obstacle = s.min_obstacle, robot_height = s.robot_height;
    const float floor_low = -s.hole_depth, floor_high = s.floor_tolerance;
    const std::int32_t floor_code = s.holes ? 6 : 4;
    const float fmax = std::numeric_limits<float>::max();
    // The tests use the quiet comparisons (std::isless...), which cannot
    // trap on NaN, and the code is built with masks (0 or all ones) and
    // bitwise and/or: a branch, a short-circuit or a comparison that may
    // trap would keep the loop from vectorising.
    const auto mask = [](bool b) { return -static_cast<std::int32_t>(b); };
    const auto choose = [](std::int32_t m, std::int32_t a, std::int32_t b) { return (m & a) | (~m & b); };
    for (std::size_t i = 0; i < kSize; ++i) {
      const float px = r00 * x[i] + r01 * y[i] + r02 * z[i] + tx;
      const float py = r10 * x[i] + r11 * y[i] + r12 * z[i] + ty;
      const float pz = r20 * x[i] + r21 * y[i] + r22 * z[i] + tz;
      const float dist2 = px * px + py * py;
      const std::int32_t obstacle = mask(std::isgreaterequal(pz, min_obstacle)) & mask(std::islessequal(pz, robot_height));
      const std::int32_t floor = mask(std::isgreaterequal(pz, floor_low)) & mask(std::islessequal(pz, floor_high));
      const std::int32_t hole = mask(std::isless(pz, floor_low));
      const std::int32_t in_range = mask(std::isgreaterequal(dist2, range_min2)) & mask(std::isless(dist2, range_max2));
      const std::int32_t finite = mask(std::islessequal(std::fabs(x[i]), fmax)) & mask(std::islessequal(std::fabs(y[i]), fmax)) &
                                       mask(std::islessequal(std::fabs(z[i]), fmax));
      std::int32_t c = choose(floor, floor_code, 2);  // 2: the clearance band or above h_r
      c = choose(hole, 7, c);
      c = choose(obstacle, 5, c);  // before floor: at z == floor_tolerance == min_obstacle it is an obstacle
      code[i] = choose(finite, choose(in_range, c, 1), 0);
      bx[i] = px;
      by[i] = py;
      d2[i] = dist2;
    }
  }
};

/// Stage 2's angles for the kept points of a block, gathered by the caller
/// into structure-of-arrays form: the angle, the bin position u and the bin,
/// without branches so the loop vectorises. `bin` is -1 where u lies within
/// the angle's error of a bin or field-of-view edge (or outside the field of
/// view): the caller decides those with AngleBins::bin_from_u.
struct AngleKernel {
  static constexpr std::size_t kSize = ChunkKernel::kSize;

  alignas(64) float x[kSize];           ///< scan-frame x [m] of kept points
  alignas(64) float y[kSize];           ///< scan-frame y [m]
  alignas(64) float d2[kSize];          ///< squared horizontal distance [m^2]
  alignas(64) std::int32_t code[kSize]; ///< PointCode of the point
  alignas(64) std::int32_t slot[kSize]; ///< index of the point in its ChunkKernel block
  alignas(64) float u[kSize];           ///< AngleBins::position of the point's angle
  alignas(64) std::int32_t bin[kSize];  ///< bin, or -1 when the caller must decide

  /// Always the whole block, for the constant trip count; entries past the
  /// caller's count hold stale values and are ignored.
  TRAVKIT_MULTIVERSION void run(const AngleBins::FastPath& f) noexcept {
    const float angle_min = f.angle_min, inv_increment = f.inv_increment, margin = f.margin;
    const float fov_low = f.full_circle ? -1.0f : f.fov_low;
    const float fov_high = f.full_circle ? std::numeric_limits<float>::max() : f.fov_high;
    const float wrap = f.wrap;
    const std::int32_t count = f.count;
    const auto mask = [](bool b) { return -static_cast<std::int32_t>(b); };
    for (std::size_t j = 0; j < kSize; ++j) {
      const float position = (fast_atan2_lanes(y[j], x[j]) - angle_min) * inv_increment + 0.5f;
      // Truncation is the floor for position > 0, and one instruction where
      // floor() is a call without SSE4.1.
      const std::int32_t k =
          static_cast<std::int32_t>(travkit::detail::select_bits(std::isgreater(position, 0.0f), position, 0.0f));
      const float frac = position - static_cast<float>(k);
      const std::int32_t safe = mask(std::isgreaterequal(frac, margin)) & mask(std::islessequal(frac, 1.0f - margin)) &
                                     mask(std::islessequal(position, wrap)) & mask(std::isgreaterequal(position, fov_low)) &
                                     mask(std::islessequal(position, fov_high)) &
                                mask(k < count);
      u[j] = position;
      bin[j] = (safe & k) | (~safe & -1);
    }
  }
};

}  // namespace travkit::pff
