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
#include "travkit/pff/chunk_kernel.hpp"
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
    accumulator_.reset(bins_.size(), params_.detect_holes ? n : 0, params_);
    counts_.fill(0);
    setup_ = ChunkKernel::Setup{transform_,
                                range_min_d2(),
                                range_max_d2(),
                                params_.robot_height_m,
                                params_.min_obstacle_height_m,
                                params_.floor_tolerance_m,
                                params_.hole_depth_m,
                                params_.detect_holes};

    // Points are gathered into blocks of structure-of-arrays; each full
    // block runs through the vectorised stage 1, then its kept points are
    // binned and accumulated.
    std::size_t filled = 0, first = 0;
    ChunkKernel& k = *kernel_;
    for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
      k.x[filled] = x;
      k.y[filled] = y;
      k.z[filled] = z;
      if (++filled == ChunkKernel::kSize) {
        accumulate_block(first, filled);
        first += filled;
        filled = 0;
      }
    });
    if (filled > 0) accumulate_block(first, filled);

    finish_frame(counts_, accumulator_, bins_, params_, stamp, stats_, scan_);
    write_intensities(cloud);
    return scan_;
  }

  /// Stage 2 for one block after stage 1 ran over it: the bin of each kept
  /// point, then the nearest obstacle, hole votes and floor border.
  void accumulate_block(std::size_t first, std::size_t count) {
    ChunkKernel& k = *kernel_;
    AngleKernel& a = *angles_;
    k.run(setup_);
    // Count every point, and gather the kept ones (obstacle, floor, hole)
    // without a branch: each is written, and the slot advances only when
    // it is kept. Four interleaved histograms, since consecutive points
    // usually share a code and one counter would make every increment wait
    // for the one before.
    std::uint32_t histogram[4][kPointCodes] = {};
    std::size_t kept = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::int32_t code = k.code[i];
      ++histogram[i & 3][std::size_t(code)];
      a.x[kept] = k.bx[i];
      a.y[kept] = k.by[i];
      a.d2[kept] = k.d2[i];
      a.code[kept] = code;
      a.slot[kept] = static_cast<std::int32_t>(i);
      kept += code >= std::int32_t(PointCode::kObstacle) ? 1 : 0;
    }
    a.run(bins_.fast_path());
    std::uint32_t left_fov[kPointCodes] = {};
    for (std::size_t j = 0; j < kept; ++j) {
      std::uint32_t bin = static_cast<std::uint32_t>(a.bin[j]);
      if (a.bin[j] < 0) {
        bin = bins_.bin_from_u(a.u[j], a.x[j], a.y[j]);
        if (bin == AngleBins::kOutside) {
          ++left_fov[std::size_t(a.code[j])];  // counted as kept above: moved to kFov below
          continue;
        }
      }
      const auto code = static_cast<PointCode>(a.code[j]);
      const auto i = static_cast<std::size_t>(a.slot[j]);
      if (code == PointCode::kObstacle) {
        accumulator_.add_obstacle(bin, a.d2[j], static_cast<std::uint32_t>(first + i));
      } else if (code == PointCode::kFloor) {
        accumulator_.add_floor(bin, a.d2[j]);
      } else {
        const float z = transform_.apply(k.x[i], k.y[i], k.z[i]).z();
        accumulator_.add_hole(bin, a.d2[j], z, floor_crossing_d2(transform_.translation().z(), z, a.d2[j]));
      }
    }
    for (std::size_t c = 0; c < std::size_t(kPointCodes); ++c) {
      const std::uint64_t n = std::uint64_t(histogram[0][c]) + histogram[1][c] + histogram[2][c] + histogram[3][c];
      counts_[c] += n - left_fov[c];
      counts_[std::size_t(PointCode::kFov)] += left_fov[c];
    }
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
  // Heap-allocated once: three kilobyte-sized blocks are too big for some
  // robots' thread stacks and keep the Filter itself small and movable.
  std::unique_ptr<ChunkKernel> kernel_ = std::make_unique<ChunkKernel>();
  std::unique_ptr<AngleKernel> angles_ = std::make_unique<AngleKernel>();
  ChunkKernel::Setup setup_{};
  std::array<std::uint64_t, kPointCodes> counts_{};
  FrameStats stats_;
  LaserScan scan_;
};

}  // namespace travkit::pff
