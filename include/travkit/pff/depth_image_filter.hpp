#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/bin_accumulator.hpp"
#include "travkit/pff/block_kernel.hpp"
#include "travkit/pff/fast_atan2.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/pff/point_transform.hpp"
#include "travkit/pff/scan_conversion.hpp"
#include "travkit/sensors/depth_camera.hpp"

namespace travkit::pff {

/// PFF straight from a depth image, without building a cloud. Every pixel's
/// ray is fixed, and in the scan frame (origin under the sensor) a point's
/// horizontal angle does not depend on its depth, so the constructor
/// computes once per pixel the ray's vertical component, its squared
/// horizontal length and its angle bin (exact, see AngleBins). A frame then
/// costs, per pixel, a depth load, three multiplies for height and squared
/// distance and the band tests: no trigonometry, no square root.
///
/// `params.T_base_sensor` is the pose of the camera's optical frame (z
/// forward, x right, y down), e.g. T_base_camera * sensors::T_body_optical().
/// Depth pixels that are 0, NaN, or outside the intrinsics' [range_min_m,
/// range_max_m] are invalid (counted in dropped_invalid). Levelling with an
/// IMU gravity vector rebuilds the tables whenever the rotation changes,
/// which costs a few frames of the fixed-mount path (docs/benchmarks.md).
class DepthImageFilter {
 public:
  /// \throw travkit::Error when params or intrinsics fail validate().
  DepthImageFilter(const PffParams& params, const sensors::PinholeIntrinsics& intrinsics)
      : params_((params.validate(), params)), rays_(intrinsics), bins_(params.fov_deg, params.resolution_deg) {
    build_tables(PointTransform::from(params_.T_base_sensor));
  }

  /// Filters a depth image of intrinsics' size; `depth` in units of the
  /// intrinsics' depth_scale (millimetres for 0.001).
  /// \throw travkit::Error when width or height differ from the intrinsics.
  const LaserScan& process(const std::uint16_t* depth, std::size_t width, std::size_t height, double stamp = 0.0) {
    use_transform(PointTransform::from(params_.T_base_sensor));
    return run(depth, width, height, stamp, rays_.intrinsics().depth_scale);
  }
  /// The same for depth in metres.
  const LaserScan& process(const float* depth_m, std::size_t width, std::size_t height, double stamp = 0.0) {
    use_transform(PointTransform::from(params_.T_base_sensor));
    return run(depth_m, width, height, stamp, 1.0f);
  }
  /// Levelled by an accelerometer's gravity reading in the optical frame.
  template <class Depth>
  const LaserScan& process(const Depth* depth, std::size_t width, std::size_t height, double stamp,
                           const Eigen::Vector3f& gravity_in_sensor) {
    static_assert(std::is_same_v<Depth, std::uint16_t> || std::is_same_v<Depth, float>,
                  "DepthImageFilter: depth pixels are std::uint16_t (scaled by depth_scale) or float metres");
    use_transform(PointTransform::levelled(params_.T_base_sensor, gravity_in_sensor));
    const float scale = std::is_floating_point_v<Depth> ? 1.0f : rays_.intrinsics().depth_scale;
    return run(depth, width, height, stamp, scale);
  }

  [[nodiscard]] const LaserScan& scan() const noexcept { return scan_; }
  [[nodiscard]] const FrameStats& stats() const noexcept { return stats_; }
  /// Per beam, the row-major pixel index that gave its range, or
  /// BinAccumulator::kNoPoint / kVirtualWall.
  [[nodiscard]] const std::vector<std::uint32_t>& winners() const noexcept { return accumulator_.winners(); }
  /// Per beam, what the stair rule decided (see Filter::wall_reasons).
  [[nodiscard]] const std::vector<WallReason>& wall_reasons() const noexcept { return accumulator_.wall_reasons(); }
  [[nodiscard]] Pose3d T_base_scan() const noexcept { return PointTransform::scan_origin_in_base(params_.T_base_sensor); }
  [[nodiscard]] const PffParams& params() const noexcept { return params_; }

 private:
  static constexpr std::size_t kBlock = BlockKernel::kSize;

  void use_transform(const PointTransform& t) {
    if (t.rotation() != transform_.rotation() || t.translation() != transform_.translation()) build_tables(t);
  }

  void build_tables(const PointTransform& t) {
    transform_ = t;
    const std::size_t n = rays_.size();
    vertical_.resize(n);
    horizontal_squared_.resize(n);
    bin_.resize(n);
    // With IMU levelling this runs on every frame whose gravity reading
    // changed, so it is written for speed: the rays of a block rotated in one
    // vectorised pass (squared lengths, so no sqrt), their fast bins in
    // another (BlockKernel), and the exact rule only for pixels near an edge.
    // Every bin is the one exact_bin_of would give.
    const AngleBins::FastPath fast = bins_.fast_path();
    BlockKernel& k = *kernel_;
    for (std::size_t first = 0; first < n; first += kBlock) {
      const std::size_t count = std::min(kBlock, n - first);
      rotate_rays(t.rotation(), first, count, k.kept_x, k.kept_y);
      k.kept_count = count;
      k.bin_lanes(fast);
      for (std::size_t i = 0; i < count; ++i) {
        const float x = k.kept_x[i], y = k.kept_y[i];
        // A non-finite ray (a degenerate focal length) has no direction.
        const bool exact = k.kept_bin[i] < 0 && std::isfinite(x) && std::isfinite(y);
        bin_[first + i] = exact ? bins_.bin_from_u(k.kept_u[i], x, y)
                                : k.kept_bin[i] < 0 ? AngleBins::kOutside : std::uint32_t(k.kept_bin[i]);
      }
    }
  }

  /// Pixels [first, first + count): the rotated ray's vertical component
  /// and squared horizontal length into the tables, its horizontal
  /// components into x and y.
  TRAVKIT_PFF_VECTOR_KERNEL(rotate_rays,
                            (const Eigen::Matrix3f& r, std::size_t first, std::size_t count, float* __restrict x,
                             float* __restrict y),
                            (r, first, count, x, y))
  TRAVKIT_PFF_ALWAYS_INLINE void rotate_rays_loop(const Eigen::Matrix3f& r, std::size_t first, std::size_t count,
                                                  float* __restrict x, float* __restrict y) noexcept {
    const float r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
    const float r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
    const float* __restrict ray_x = rays_.ray_x() + first;
    const float* __restrict ray_y = rays_.ray_y() + first;
    float* __restrict vertical = vertical_.data() + first;
    float* __restrict horizontal_squared = horizontal_squared_.data() + first;
    for (std::size_t i = 0; i < count; ++i) {
      x[i] = r00 * ray_x[i] + r01 * ray_y[i] + r02;
      y[i] = r10 * ray_x[i] + r11 * ray_y[i] + r12;
      vertical[i] = r20 * ray_x[i] + r21 * ray_y[i] + r22;
      horizontal_squared[i] = x[i] * x[i] + y[i] * y[i];
    }
  }

  template <class Depth>
  const LaserScan& run(const Depth* depth, std::size_t width, std::size_t height, double stamp, float scale) {
    if (width != rays_.width() || height != rays_.height()) {
      detail::throw_error("DepthImageFilter: image is ", width, " x ", height, " but the intrinsics are ",
                          rays_.width(), " x ", rays_.height());
    }
    const std::size_t n = width * height;
    if (n > 0 && depth == nullptr) detail::throw_error("DepthImageFilter: depth is null");
    stats_ = FrameStats{};
    stats_.input_points = n;
    accumulator_.reset(bins_.size(), params_.detect_holes ? n : 0, params_, transform_.translation().z());
    counts_.fill(0);
    for (std::size_t first = 0; first < n; first += kBlock) {
      accumulate_block(depth, first, std::min(kBlock, n - first), scale);
    }
    finish_frame(counts_, accumulator_, bins_, params_, stamp, stats_, scan_);
    return scan_;
  }

  /// Stage 1 over one block of pixels (depths already in metres in
  /// `pixels.depth`): like BlockKernel::classify, branch-free with a
  /// constant trip count, into the kernel's kind, d2 and z. The field of
  /// view is already in the bin table.
  struct Pixels {
    alignas(64) float depth[kBlock];
    // Padded copies of the tables for a last, partial block.
    alignas(64) float vertical[kBlock];
    alignas(64) float horizontal_squared[kBlock];
    alignas(64) std::uint32_t bin[kBlock];
  };

  TRAVKIT_PFF_VECTOR_KERNEL(classify,
                            (const float* __restrict vertical_in, const float* __restrict horizontal_squared_in,
                             const std::uint32_t* __restrict bin_in, BlockKernel& k),
                            (vertical_in, horizontal_squared_in, bin_in, k))
  TRAVKIT_PFF_ALWAYS_INLINE void classify_loop(const float* __restrict vertical_in,
                                               const float* __restrict horizontal_squared_in,
                                               const std::uint32_t* __restrict bin_in, BlockKernel& k) noexcept {
    const float tz = transform_.translation().z();
    const float depth_min = rays_.intrinsics().range_min_m, depth_max = rays_.intrinsics().range_max_m;
    const float range_min2 = params_.range_min_m * params_.range_min_m;
    const float range_max2 = params_.range_max_m * params_.range_max_m;
    const float min_obstacle = params_.min_obstacle_height_m, robot_height = params_.robot_height_m;
    const float floor_low = -params_.hole_depth_m, floor_high = params_.floor_tolerance_m;
    const std::int32_t floor_kind = params_.detect_holes ? std::int32_t(PointCode::kFloor) : 0;
    const float* __restrict depth = pixels_->depth;
    const auto mask = [](bool v) { return -static_cast<std::int32_t>(v); };
    std::int32_t n_invalid = 0, n_range = 0, n_fov = 0, n_obstacle = 0, n_floor = 0, n_hole = 0;
    for (std::size_t i = 0; i < kBlock; ++i) {
      const float d = depth[i];
      const float dist2 = d * d * horizontal_squared_in[i];
      const float height = d * vertical_in[i] + tz;
      // Zero is "no return" whatever the minimum depth (0 is allowed there).
      const std::int32_t valid =
          mask(std::isgreater(d, 0.0f)) & mask(std::isgreaterequal(d, depth_min)) & mask(std::islessequal(d, depth_max));
      const std::int32_t in_range = valid & mask(std::isgreaterequal(dist2, range_min2)) & mask(std::isless(dist2, range_max2));
      const std::int32_t obstacle = mask(std::isgreaterequal(height, min_obstacle)) & mask(std::islessequal(height, robot_height));
      const std::int32_t floor = ~obstacle & mask(std::isgreaterequal(height, floor_low)) & mask(std::islessequal(height, floor_high));
      const std::int32_t hole = mask(std::isless(height, floor_low));
      // A floor point with holes off is counted as floor before the field of view is asked.
      const std::int32_t counted_floor = in_range & floor & (mask(floor_kind == 0) | mask(bin_in[i] != AngleBins::kOutside));
      const std::int32_t kept = in_range & mask(bin_in[i] != AngleBins::kOutside);
      n_invalid -= ~valid;
      n_range -= valid & ~in_range;
      n_fov -= in_range & (obstacle | hole | (floor & mask(floor_kind != 0))) & ~kept;
      n_obstacle -= kept & obstacle;
      n_floor -= counted_floor;
      n_hole -= kept & hole;
      k.kind[i] = kept & ((obstacle & std::int32_t(PointCode::kObstacle)) | (floor & floor_kind) |
                          (hole & std::int32_t(PointCode::kHole)));
      k.d2[i] = dist2;
      k.z[i] = height;
    }
    counts_[std::size_t(PointCode::kInvalid)] += std::uint32_t(n_invalid);
    counts_[std::size_t(PointCode::kRange)] += std::uint32_t(n_range);
    counts_[std::size_t(PointCode::kFov)] += std::uint32_t(n_fov);
    counts_[std::size_t(PointCode::kObstacle)] += std::uint32_t(n_obstacle);
    counts_[std::size_t(PointCode::kFloor)] += std::uint32_t(n_floor);
    counts_[std::size_t(PointCode::kHole)] += std::uint32_t(n_hole);
  }

  /// Stage 1 for a block of pixels, then stage 2 for the kept ones.
  template <class Depth>
  void accumulate_block(const Depth* depth, std::size_t first, std::size_t count, float scale) {
    Pixels& p = *pixels_;
    BlockKernel& k = *kernel_;
    for (std::size_t i = 0; i < count; ++i) p.depth[i] = static_cast<float>(depth[first + i]) * scale;
    const float* vertical = vertical_.data() + first;
    const float* horizontal_squared = horizontal_squared_.data() + first;
    const std::uint32_t* bin = bin_.data() + first;
    if (count < kBlock) {
      // The last block: pad so the kernel may read a whole block; depth 0 is invalid.
      std::fill(p.depth + count, p.depth + kBlock, 0.0f);
      std::copy(vertical, vertical + count, p.vertical);
      std::copy(horizontal_squared, horizontal_squared + count, p.horizontal_squared);
      std::copy(bin, bin + count, p.bin);
      vertical = p.vertical;
      horizontal_squared = p.horizontal_squared;
      bin = p.bin;
    }
    classify(vertical, horizontal_squared, bin, k);
    counts_[std::size_t(PointCode::kInvalid)] -= kBlock - count;
    // A depth image's kinds come in long runs (rows of floor, of wall, of no
    // return), so every pixel is visited and the skip of a dropped one (bin
    // -1) is a branch the CPU predicts: cheaper here than gathering the kept.
    for (std::size_t i = 0; i < kBlock; ++i) k.kept_bin[i] = k.kind[i] != 0 ? static_cast<std::int32_t>(bin[i]) : -1;
    accumulator_.add_kept(count, BlockKernel::every_index(), k.kept_bin, k.kind, k.d2, k.z,
                          static_cast<std::uint32_t>(first));
  }

  PffParams params_;
  sensors::DepthRays rays_;
  AngleBins bins_;
  PointTransform transform_;
  std::vector<float> vertical_;     ///< z of each pixel's ray in the scan frame, per metre of depth
  std::vector<float> horizontal_squared_;  ///< squared horizontal length of each pixel's ray, per metre of depth
  std::vector<std::uint32_t> bin_;  ///< angle bin of each pixel, or AngleBins::kOutside
  BinAccumulator accumulator_;
  std::unique_ptr<Pixels> pixels_ = std::make_unique<Pixels>();
  std::unique_ptr<BlockKernel> kernel_ = std::make_unique<BlockKernel>();
  std::array<std::uint64_t, kPointCodes> counts_{};
  FrameStats stats_;
  LaserScan scan_;
};

}  // namespace travkit::pff
