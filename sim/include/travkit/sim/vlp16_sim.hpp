#pragma once
// A simulated Velodyne VLP-16: one revolution of ray casts into a Scene.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/sensors/vlp16.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/ray.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// One return as a VLP-16 driver delivers it (velodyne_pointcloud's
/// PointXYZIR plus the firing azimuth), in the sensor frame. The x, y, z
/// members make travkit's point traits read it without registration.
struct LidarPoint {
  float x;             ///< [m] sensor frame (REP-103: x forward, y left, z up)
  float y;             ///< [m]
  float z;             ///< [m]
  float intensity;     ///< cosine of the incidence angle, in [0, 1] (Lambertian, one albedo)
  std::uint16_t ring;  ///< laser by elevation, 0 the lowest
  float azimuth_rad;   ///< [rad] azimuth the column fired at, counter-clockwise from +x, in [-pi, pi)
};

/// Casts one ray per (azimuth column, laser) of a revolution, 16 x 360 / resolution
/// (28,800 at 0.2 deg). The head spins clockwise seen from above, as the
/// hardware does, so column c of N fires at azimuth -360 deg x c / N (wrapped) and
/// the cloud is column-major in firing order: lasers by id within a column.
/// All lasers of a column fire at one azimuth and every beam starts at the
/// sensor origin: the 2.3 us firing stagger and the calibration's offset and
/// distance corrections (a few cm) are not modelled; rot_correction is.
class Vlp16Simulator {
 public:
  /// \throw travkit::Error when the params or the noise model fail validate().
  Vlp16Simulator(const sensors::Vlp16Geometry& geometry, const sensors::Vlp16Params& params,
                 const RangeNoise& noise, std::uint64_t seed)
      : geometry_(geometry), params_(validated(params)), noise_(noise, seed) {
    const std::size_t columns = sensors::azimuth_columns(params_);
    directions_.reserve(columns * sensors::kVlp16Lasers);
    azimuths_rad_.reserve(columns);
    for (std::size_t c = 0; c < columns; ++c) {
      // 2 pi c / columns, not c x resolution: the revolution closes without a
      // gap, and the half turn lands on -pi exactly rather than a hair past it.
      const double azimuth = wrap_to_pi(-2.0 * kPi<double> * (double(c) / double(columns)));
      azimuths_rad_.push_back(static_cast<float>(azimuth));
      for (std::size_t id = 0; id < sensors::kVlp16Lasers; ++id) {
        // Renormalised in double: cast measures in units of |direction|, and a
        // float-rounded one would scale every range by up to 1e-7.
        directions_.push_back(geometry_.direction(id, azimuths_rad_.back()).cast<double>().normalized());
      }
    }
  }

  [[nodiscard]] const sensors::Vlp16Params& params() const noexcept { return params_; }
  [[nodiscard]] const sensors::Vlp16Geometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] std::size_t columns() const noexcept { return azimuths_rad_.size(); }
  /// Rays cast per revolution, hits or not.
  [[nodiscard]] std::size_t rays_per_revolution() const noexcept { return directions_.size(); }

  /// Fills `out` with the returns of one revolution from the sensor pose
  /// T_world_sensor: only hits whose measured (noisy) range lies in
  /// [range_min_m, range_max_m], no placeholders for missing returns, as a
  /// real VLP-16 drops them. `out` is cleared, so a reused vector whose
  /// capacity suffices never reallocates.
  void simulate(const Scene& scene, const Pose3d& T_world_sensor, std::vector<LidarPoint>& out) {
    out.clear();
    out.reserve(directions_.size());
    const Eigen::Matrix3d R_world_sensor = T_world_sensor.linear();
    Ray ray;
    ray.origin = T_world_sensor.translation();
    for (std::size_t i = 0; i < directions_.size(); ++i) {
      const Eigen::Vector3d& d_sensor = directions_[i];
      ray.direction = R_world_sensor * d_sensor;
      const std::optional<RayHit> hit = scene.cast(ray, double(params_.range_max_m));
      if (!hit) continue;
      const double range = noise_.perturb(hit->distance);
      // NaN (a dropout) fails both comparisons.
      if (!(range >= double(params_.range_min_m) && range <= double(params_.range_max_m))) continue;
      const Eigen::Vector3f p = (range * d_sensor).cast<float>();
      const std::size_t id = i % sensors::kVlp16Lasers;
      const double cos_incidence = std::min(1.0, std::abs(hit->normal.dot(ray.direction)));
      out.push_back({p.x(), p.y(), p.z(), static_cast<float>(cos_incidence),
                     static_cast<std::uint16_t>(geometry_.ring_of_laser(id)),
                     azimuths_rad_[i / sensors::kVlp16Lasers]});
    }
  }

 private:
  static const sensors::Vlp16Params& validated(const sensors::Vlp16Params& params) {
    params.validate();
    return params;
  }

  sensors::Vlp16Geometry geometry_;
  sensors::Vlp16Params params_;
  NoiseSource noise_;
  std::vector<Eigen::Vector3d> directions_;  // unit, sensor frame, in firing order
  std::vector<float> azimuths_rad_;          // per column
};

}  // namespace travkit::sim
