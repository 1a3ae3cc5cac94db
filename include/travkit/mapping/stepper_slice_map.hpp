#pragma once
// Paper 004's pipeline: readings of the two-stepper 1D LiDAR -> Cartesian
// points -> optional 1 mm integer grid with duplicates merged -> the
// horizontal slice at the robot's height -> a 2D navigation map.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/point_quantiser.hpp"
#include "travkit/sensors/stepper_lidar.hpp"

namespace travkit::mapping {

/// Which part of the scan becomes the 2D map. The paper cut "a plan placed
/// 0.9 m from the ground (the robot's height with the system)"; a slice of
/// finite thickness is needed because no beam returns at exactly one height.
/// A whole robot band [c, h_r] is height_m = (c + h_r) / 2, thickness_m = h_r - c.
struct SliceParams {
  float height_m = 0.90f;     ///< [m] centre of the slice above the floor (map z), finite
  float thickness_m = 0.05f;  ///< [m] full thickness, > 0
  bool quantise = true;       ///< apply the paper's integer grid before slicing
  double scale = 1000.0;      ///< grid cells per metre when quantising (1000: the paper's x1000)
  float range_max_m = 40.0f;  ///< [m] horizontal distance kept in the map, > 0
  bool clear_free_space = true;  ///< trace free cells from the scanner to every slice cell

  /// \throw travkit::Error naming the field out of range (scale is checked by PointQuantiser).
  void validate() const {
    using travkit::detail::throw_error;
    if (!std::isfinite(height_m)) throw_error("SliceParams: height_m = ", height_m, " m must be finite");
    if (!(std::isfinite(thickness_m) && thickness_m > 0.0f))
      throw_error("SliceParams: thickness_m = ", thickness_m, " m must be finite and > 0");
    if (!(std::isfinite(range_max_m) && range_max_m > 0.0f))
      throw_error("SliceParams: range_max_m = ", range_max_m, " m must be finite and > 0");
  }

  [[nodiscard]] CloudBandParams band() const noexcept {
    CloudBandParams b;
    b.z_min_m = height_m - 0.5f * thickness_m;
    b.z_max_m = height_m + 0.5f * thickness_m;
    b.range_max_m = range_max_m;
    b.clear_free_space = clear_free_space;
    return b;
  }
};

/// What one StepperSliceMapper::build call did.
struct SliceMapStats {
  std::size_t readings = 0;        ///< readings given
  std::size_t valid_readings = 0;  ///< in-sweep steps and a range in [range_min, range_max]
  std::size_t points = 0;          ///< points inserted: quantised slice candidates, or valid_readings without quantisation
  std::size_t duplicates = 0;      ///< slice candidates merged by the integer grid
  CloudInsertionStats insertion;   ///< the slice's cells in the map
};

/// Runs the pipeline for scans of one StepperLidar. Sines and cosines of
/// every step are tabulated at construction (elevation and azimuth apart:
/// 1,200 entries for 800 x 400 steps), so a reading costs three
/// multiplications instead of Eq. 1's four trigonometric calls; the points
/// are bit-identical to StepperLidar::to_cartesian. Buffers are reused:
/// after the first scan build() allocates nothing.
class StepperSliceMapper {
 public:
  /// \throw travkit::Error when the params fail validate() or PointQuantiser's scale check.
  StepperSliceMapper(const sensors::StepperLidar& lidar, const SliceParams& params = {})
      : lidar_(lidar), params_((params.validate(), params)), quantiser_(params.scale), inserter_(params.band()) {
    const sensors::StepperLidarParams& p = lidar.params();
    sin_theta_.resize(p.elevation_steps);
    cos_theta_.resize(p.elevation_steps);
    cos_phi_.resize(p.azimuth_steps);
    sin_phi_.resize(p.azimuth_steps);
    for (std::uint32_t e = 0; e < p.elevation_steps; ++e) {
      const float theta = lidar.angles(0, e).theta_rad;
      sin_theta_[e] = std::sin(theta);
      cos_theta_[e] = std::cos(theta);
    }
    for (std::uint32_t a = 0; a < p.azimuth_steps; ++a) {
      const float phi = lidar.angles(a, 0).phi_rad;
      cos_phi_[a] = std::cos(phi);
      sin_phi_[a] = std::sin(phi);
    }
  }

  [[nodiscard]] const SliceParams& params() const noexcept { return params_; }

  /// Step 1 alone: the valid readings as scanner-frame points [m], in order
  /// (error readings and out-of-sweep steps dropped). Returns the count.
  std::size_t to_points(const sensors::StepperReading* readings, std::size_t count) {
    const sensors::StepperLidarParams& p = lidar_.params();
    points_.clear();
    if (points_.capacity() < count) points_.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      const sensors::StepperReading& reading = readings[k];
      const float r = reading.range_m;
      // NaN fails the range test.
      if (reading.azimuth_step >= p.azimuth_steps || reading.elevation_step >= p.elevation_steps ||
          !(r >= p.range_min_m && r <= p.range_max_m)) {
        continue;
      }
      const float s = sin_theta_[reading.elevation_step];
      points_.emplace_back(r * s * cos_phi_[reading.azimuth_step], r * s * sin_phi_[reading.azimuth_step],
                           r * cos_theta_[reading.elevation_step]);
    }
    return points_.size();
  }

  /// The whole pipeline: readings taken at T_map_sensor (scanner pose in
  /// the grid's world frame, floor at z = 0) are converted, quantised in the
  /// scanner frame (as the paper did, before any registration) and the
  /// slice is inserted into `grid` (one hit per slice cell; free cells
  /// traced from the scanner when clear_free_space).
  ///
  /// Only points whose map height lies within 2 grid steps of the slice are
  /// quantised: a point farther away cannot enter the slice after moving by
  /// less than one grid step, so the map is the same as when the whole scan
  /// is quantised first, for a fraction of the cost (the slice is a few
  /// percent of a room scan). `points` and `duplicates` in the stats count
  /// that candidate set; PointQuantiser quantises whole clouds.
  /// \throw travkit::Error when T_map_sensor has a non-finite entry.
  SliceMapStats build(const std::vector<sensors::StepperReading>& readings, const Pose3d& T_map_sensor,
                      OccupancyGrid& grid) {
    if (!T_map_sensor.matrix().allFinite()) {
      travkit::detail::throw_error("StepperSliceMapper::build: T_map_sensor has a non-finite entry");
    }
    SliceMapStats stats;
    stats.readings = readings.size();
    stats.valid_readings = to_points(readings.data(), readings.size());
    const std::vector<Eigen::Vector3f>* cloud = &points_;
    if (params_.quantise) {
      // Map z of a sensor point: the third row of T_map_sensor.
      const Eigen::Vector3f z_row = T_map_sensor.linear().row(2).cast<float>();
      const float z0 = static_cast<float>(T_map_sensor.translation().z());
      const float margin = static_cast<float>(2.0 / params_.scale);
      const CloudBandParams band = params_.band();
      const float lo = band.z_min_m - margin, hi = band.z_max_m + margin;
      candidates_.clear();
      for (const Eigen::Vector3f& p : points_) {
        const float z = z_row.dot(p) + z0;
        if (z >= lo && z <= hi) candidates_.push_back(p);
      }
      quantiser_.quantise(candidates_);
      stats.duplicates = quantiser_.duplicates();
      quantised_.clear();
      if (quantised_.capacity() < quantiser_.cells().size()) quantised_.reserve(quantiser_.cells().size());
      for (std::size_t k = 0; k < quantiser_.cells().size(); ++k) quantised_.push_back(quantiser_.position(k));
      cloud = &quantised_;
    }
    stats.points = cloud->size();
    stats.insertion = inserter_.insert(grid, *cloud, T_map_sensor);
    return stats;
  }

  /// Scanner-frame points of the last to_points() or build(), before quantisation.
  [[nodiscard]] const std::vector<Eigen::Vector3f>& converted() const noexcept { return points_; }
  /// The cloud the last build() inserted: the quantised slice candidates
  /// when quantising, else converted().
  [[nodiscard]] const std::vector<Eigen::Vector3f>& points() const noexcept {
    return params_.quantise ? quantised_ : points_;
  }

 private:
  sensors::StepperLidar lidar_;
  SliceParams params_;
  PointQuantiser quantiser_;
  CloudBandInserter inserter_;
  std::vector<float> sin_theta_, cos_theta_, cos_phi_, sin_phi_;
  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector3f> candidates_;
  std::vector<Eigen::Vector3f> quantised_;
};

}  // namespace travkit::mapping
