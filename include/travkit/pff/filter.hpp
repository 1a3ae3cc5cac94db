#pragma once
#include <array>
#include <cmath>
#include <memory>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/bin_accumulator.hpp"
#include "travkit/pff/block_kernel.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/pff/point_transform.hpp"
#include "travkit/pff/scan_conversion.hpp"
#include "travkit/pff/vertical_bands.hpp"

namespace travkit::pff {

/// The Point-cloud Fast Filter (paper 000, Sec. III): one pass over a cloud
/// of any type travkit reads, with the sensor-to-base transform (and, given
/// an IMU gravity vector, the tilt correction of paper 001 Sec. V-B) fused
/// into the loop, then the virtual walls and the scan.
///
///     travkit::pff::Filter pff(params);
///     const travkit::LaserScan& scan = pff.process(cloud, stamp);
///
/// The scan is expressed in the scan frame (see PointTransform): the base's
/// axes, with its origin on the floor under the sensor, so `T_base_scan()`
/// is the transform to publish with it. The filter owns its buffers: once a
/// frame of a given size has been seen, process() allocates nothing for
/// frames up to that size.
class Filter {
 public:
  /// \throw travkit::Error when params.validate() does.
  explicit Filter(const PffParams& params)
      : params_((params.validate(), params)), bins_(params.fov_deg, params.resolution_deg),
        bands_(VerticalBands::from(params)), transform_(PointTransform::from(params.T_base_sensor)) {}

  [[nodiscard]] const PffParams& params() const noexcept { return params_; }
  [[nodiscard]] const AngleBins& bins() const noexcept { return bins_; }

  /// A new sensor pose for the frames that follow (a tf lookup, a moving
  /// mount): only the pose changes, the bins, bands and buffers stay, so
  /// nothing is allocated. The next scan is the one a Filter built with this
  /// pose in its parameters would give.
  /// \throw travkit::Error as PffParams::validate_sensor_pose does; the pose is then unchanged.
  void set_T_base_sensor(const Pose3d& T_base_sensor) {
    PffParams::validate_sensor_pose(T_base_sensor);
    params_.T_base_sensor = T_base_sensor;
  }

  /// Filters one cloud into a scan stamped `stamp` [s]. The reference stays
  /// valid until the next call.
  template <class Cloud>
  const LaserScan& process(const Cloud& cloud, double stamp = 0.0) {
    transform_ = PointTransform::from(params_.T_base_sensor);
    return run(cloud, stamp);
  }

  /// The same, levelled first: `gravity_in_sensor` is the accelerometer's
  /// specific force at rest in the sensor frame (pointing up, any unit).
  /// Tilt comes from the IMU; heading and position from T_base_sensor (see
  /// PointTransform::levelled). \throw travkit::Error for a zero or
  /// non-finite gravity vector.
  template <class Cloud>
  const LaserScan& process(const Cloud& cloud, double stamp, const Eigen::Vector3f& gravity_in_sensor) {
    transform_ = PointTransform::levelled(params_.T_base_sensor, gravity_in_sensor);
    return run(cloud, stamp);
  }

  [[nodiscard]] const LaserScan& scan() const noexcept { return scan_; }
  [[nodiscard]] const FrameStats& stats() const noexcept { return stats_; }
  /// The paper's ScanVector of the last scan (allocates: not for the hot path).
  [[nodiscard]] std::vector<float> scan_vector() const { return to_scan_vector(scan_, params_.resolution_deg); }
  /// Per beam, the index of the input point that gave its range, or
  /// BinAccumulator::kNoPoint / kVirtualWall.
  [[nodiscard]] const std::vector<std::uint32_t>& winners() const noexcept { return accumulator_.winners(); }
  /// Per beam, what the stair rule decided (why a wall is there, or why a
  /// hole got none).
  [[nodiscard]] const std::vector<WallReason>& wall_reasons() const noexcept { return accumulator_.wall_reasons(); }
  /// The scan frame in the base frame: the sensor's footprint on the floor.
  [[nodiscard]] Pose3d T_base_scan() const noexcept { return PointTransform::scan_origin_in_base(params_.T_base_sensor); }
  /// The transform used by the last frame (sensor -> scan frame, levelled if asked).
  [[nodiscard]] const PointTransform& transform() const noexcept { return transform_; }

  /// Stage 1 alone, for pictures and tests: where a sensor-frame point ends
  /// up and why. `bin` is AngleBins::kOutside unless the point reaches stage 2.
  struct Classified {
    Eigen::Vector3f base;
    Band band;
    std::uint32_t bin;
    bool in_range;
  };
  [[nodiscard]] Classified classify(float x, float y, float z) const noexcept {
    const Eigen::Vector3f p = transform_.apply(x, y, z);
    const float d2 = p.x() * p.x() + p.y() * p.y();
    const bool in_range = d2 >= range_min_d2() && d2 < range_max_d2();
    // Invalid means a non-finite input coordinate, as process() counts it: a
    // finite point whose transform overflows is far (out of range), not invalid.
    const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
    const Band band = finite ? bands_.classify(p.z()) : Band::kInvalid;
    const bool kept = band == Band::kObstacle || band == Band::kFloor || band == Band::kHole;
    return {p, band, kept && in_range ? bins_.bin_of(p.x(), p.y()) : AngleBins::kOutside, in_range};
  }

 private:
  float range_min_d2() const noexcept { return params_.range_min_m * params_.range_min_m; }
  float range_max_d2() const noexcept { return params_.range_max_m * params_.range_max_m; }

  template <class Cloud>
  const LaserScan& run(const Cloud& cloud, double stamp) {
    const std::size_t n = cloud_size(cloud);
    stats_ = FrameStats{};
    stats_.input_points = n;
    accumulator_.reset(bins_.size(), params_.detect_holes ? n : 0, params_, transform_.translation().z());
    counts_.fill(0);
    setup_ = BlockSetup{transform_,           range_min_d2(),           range_max_d2(),
                        params_.robot_height_m, params_.min_obstacle_height_m, -params_.hole_depth_m,
                        params_.floor_tolerance_m, params_.detect_holes};
    fast_ = bins_.fast_path();
    for_each_block(cloud);
    finish_frame(counts_, accumulator_, bins_, params_, stamp, stats_, scan_);
    write_intensities(cloud);
    return scan_;
  }

  /// Stage 1 reads the cloud in place where its layout allows: an array of
  /// points with float x, y, z, or a PointCloud2 buffer of native FLOAT32
  /// (one run when dense, else a run per row). Anything else is converted
  /// through the kernel's padded copy.
  template <class Cloud>
  void for_each_block(const Cloud& cloud) {
    StridedFloatReader in{nullptr, 0, 0, 0, 0};
    std::size_t runs = 1, run_length = cloud_size(cloud), run_step = 0;
    if constexpr (detail::is_contiguous_cloud<Cloud>::value) {
      in = array_reader(cloud_traits<Cloud>::points(cloud));
    } else if constexpr (std::is_same_v<Cloud, PointCloud2View>) {
      in = cloud.float_reader();
      run_step = cloud.row_step();
      if (run_step != std::size_t(cloud.point_step()) * cloud.width()) {
        runs = cloud.height();
        run_length = cloud.width();
      }
    }
    if (in.first == nullptr) return copy_all(cloud);
    for (std::size_t run = 0; run < runs; ++run, in.first += run_step) read_run(in, run * run_length, run_length);
  }

  /// `count` points read through `in`, the first of them input point `first`.
  void read_run(StridedFloatReader in, std::size_t first, std::size_t count) {
    BlockKernel& k = *kernel_;
    constexpr std::size_t kSize = BlockKernel::kSize;
    std::size_t done = 0;
    for (; done + kSize <= count; done += kSize, in.first += kSize * in.step) {
      k.classify(in, setup_);
      accumulate_block(first + done, kSize);
    }
    const std::size_t rest = count - done;
    if (rest == 0) return;
    for (std::size_t i = 0; i < rest; ++i) {
      k.in_x[i] = in.x(i);
      k.in_y[i] = in.y(i);
      k.in_z[i] = in.z(i);
    }
    k.classify_copy(rest, setup_);
    accumulate_block(first + done, rest);
  }

  template <class Cloud>
  void copy_all(const Cloud& cloud) {
    BlockKernel& k = *kernel_;
    std::size_t filled = 0, first = 0;
    for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
      k.in_x[filled] = x;
      k.in_y[filled] = y;
      k.in_z[filled] = z;
      if (++filled == BlockKernel::kSize) {
        k.classify_copy(filled, setup_);
        accumulate_block(first, filled);
        first += filled;
        filled = 0;
      }
    });
    if (filled > 0) {
      k.classify_copy(filled, setup_);
      accumulate_block(first, filled);
    }
  }

  /// Stage 2 for one classified block: the bins of its kept points, then
  /// the nearest obstacle, the floor points and the hole points per bin.
  void accumulate_block(std::size_t first, std::size_t count) {
    BlockKernel& k = *kernel_;
    counts_[std::size_t(PointCode::kInvalid)] += k.invalid;
    counts_[std::size_t(PointCode::kRange)] += k.out_of_range;
    counts_[std::size_t(PointCode::kObstacle)] += k.obstacles;
    counts_[std::size_t(PointCode::kFloor)] += k.floors;
    counts_[std::size_t(PointCode::kHole)] += k.holes;
    k.keep(count);
    k.bin_kept(fast_);
    // The few points whose fast angle lies near an edge get the exact rule;
    // those outside the field of view move from their band's count to kFov.
    for (std::size_t j = 0; j < k.kept_count; ++j) {
      if (k.kept_bin[j] >= 0) continue;
      const std::uint32_t bin = bins_.bin_from_u(k.kept_u[j], k.kept_x[j], k.kept_y[j]);
      if (bin == AngleBins::kOutside) {
        --counts_[std::size_t(k.kind[std::size_t(k.slot[j])])];
        ++counts_[std::size_t(PointCode::kFov)];
      }
      k.kept_bin[j] = bin == AngleBins::kOutside ? -1 : static_cast<std::int32_t>(bin);
    }
    accumulator_.add_kept(k.kept_count, k.slot, k.kept_bin, k.kind, k.d2, k.z, static_cast<std::uint32_t>(first));
  }

  template <class Cloud>
  void write_intensities(const Cloud& cloud) {
    scan_.intensities.clear();
    if constexpr (std::is_same_v<Cloud, PointCloud2View>) {
      if (params_.intensity_field.empty()) return;
      const FieldAccessor field = cloud.field(params_.intensity_field);
      scan_.intensities.resize(scan_.ranges.size(), 0.0f);
      const auto& winners = accumulator_.winners();
      for (std::size_t b = 0; b < winners.size(); ++b) {
        if (winners[b] < cloud.size()) {
          scan_.intensities[b] = field.read(cloud.point_bytes(winners[b] / cloud.width(), winners[b] % cloud.width()));
        }
      }
    }
  }


  PffParams params_;
  AngleBins bins_;
  VerticalBands bands_;
  PointTransform transform_;
  BinAccumulator accumulator_;
  // Heap-allocated once: its kilobyte-sized arrays are too big for some
  // robots' thread stacks, and the Filter stays small and movable.
  std::unique_ptr<BlockKernel> kernel_ = std::make_unique<BlockKernel>();
  BlockSetup setup_{};
  AngleBins::FastPath fast_{};
  std::array<std::uint64_t, kPointCodes> counts_{};
  FrameStats stats_;
  LaserScan scan_;
};

}  // namespace travkit::pff
