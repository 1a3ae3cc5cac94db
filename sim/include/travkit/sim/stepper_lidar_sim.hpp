#pragma once
// Paper 004's scan simulated: the 1D LiDAR on two stepper motors, one ray per
// (azimuth step, elevation step) in acquisition order.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/sensors/spherical.hpp"
#include "travkit/sensors/stepper_lidar.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/ray.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// What the microcontroller sends when the LiDAR-Lite reports no valid distance.
struct StepperErrorReading {
  /// [m] range of an error reading; must lie outside [range_min_m, range_max_m]
  /// (or be NaN) so StepperLidar::to_cartesian rejects it, as paper 004
  /// excluded error readings. 0 is what the LiDAR-Lite's firmware reports.
  float range_m = 0.f;
};

/// Fills `out` with azimuth_steps x elevation_steps readings (320,000 with
/// the defaults) from the scanner pose T_world_sensor, out[reading_index(a, e)]
/// for step pair (a, e): the beam of StepperLidar::angles (Eq. 1, theta from
/// +z) is cast and its measured range kept when it lies in [range_min_m,
/// range_max_m]; no hit, a dropout of `noise` or a range outside the limits
/// gives the error reading. `noise` may be null for exact ranges. `out` is
/// resized only when its size differs.
/// \throw travkit::Error when error.range_m lies inside the range limits.
inline void simulate_stepper_scan(const Scene& scene, const Pose3d& T_world_sensor,
                                  const sensors::StepperLidar& lidar, NoiseSource* noise,
                                  std::vector<sensors::StepperReading>& out, StepperErrorReading error = {}) {
  const sensors::StepperLidarParams& p = lidar.params();
  if (error.range_m >= p.range_min_m && error.range_m <= p.range_max_m)
    travkit::detail::throw_error("StepperErrorReading: range_m = ", error.range_m,
                                 " must lie outside [range_min_m = ", p.range_min_m, ", range_max_m = ",
                                 p.range_max_m, "] or be NaN");
  const std::size_t count = std::size_t(p.azimuth_steps) * p.elevation_steps;
  if (out.size() != count) out.resize(count);
  const Eigen::Matrix3d R_world_sensor = T_world_sensor.linear();
  Ray ray;
  ray.origin = T_world_sensor.translation();
  for (std::uint32_t a = 0; a < p.azimuth_steps; ++a) {
    for (std::uint32_t e = 0; e < p.elevation_steps; ++e) {
      // The float angles of StepperLidar, so to_cartesian rebuilds the hit point.
      const sensors::StepperAngles angles = lidar.angles(a, e);
      const Eigen::Vector3d d_sensor =
          sensors::to_cartesian_polar(1.0, double(angles.theta_rad), double(angles.phi_rad));
      ray.direction = R_world_sensor * d_sensor;
      const std::optional<RayHit> hit = scene.cast(ray, double(p.range_max_m));
      const double range = hit ? perturb(noise, hit->distance) : std::numeric_limits<double>::quiet_NaN();
      const bool valid = range >= double(p.range_min_m) && range <= double(p.range_max_m);
      out[lidar.reading_index(a, e)] = {a, e, valid ? static_cast<float>(range) : error.range_m};
    }
  }
}

/// The valid readings of one simulated scan as points [m] in the scanner
/// frame, in acquisition order; error readings are left out.
[[nodiscard]] inline std::vector<Eigen::Vector3f> simulate_stepper_points(const Scene& scene,
                                                                          const Pose3d& T_world_sensor,
                                                                          const sensors::StepperLidar& lidar,
                                                                          NoiseSource* noise) {
  std::vector<sensors::StepperReading> readings;
  simulate_stepper_scan(scene, T_world_sensor, lidar, noise, readings);
  std::vector<Eigen::Vector3f> points;
  points.reserve(readings.size());
  for (const sensors::StepperReading& reading : readings) {
    const Eigen::Vector3f p = lidar.to_cartesian(reading);
    if (p.allFinite()) points.push_back(p);
  }
  return points;
}

}  // namespace travkit::sim
