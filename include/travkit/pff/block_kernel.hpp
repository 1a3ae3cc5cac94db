#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "travkit/core/point_traits.hpp"
#include "travkit/core/strided_reader.hpp"
#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/fast_atan2.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/point_transform.hpp"
#include "travkit/pff/vector_kernel.hpp"

namespace travkit::pff {

/// The frame's constants for stage 1.
struct BlockSetup {
  PointTransform transform;
  float range_min2, range_max2;  ///< squared horizontal range limits [m^2]
  float robot_height, min_obstacle, floor_low, floor_high;  ///< band limits [m]
  bool keep_floor;  ///< floor points are stored (holes on) or only counted
};

/// PFF's per-point work over one block of points: two loops the compiler
/// vectorises at the baseline ISA (SSE2 on x86-64, NEON on aarch64; AVX2
/// where the CPU has it, vector_kernel.hpp) and one scalar loop between:
///
/// 1. classify(): stage 1 (Sec. III-A). Per point the fused sensor-to-scan
///    transform, the range and band tests, the counts, and its kind
///    (PointCode::kObstacle, kFloor, kHole, or 0 when dropped), branch-free
///    with a constant trip count. The points are read in place through a
///    StridedFloatReader (an array of points, a PointCloud2 row) or from the
///    padded copy in_x, in_y, in_z (a last, partial block, other clouds): a
///    runtime stride vectorises as element-wise loads, while a compile-time
///    stride of 12 or 28 bytes would need the shuffles of an interleaved
///    load, which SSE2 lacks for groups of three. In indoor frames half the
///    points or more are dropped here, before any angle is computed.
/// 2. keep(): the indices of the kept points, written without a branch (each
///    index is stored, and the count advances only for a kept point).
/// 3. bin_kept(): the fast angle and bin of the kept points; where the angle
///    lies within its error of an edge, or outside the field of view, the
///    bin is -1 and the caller asks AngleBins::bin_from_u.
struct BlockKernel {
  static constexpr std::size_t kSize = 256;

  alignas(64) float x[kSize];   ///< scan-frame x [m]
  alignas(64) float y[kSize];   ///< scan-frame y [m]
  alignas(64) float z[kSize];   ///< height above the floor [m]
  alignas(64) float d2[kSize];  ///< squared horizontal distance [m^2]
  alignas(64) std::int32_t kind[kSize];
  // Kept points, in block order.
  alignas(64) std::int32_t slot[kSize];   ///< their index in the block
  alignas(64) float kept_x[kSize];
  alignas(64) float kept_y[kSize];
  alignas(64) float kept_u[kSize];        ///< AngleBins::position of the fast angle
  alignas(64) std::int32_t kept_bin[kSize];
  // The input, for the padded and copied paths.
  alignas(64) float in_x[kSize];
  alignas(64) float in_y[kSize];
  alignas(64) float in_z[kSize];
  std::size_t kept_count = 0;
  /// Counts of the last classify(), over all kSize lanes (floors: also
  /// those only counted, with holes off).
  std::uint32_t invalid = 0, out_of_range = 0, obstacles = 0, floors = 0, holes = 0;

  /// Out of line (vector_kernel.hpp): inlined into a large caller, the loop
  /// can lose its vectorisation, and a call per block costs nothing.
  TRAVKIT_PFF_VECTOR_KERNEL(classify, (const StridedFloatReader& in, const BlockSetup& s), (in, s))
  TRAVKIT_PFF_VECTOR_KERNEL(bin_lanes, (const AngleBins::FastPath& f), (f))

 private:
  TRAVKIT_PFF_ALWAYS_INLINE void classify_loop(const StridedFloatReader& in, const BlockSetup& s) noexcept {
    const Eigen::Matrix3f& r = s.transform.rotation();
    const float r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2),
                r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
    const float tz = s.transform.translation().z();
    // Every constant in a local: the loop then reads no memory but the points.
    const float range_min2 = s.range_min2, range_max2 = s.range_max2, robot_height = s.robot_height,
                min_obstacle = s.min_obstacle, floor_low = s.floor_low, floor_high = s.floor_high;
    const std::int32_t floor_kind = s.keep_floor ? std::int32_t(PointCode::kFloor) : 0;
    // Masks (0 or -1) from the quiet comparisons, which cannot trap on NaN,
    // combined with &, | and ~: a branch, a short-circuit or a comparison
    // that may trap keeps a loop from vectorising. `b ? -1 : 0` is the
    // comparison's own vector mask; -int(b) would cost two more operations.
    const auto mask = [](bool b) -> std::int32_t { return b ? -1 : 0; };
    std::int32_t n_invalid = 0, n_dropped = 0, n_obstacle = 0, n_floor = 0, n_hole = 0;
    for (std::size_t i = 0; i < kSize; ++i) {
      const float sx = in.x(i), sy = in.y(i), sz = in.z(i);
      // The scan frame's origin is under the sensor: no horizontal offset.
      const float px = r00 * sx + r01 * sy + r02 * sz;
      const float py = r10 * sx + r11 * sy + r12 * sz;
      const float pz = r20 * sx + r21 * sy + r22 * sz + tz;
      const float dist2 = px * px + py * py;
      // x * 0 is 0 for finite x and NaN for inf and NaN.
      const std::int32_t finite = mask(sx * 0.0f + sy * 0.0f + sz * 0.0f == 0.0f);
      const std::int32_t kept = finite & mask(std::isgreaterequal(dist2, range_min2)) & mask(std::isless(dist2, range_max2));
      // At z == floor_tolerance == min_obstacle a point is an obstacle.
      const std::int32_t obstacle = mask(std::isgreaterequal(pz, min_obstacle)) & mask(std::islessequal(pz, robot_height));
      const std::int32_t floor = ~obstacle & mask(std::isgreaterequal(pz, floor_low)) & mask(std::islessequal(pz, floor_high));
      const std::int32_t hole = mask(std::isless(pz, floor_low));
      n_invalid -= ~finite;
      n_dropped -= ~kept;
      n_obstacle -= kept & obstacle;
      n_floor -= kept & floor;
      n_hole -= kept & hole;
      kind[i] = kept & ((obstacle & std::int32_t(PointCode::kObstacle)) | (floor & floor_kind) |
                        (hole & std::int32_t(PointCode::kHole)));
      x[i] = px;
      y[i] = py;
      z[i] = pz;
      d2[i] = dist2;
    }
    invalid = std::uint32_t(n_invalid);
    out_of_range = std::uint32_t(n_dropped - n_invalid);
    obstacles = std::uint32_t(n_obstacle);
    floors = std::uint32_t(n_floor);
    holes = std::uint32_t(n_hole);
  }


 public:
  /// classify() over the first `count` points of a padded copy in in_x,
  /// in_y, in_z; the padding counts as invalid and is taken off again.
  void classify_copy(std::size_t count, const BlockSetup& s) noexcept {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = count; i < kSize; ++i) in_x[i] = in_y[i] = in_z[i] = kNaN;
    const auto offset = [this](const float* axis) {
      return static_cast<std::uint32_t>(reinterpret_cast<const std::uint8_t*>(axis) -
                                        reinterpret_cast<const std::uint8_t*>(in_x));
    };
    classify({reinterpret_cast<const std::uint8_t*>(in_x), sizeof(float), 0, offset(in_y), offset(in_z)}, s);
    invalid -= std::uint32_t(kSize - count);
  }

  /// The kept points among the first `count`.
  void keep(std::size_t count) noexcept {
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) {
      slot[n] = static_cast<std::int32_t>(i);
      n += kind[i] != 0 ? 1 : 0;
    }
    kept_count = n;
  }

  /// 0, 1, 2, ...: the order that visits every point of a block.
  static const std::int32_t* every_index() noexcept {
    static constexpr auto kEvery = [] {
      std::array<std::int32_t, kSize> order{};
      for (std::size_t i = 0; i < kSize; ++i) order[i] = static_cast<std::int32_t>(i);
      return order;
    }();
    return kEvery.data();
  }

  /// The fast bins of the kept points.
  void bin_kept(const AngleBins::FastPath& f) noexcept {
    for (std::size_t j = 0; j < kept_count; ++j) {
      kept_x[j] = x[slot[j]];
      kept_y[j] = y[slot[j]];
    }
    bin_lanes(f);
  }

 private:
  TRAVKIT_PFF_ALWAYS_INLINE void bin_lanes_loop(const AngleBins::FastPath& f) noexcept {
    const float angle_min = f.angle_min, inv_increment = f.inv_increment, margin = f.margin;
    const float fov_low = f.full_circle ? -1.0f : f.fov_low;
    const float fov_high = f.full_circle ? std::numeric_limits<float>::max() : f.fov_high;
    const float wrap = f.wrap;
    const std::int32_t count = f.count;
    const auto mask = [](bool b) { return -static_cast<std::int32_t>(b); };
    // Rounded up to a whole number of vectors; lanes past kept_count are ignored.
    const std::size_t lanes = (kept_count + 7) & ~std::size_t(7);
    for (std::size_t j = 0; j < lanes; ++j) {
      const float u = (fast_atan2(kept_y[j], kept_x[j]) - angle_min) * inv_increment + 0.5f;
      // Truncation is the floor for u > 0, and one instruction where floor()
      // is a call without SSE4.1.
      const auto k = static_cast<std::int32_t>(travkit::detail::select_bits(std::isgreater(u, 0.0f), u, 0.0f));
      const float frac = u - static_cast<float>(k);
      const std::int32_t safe = mask(std::isgreaterequal(frac, margin)) & mask(std::islessequal(frac, 1.0f - margin)) &
                                mask(std::islessequal(u, wrap)) & mask(std::isgreaterequal(u, fov_low)) &
                                mask(std::islessequal(u, fov_high)) & mask(k < count);
      kept_u[j] = u;
      kept_bin[j] = (safe & k) | ~safe;
    }
  }
};

}  // namespace travkit::pff
