#pragma once
// The simulator's three primitives and their exact ray intersections.
//
// Conventions shared by every `intersect` below:
// - The returned t is the smallest distance along the ray in
//   (kMinHitDistance, max_distance]. A ray whose origin lies inside a solid
//   (or on its surface, heading in) reports the exit hit, so a sensor placed
//   inside an object sees its inner face instead of nothing; one leaving the
//   surface outward does not hit it.
// - `normal`, when not null, receives the unit surface normal facing the ray
//   (normal . direction <= 0): for an exit hit that is the inward normal of
//   the face left through.
// - Solids are closed sets: a ray lying in a face plane or tangent to a
//   cylinder touches it and hits. Planes are infinitely thin: a ray lying in
//   one never hits it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "travkit/core/error.hpp"
#include "travkit/sim/ray.hpp"
#include "travkit/sim/slab.hpp"

namespace travkit::sim {

namespace detail {
using travkit::detail::throw_error;  // travkit::sim::detail would hide it otherwise
}  // namespace detail

/// An axis-aligned rectangle in the xy plane of the world frame.
struct Rect {
  double x_min = 0.0;  ///< [m]
  double x_max = 0.0;  ///< [m]
  double y_min = 0.0;  ///< [m]
  double y_max = 0.0;  ///< [m]

  [[nodiscard]] double width() const noexcept { return x_max - x_min; }   ///< [m] along x
  [[nodiscard]] double height() const noexcept { return y_max - y_min; }  ///< [m] along y
  [[nodiscard]] double area() const noexcept { return width() * height(); }  ///< [m^2]
  /// Closed test: the edges belong to the rectangle.
  [[nodiscard]] bool contains(double x, double y) const noexcept {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
  /// Open test, used for holes: a hole's edge still belongs to its plane.
  [[nodiscard]] bool contains_strictly(double x, double y) const noexcept {
    return x > x_min && x < x_max && y > y_min && y < y_max;
  }
};

/// An infinite horizontal plane (the floor at z = 0, a lower floor), with
/// rectangular holes through which rays fall (stairwells). It is a surface,
/// not a solid: is_occupied and column_blocked ignore it.
struct HorizontalPlane {
  double z = 0.0;           ///< [m] height of the plane
  std::vector<Rect> holes;  ///< regions where the plane is absent

  [[nodiscard]] bool in_hole(double x, double y) const noexcept {
    return std::any_of(holes.begin(), holes.end(), [&](const Rect& h) { return h.contains_strictly(x, y); });
  }
};

/// A rectangular solid: the points p with |(T_world_box^-1 p)_i| <= half_extents_i.
struct Box {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();  ///< box centre and axes in the world
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();          ///< [m] half sizes along the box axes

  /// The axis-aligned box between two corners [m] (min <= max per axis).
  [[nodiscard]] static Box axis_aligned(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
    Box box;
    box.T_world_box.translation() = 0.5 * (min + max);
    box.half_extents = 0.5 * (max - min);
    return box;
  }
  /// An upright box turned by `yaw` [rad] about the world z axis through `center` [m].
  [[nodiscard]] static Box rotated_z(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
                                     double yaw) {
    Box box;
    box.T_world_box.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.T_world_box.translation() = center;
    box.half_extents = half_extents;
    return box;
  }
  [[nodiscard]] Eigen::Vector3d center() const { return T_world_box.translation(); }
  /// The world-frame axis-aligned box enclosing this box.
  [[nodiscard]] Eigen::AlignedBox3d aabb() const {
    const Eigen::Vector3d reach = T_world_box.linear().cwiseAbs() * half_extents;
    return {center() - reach, center() + reach};
  }
};

/// A vertical solid cylinder with flat caps.
struct Cylinder {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< [m] axis position in xy
  double radius = 0.0;                               ///< [m]
  double z_min = 0.0;                                ///< [m] bottom cap
  double z_max = 0.0;                                ///< [m] top cap

  [[nodiscard]] Eigen::AlignedBox3d aabb() const {
    return {Eigen::Vector3d(center.x() - radius, center.y() - radius, z_min),
            Eigen::Vector3d(center.x() + radius, center.y() + radius, z_max)};
  }
};

/// \throw travkit::Error when z or a hole is not finite or a hole has min > max.
inline void validate(const HorizontalPlane& plane) {
  if (!std::isfinite(plane.z)) detail::throw_error("HorizontalPlane: z = ", plane.z, " must be finite");
  for (const Rect& h : plane.holes) {
    if (!(h.x_min <= h.x_max && h.y_min <= h.y_max) || !std::isfinite(h.x_min) || !std::isfinite(h.x_max) ||
        !std::isfinite(h.y_min) || !std::isfinite(h.y_max)) {
      detail::throw_error("HorizontalPlane: hole [", h.x_min, ", ", h.x_max, "] x [", h.y_min, ", ", h.y_max,
                          "] must be finite with x_min <= x_max and y_min <= y_max");
    }
  }
}
/// \throw travkit::Error unless the half extents are >= 0 and all is finite.
inline void validate(const Box& box) {
  const Eigen::Vector3d& h = box.half_extents;
  if (!h.allFinite() || (h.array() < 0.0).any() || !box.T_world_box.matrix().allFinite()) {
    detail::throw_error("Box: half_extents = (", h.transpose(), ") must be >= 0 [m], they and T_world_box finite");
  }
}
/// \throw travkit::Error unless radius > 0 and z_min <= z_max, all finite.
inline void validate(const Cylinder& c) {
  if (!(c.radius > 0.0) || !std::isfinite(c.radius)) {
    detail::throw_error("Cylinder: radius = ", c.radius, " must be finite and > 0 [m]");
  }
  if (!(c.z_min <= c.z_max) || !std::isfinite(c.z_min) || !std::isfinite(c.z_max) || !c.center.allFinite()) {
    detail::throw_error("Cylinder: z_min = ", c.z_min, ", z_max = ", c.z_max,
                        " and the centre must be finite with z_min <= z_max [m]");
  }
}

/// Ray against a plane: the crossing point must not lie strictly inside a hole.
[[nodiscard]] inline std::optional<double> intersect(const Ray& ray, const HorizontalPlane& plane,
                                                     double max_distance, Eigen::Vector3d* normal) noexcept {
  const double dz = ray.direction.z();
  if (dz == 0.0) return std::nullopt;
  const double t = (plane.z - ray.origin.z()) / dz;
  if (!(t > kMinHitDistance) || t > max_distance) return std::nullopt;
  const Eigen::Vector3d p = ray.origin + t * ray.direction;
  if (plane.in_hole(p.x(), p.y())) return std::nullopt;
  if (normal != nullptr) *normal = Eigen::Vector3d(0.0, 0.0, dz > 0.0 ? -1.0 : 1.0);
  return t;
}

/// Ray against a box: the slab method in the box frame, where the box is
/// axis-aligned, then the normal rotated back to the world.
[[nodiscard]] inline std::optional<double> intersect(const Ray& ray, const Box& box, double max_distance,
                                                     Eigen::Vector3d* normal) noexcept {
  const Eigen::Matrix3d R_box_world = box.T_world_box.linear().transpose();
  const Eigen::Vector3d o = R_box_world * (ray.origin - box.T_world_box.translation());
  const Eigen::Vector3d d = R_box_world * ray.direction;
  Eigen::Vector3d n_box = Eigen::Vector3d::Zero();  // aarch64 GCC cannot see it is set when t is
  const std::optional<double> t = detail::intersect_box_local(o, d, box.half_extents, max_distance, &n_box);
  if (t && normal != nullptr) *normal = box.T_world_box.linear() * n_box;
  return t;
}

/// Ray against a capped vertical cylinder: the side is a quadratic in t over
/// the ray's xy motion, the caps are plane crossings inside the disk.
[[nodiscard]] inline std::optional<double> intersect(const Ray& ray, const Cylinder& cylinder,
                                                     double max_distance, Eigen::Vector3d* normal) noexcept {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const double ox = o.x() - cylinder.center.x();
  const double oy = o.y() - cylinder.center.y();
  const double r2 = cylinder.radius * cylinder.radius;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ();

  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double half_b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r2;
    const double disc = half_b * half_b - a * c;
    if (disc >= 0.0) {
      // The stable form of the roots: no cancellation when half_b ~ sqrt(disc).
      const double q = -(half_b + std::copysign(std::sqrt(disc), half_b));
      const double roots[2] = {q / a, q != 0.0 ? c / q : q / a};
      for (double t : roots) {
        if (!(t > kMinHitDistance) || t >= best) continue;
        const double z = o.z() + t * d.z();
        if (z < cylinder.z_min || z > cylinder.z_max) continue;
        best = t;
        best_normal = Eigen::Vector3d(ox + t * d.x(), oy + t * d.y(), 0.0) / cylinder.radius;
      }
    }
  }
  if (d.z() != 0.0) {
    for (double z_cap : {cylinder.z_min, cylinder.z_max}) {
      const double t = (z_cap - o.z()) / d.z();
      if (!(t > kMinHitDistance) || t >= best) continue;
      const double px = ox + t * d.x();
      const double py = oy + t * d.y();
      if (px * px + py * py > r2) continue;
      best = t;
      best_normal = Eigen::Vector3d::UnitZ();
    }
  }
  if (!(best <= max_distance)) return std::nullopt;
  if (normal != nullptr) *normal = best_normal.dot(d) > 0.0 ? Eigen::Vector3d(-best_normal) : best_normal;
  return best;
}

/// True when p [m] lies in the closed box.
[[nodiscard]] inline bool contains(const Box& box, const Eigen::Vector3d& p) noexcept {
  const Eigen::Vector3d local = box.T_world_box.linear().transpose() * (p - box.T_world_box.translation());
  return (local.cwiseAbs().array() <= box.half_extents.array()).all();
}

/// True when p [m] lies in the closed cylinder.
[[nodiscard]] inline bool contains(const Cylinder& cylinder, const Eigen::Vector3d& p) noexcept {
  if (p.z() < cylinder.z_min || p.z() > cylinder.z_max) return false;
  return (p.head<2>() - cylinder.center).squaredNorm() <= cylinder.radius * cylinder.radius;
}

}  // namespace travkit::sim
