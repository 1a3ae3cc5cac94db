#pragma once
// Slab tests: a ray or a segment against an axis-aligned box. Every box
// query of the simulator reduces to one of these, in the box's own frame.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

namespace travkit::sim {

/// Hits closer than this are ignored, so a ray cast from a surface point
/// (a reflection, a sensor on a wall) does not hit that surface again.
inline constexpr double kMinHitDistance = 1e-9;  // [m]

namespace detail {

/// Slab test of a ray against the box [-h, h] in the box's own frame.
/// Returns t of the first crossing beyond kMinHitDistance (the exit when the
/// origin is inside) and the box-frame normal facing the ray.
inline std::optional<double> intersect_box_local(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                                 const Eigen::Vector3d& h, double max_distance,
                                                 Eigen::Vector3d* normal) noexcept {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int near_axis = -1;
  int far_axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      // Parallel to this slab: either always between its faces or never.
      if (std::abs(o[i]) > h[i]) return std::nullopt;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-h[i] - o[i]) * inv;
    double t1 = (h[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) { t_near = t0; near_axis = i; }
    if (t1 < t_far) { t_far = t1; far_axis = i; }
    if (t_near > t_far) return std::nullopt;
  }
  double t = t_near;
  int axis = near_axis;
  if (!(t > kMinHitDistance)) {
    t = t_far;
    axis = far_axis;
  }
  if (axis < 0 || !(t > kMinHitDistance) || t > max_distance) return std::nullopt;
  if (normal != nullptr) {
    // Entry and exit faces alike: the face normal pointing against the ray.
    *normal = Eigen::Vector3d::Zero();
    (*normal)[axis] = d[axis] > 0.0 ? -1.0 : 1.0;
  }
  return t;
}

/// Conservative slab test of a ray (origin o, 1/direction) against a world
/// AABB over [0, t_max]; false only when the ray surely misses it.
inline bool ray_may_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, const Eigen::AlignedBox3d& b,
                        double t_max) noexcept {
  double t0 = 0.0;
  double t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    if (std::isinf(inv_d[i])) {
      if (o[i] < b.min()[i] || o[i] > b.max()[i]) return false;
      continue;
    }
    double ta = (b.min()[i] - o[i]) * inv_d[i];
    double tb = (b.max()[i] - o[i]) * inv_d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// Does the segment o + s d, s in [0, length], meet the closed box [-h, h]?
inline bool segment_meets_box_local(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
                                    double length) noexcept {
  double s0 = 0.0;
  double s1 = length;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(o[i]) > h[i]) return false;
      continue;
    }
    double sa = (-h[i] - o[i]) / d[i];
    double sb = (h[i] - o[i]) / d[i];
    if (sa > sb) std::swap(sa, sb);
    s0 = std::max(s0, sa);
    s1 = std::min(s1, sb);
    if (s0 > s1) return false;
  }
  return true;
}

}  // namespace detail
}  // namespace travkit::sim
