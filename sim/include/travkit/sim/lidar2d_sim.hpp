#pragma once
// A simulated planar scanning rangefinder: one horizontal ray per beam.
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/ray.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// Fills `out` with one scan from the sensor pose T_world_sensor. Beam i
/// points at angle(i) in the sensor's x-y plane, so a tilted sensor scans a
/// tilted plane. The header fields come from sensors::make_empty_scan (stamp
/// 0: the caller stamps it) and the ranges follow REP-117:
/// - +inf when nothing lies within range_max_m, or the noisy range exceeds it;
/// - NaN for a dropout of `noise` (a surface was there, the echo was lost);
/// - otherwise the measured range [m], kept even below range_min_m, which
///   LaserScan::is_hit then rejects as "too close".
/// `noise` may be null for exact ranges.
/// \throw travkit::Error when the params fail validate().
inline void simulate_scan(const Scene& scene, const Pose3d& T_world_sensor, const sensors::Lidar2dParams& params,
                          NoiseSource* noise, LaserScan& out) {
  out = sensors::make_empty_scan(params);
  const Eigen::Matrix3d R_world_sensor = T_world_sensor.linear();
  Ray ray;
  ray.origin = T_world_sensor.translation();
  const double range_max = double(params.range_max_m);
  for (std::size_t i = 0; i < out.ranges.size(); ++i) {
    // In double from the params, not from the float angle(i), so beam i is exact.
    const double angle = double(params.angle_min_rad) + double(i) * double(params.angle_increment_rad);
    ray.direction = R_world_sensor * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    const std::optional<RayHit> hit = scene.cast(ray, range_max);
    if (!hit) continue;  // stays +inf
    const double range = perturb(noise, hit->distance);
    if (range > range_max) continue;
    out.ranges[i] = static_cast<float>(range);
  }
}

/// simulate_scan for a sensor mounted level at the origin of a ground robot at
/// `robot_pose`, params.mount_height_m [m] above the world's z = 0.
/// \throw travkit::Error when the params fail validate().
inline void simulate_scan(const Scene& scene, const Pose2& robot_pose, const sensors::Lidar2dParams& params,
                          NoiseSource* noise, LaserScan& out) {
  simulate_scan(scene, robot_pose.to_pose3(double(params.mount_height_m)), params, noise, out);
}

}  // namespace travkit::sim
