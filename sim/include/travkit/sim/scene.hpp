#pragma once
// A static 3D scene of planes, boxes and cylinders: closest-hit ray casting
// for simulated sensors and the ground-truth queries maps are scored against.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "travkit/core/error.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/ray.hpp"

namespace travkit::sim {

/// What a box's top is for: kWalkable boxes (stair treads) count as floor
/// in Scene::floor_height; every box is a solid either way.
enum class SurfaceKind : std::uint8_t { kObstacle, kWalkable };

enum class ObjectType : std::uint8_t { kPlane, kBox, kCylinder };


/// Primitives live in one std::vector per type and every query loops over
/// them directly, so casting a ray costs no virtual call and no allocation.
/// Object ids count up from 0 across all types in the order of the add_* calls.
class Scene {
 public:
  /// Adds an object and returns its id. \throw travkit::Error, from
  /// validate(), when the primitive is malformed.
  std::uint32_t add_plane(HorizontalPlane plane) {
    validate(plane);
    const std::uint32_t id = add_object(ObjectType::kPlane, planes_.size(), SurfaceKind::kWalkable);
    planes_.push_back({std::move(plane), id});
    return id;
  }
  std::uint32_t add_box(const Box& box, SurfaceKind kind = SurfaceKind::kObstacle) {
    validate(box);
    const std::uint32_t id = add_object(ObjectType::kBox, boxes_.size(), kind);
    Eigen::AlignedBox3d bounds = box.aabb();
    // Rounding in the rotated corners must never make the reject test miss a face.
    bounds.min().array() -= kAabbPad;
    bounds.max().array() += kAabbPad;
    BoxEntry entry{box, box.T_world_box.linear().transpose(), bounds, false, kind, id};
    entry.axis_aligned = box.T_world_box.linear().isIdentity(0.0);
    boxes_.push_back(entry);
    return id;
  }
  std::uint32_t add_cylinder(const Cylinder& cylinder) {
    validate(cylinder);
    const std::uint32_t id = add_object(ObjectType::kCylinder, cylinders_.size(), SurfaceKind::kObstacle);
    cylinders_.push_back({cylinder, cylinder.aabb(), id});
    return id;
  }

  /// Cuts a further hole in a plane already added (a stairwell in the floor).
  /// \throw travkit::Error when plane_id is not a plane or the hole is malformed.
  void add_hole(std::uint32_t plane_id, const Rect& hole) {
    validate(HorizontalPlane{0.0, {hole}});
    planes_[plane_index(plane_id)].plane.holes.push_back(hole);
  }

  /// \throw travkit::Error when id is not an object of this scene.
  void set_name(std::uint32_t id, std::string name) { objects_[checked(id)].name = std::move(name); }
  /// The name given by set_name, empty when none. \throw travkit::Error for an unknown id.
  [[nodiscard]] const std::string& name(std::uint32_t id) const { return objects_[checked(id)].name; }
  [[nodiscard]] ObjectType type(std::uint32_t id) const { return objects_[checked(id)].type; }
  [[nodiscard]] SurfaceKind kind(std::uint32_t id) const { return objects_[checked(id)].kind; }
  [[nodiscard]] std::size_t size() const noexcept { return objects_.size(); }

  /// The first object with exactly this name.
  [[nodiscard]] std::optional<std::uint32_t> find(const std::string& name) const {
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (objects_[i].name == name) return static_cast<std::uint32_t>(i);
    }
    return std::nullopt;
  }
  /// Every object whose name starts with `prefix` ("lingerie_table" finds its top and legs).
  [[nodiscard]] std::vector<std::uint32_t> find_prefix(const std::string& prefix) const {
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (objects_[i].name.compare(0, prefix.size(), prefix) == 0) ids.push_back(static_cast<std::uint32_t>(i));
    }
    return ids;
  }

  /// The plane with this id. \throw travkit::Error when id is not a plane.
  [[nodiscard]] const HorizontalPlane& plane(std::uint32_t id) const { return planes_[plane_index(id)].plane; }

  /// World AABB [m] of a box or cylinder; nullopt for a plane (unbounded).
  [[nodiscard]] std::optional<Eigen::AlignedBox3d> aabb(std::uint32_t id) const {
    const ObjectInfo& info = objects_[checked(id)];
    if (info.type == ObjectType::kBox) return boxes_[info.index].box.aabb();
    if (info.type == ObjectType::kCylinder) return cylinders_[info.index].cylinder.aabb();
    return std::nullopt;
  }

  /// The closest hit over all primitives within (kMinHitDistance, max_range] [m],
  /// with the conventions of primitives.hpp (exit hits from inside a solid,
  /// normals facing the ray). Equal distances go to planes, then boxes, then
  /// cylinders, each in the order added. `ray.direction` must be unit length.
  [[nodiscard]] std::optional<RayHit> cast(const Ray& ray, double max_range) const {
    RayHit hit;
    hit.distance = max_range;
    bool found = false;
    Eigen::Vector3d n;
    auto keep = [&](std::optional<double> t, const Eigen::Vector3d& normal, std::uint32_t id) {
      // On a tie the primitive tested first wins: the floor over a wall top flush with it.
      if (!t || (found && *t >= hit.distance)) return;
      hit.distance = *t;
      hit.normal = normal;
      hit.object_id = id;
      found = true;
    };
    // Planes first: the floor ends most downward rays early and shrinks the range.
    for (const PlaneEntry& e : planes_) keep(intersect(ray, e.plane, hit.distance, &n), n, e.id);
    const Eigen::Vector3d inv_d = ray.direction.cwiseInverse();
    for (const BoxEntry& e : boxes_) {
      // The reject test reuses 1/direction, so it is cheaper than the exact one.
      if (!detail::ray_may_hit(ray.origin, inv_d, e.bounds, hit.distance)) continue;
      const Eigen::Vector3d offset = ray.origin - e.box.center();
      if (e.axis_aligned) {
        keep(detail::intersect_box_local(offset, ray.direction, e.box.half_extents, hit.distance, &n), n, e.id);
      } else {
        Eigen::Vector3d n_box = Eigen::Vector3d::Zero();  // aarch64 GCC cannot see it is set when t is
        const auto t = detail::intersect_box_local(e.R_box_world * offset, e.R_box_world * ray.direction,
                                                   e.box.half_extents, hit.distance, &n_box);
        keep(t, e.box.T_world_box.linear() * n_box, e.id);
      }
    }
    for (const CylinderEntry& e : cylinders_) {
      if (!detail::ray_may_hit(ray.origin, inv_d, e.bounds, hit.distance)) continue;
      keep(intersect(ray, e.cylinder, hit.distance, &n), n, e.id);
    }
    if (!found) return std::nullopt;
    hit.point = ray.origin + hit.distance * ray.direction;
    return hit;
  }

  /// True when p [m] lies inside (or on) any box or cylinder.
  [[nodiscard]] bool is_occupied(const Eigen::Vector3d& p) const {
    for (const BoxEntry& e : boxes_) {
      if (e.bounds.contains(p) && (local(e, p).cwiseAbs().array() <= e.box.half_extents.array()).all()) return true;
    }
    return std::any_of(cylinders_.begin(), cylinders_.end(),
                       [&](const CylinderEntry& e) { return contains(e.cylinder, p); });
  }

  /// Height [m] of the surface a robot at (x, y) stands on: the highest of the
  /// planes not holed at (x, y) and the tops of kWalkable boxes covering
  /// (x, y). Obstacle tops (a table) never count. nullopt over a void.
  [[nodiscard]] std::optional<double> floor_height(double x, double y) const {
    std::optional<double> best;
    auto raise = [&](double z) { best = best ? std::max(*best, z) : z; };
    for (const PlaneEntry& e : planes_) {
      if (!e.plane.in_hole(x, y)) raise(e.plane.z);
    }
    for (const BoxEntry& e : boxes_) {
      if (e.kind != SurfaceKind::kWalkable || !covers_xy(e.bounds, x, y)) continue;
      // Drop a vertical ray onto the box: exact for rotated and tilted boxes too.
      const double z_start = e.bounds.max().z() + 1.0;
      const auto t = detail::intersect_box_local(local(e, {x, y, z_start}), -column_direction(e),
                                                 e.box.half_extents, z_start - e.bounds.min().z() + 1.0, nullptr);
      if (t) raise(z_start - *t);
    }
    return best;
  }

  /// True when a box or cylinder meets the vertical segment at (x, y) from
  /// z_min to z_max [m] (closed). A robot of height h_r with ground clearance
  /// c is blocked at (x, y) when column_blocked(x, y, floor + c, floor + h_r).
  /// Planes never block. An empty segment (z_min > z_max) is never blocked.
  [[nodiscard]] bool column_blocked(double x, double y, double z_min, double z_max) const {
    if (!(z_min <= z_max)) return false;
    for (const BoxEntry& e : boxes_) {
      if (!covers_xy(e.bounds, x, y) || e.bounds.max().z() < z_min || e.bounds.min().z() > z_max) continue;
      if (detail::segment_meets_box_local(local(e, {x, y, z_min}), column_direction(e), e.box.half_extents,
                                          z_max - z_min)) {
        return true;
      }
    }
    return std::any_of(cylinders_.begin(), cylinders_.end(), [&](const CylinderEntry& e) {
      return e.cylinder.z_max >= z_min && e.cylinder.z_min <= z_max &&
             (Eigen::Vector2d(x, y) - e.cylinder.center).squaredNorm() <= e.cylinder.radius * e.cylinder.radius;
    });
  }

  /// The xy extent [m] of all boxes and cylinders; nullopt when there are none.
  [[nodiscard]] std::optional<Rect> bounds() const {
    Eigen::AlignedBox3d all;  // Eigen starts it empty
    for (const BoxEntry& e : boxes_) all.extend(e.box.aabb());
    for (const CylinderEntry& e : cylinders_) all.extend(e.cylinder.aabb());
    if (all.isEmpty()) return std::nullopt;
    return Rect{all.min().x(), all.max().x(), all.min().y(), all.max().y()};
  }

 private:
  static constexpr double kAabbPad = 1e-9;  // [m]

  struct ObjectInfo {
    ObjectType type;
    std::size_t index;  // into the vector of its type
    SurfaceKind kind;
    std::string name;
  };
  struct PlaneEntry {
    HorizontalPlane plane;
    std::uint32_t id;
  };
  struct BoxEntry {
    Box box;
    Eigen::Matrix3d R_box_world;  // cached inverse rotation
    Eigen::AlignedBox3d bounds;   // padded world AABB
    bool axis_aligned;
    SurfaceKind kind;
    std::uint32_t id;
  };
  struct CylinderEntry {
    Cylinder cylinder;
    Eigen::AlignedBox3d bounds;
    std::uint32_t id;
  };

  /// A world point in the box's frame.
  static Eigen::Vector3d local(const BoxEntry& e, const Eigen::Vector3d& p) {
    return e.axis_aligned ? Eigen::Vector3d(p - e.box.center()) : Eigen::Vector3d(e.R_box_world * (p - e.box.center()));
  }
  /// World +z in the box's frame.
  static Eigen::Vector3d column_direction(const BoxEntry& e) {
    return e.axis_aligned ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(e.R_box_world.col(2));
  }
  static bool covers_xy(const Eigen::AlignedBox3d& b, double x, double y) noexcept {
    return x >= b.min().x() && x <= b.max().x() && y >= b.min().y() && y <= b.max().y();
  }
  std::size_t checked(std::uint32_t id) const {
    if (id >= objects_.size()) detail::throw_error("Scene: object id ", id, " must be < ", objects_.size());
    return id;
  }
  std::size_t plane_index(std::uint32_t id) const {
    const ObjectInfo& info = objects_[checked(id)];
    if (info.type != ObjectType::kPlane) detail::throw_error("Scene: object ", id, " is not a plane");
    return info.index;
  }
  std::uint32_t add_object(ObjectType type, std::size_t index, SurfaceKind kind) {
    if (objects_.size() >= std::numeric_limits<std::uint32_t>::max()) {
      detail::throw_error("Scene: more than 2^32 - 1 objects");
    }
    objects_.push_back({type, index, kind, {}});
    return static_cast<std::uint32_t>(objects_.size() - 1);
  }

  std::vector<ObjectInfo> objects_;
  std::vector<PlaneEntry> planes_;
  std::vector<BoxEntry> boxes_;
  std::vector<CylinderEntry> cylinders_;
};

}  // namespace travkit::sim
