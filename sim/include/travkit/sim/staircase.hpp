#pragma once
// Straight staircases, up from the floor or down into a stairwell cut in it.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// A straight flight of equal steps. Step k (k = 0 first) spans
/// [k * run, (k + 1) * run] along the yaw direction from `start`, `width`
/// across, centred on the line through `start`.
struct StaircaseSpec {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< [m] middle of the first step's front edge
  double yaw = 0.0;         ///< [rad] direction the flight runs, up or down; descending: a multiple of pi/2
  int steps = 10;           ///< number of steps, in [1, 200]
  double rise = 0.17;       ///< [m] height between treads, in (0, 1]
  double run = 0.28;        ///< [m] depth of a tread, in (0, 5]
  double width = 1.0;       ///< [m] across the flight, in (0, 20]
  bool descending = false;  ///< true: down a stairwell from the floor at z = 0; false: up from z = 0

  /// [m] along the yaw direction.
  [[nodiscard]] double length() const noexcept { return steps * run; }

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using detail::throw_error;
    if (!start.allFinite()) throw_error("StaircaseSpec: start = (", start.transpose(), ") must be finite");
    if (!std::isfinite(yaw)) throw_error("StaircaseSpec: yaw = ", yaw, " must be finite");
    if (steps < 1 || steps > 200) throw_error("StaircaseSpec: steps = ", steps, " must be in [1, 200]");
    if (!(rise > 0.0 && rise <= 1.0)) throw_error("StaircaseSpec: rise = ", rise, " must be in (0, 1] m");
    if (!(run > 0.0 && run <= 5.0)) throw_error("StaircaseSpec: run = ", run, " must be in (0, 5] m");
    if (!(width > 0.0 && width <= 20.0)) throw_error("StaircaseSpec: width = ", width, " must be in (0, 20] m");
    const double quarter = yaw / (0.5 * kPi<double>);
    if (descending && std::abs(quarter - std::round(quarter)) > 1e-9) {
      // Plane holes are axis-aligned rectangles, so a stairwell must be too.
      throw_error("StaircaseSpec: yaw = ", yaw, " must be a multiple of pi/2 for a descending staircase");
    }
  }
};

/// The ids a staircase added to a scene.
struct StaircaseParts {
  std::vector<std::uint32_t> steps;  ///< step k at index k, kWalkable; descending: the last is lower_floor
  std::vector<std::uint32_t> walls;  ///< descending: the four stairwell walls
  std::uint32_t lower_floor = 0;     ///< descending: the lower floor box, kWalkable
  Rect footprint;                    ///< xy extent of the flight (the stairwell hole when descending)
};

/// Below the lower floor the stairwell is closed by a slab this thick.
inline constexpr double kStairwellSlab = 0.1;  // [m]
/// Thickness of the walls lining a stairwell, outside its hole.
inline constexpr double kStairwellWall = 0.1;  // [m]

/// Adds the staircase to the scene, naming parts "<name>_step_<k>",
/// "<name>_wall_<i>", "<name>_lower_floor".
/// Ascending: step k is a solid box from z = 0 up to its tread at (k + 1) * rise.
/// Descending: the footprint (length() x width) is cut as a hole out of every
/// plane at z = 0; the lower floor is a box covering the footprint whose top
/// is at -steps * rise; step k for k < steps - 1 is a box from the lower
/// floor up to its tread at -(k + 1) * rise (the last tread is the lower
/// floor itself); four walls outside the hole reach from the slab's bottom
/// up to z = 0 so that every ray entering the stairwell hits something.
/// \throw travkit::Error when the spec is invalid, or when a descending
/// staircase finds no plane at z = 0 to cut.
inline StaircaseParts add_staircase(Scene& scene, const StaircaseSpec& spec, const std::string& name = "stairs") {
  spec.validate();
  StaircaseParts parts;
  const double half_width = 0.5 * spec.width;
  if (!spec.descending) {
    const Eigen::Vector2d along(std::cos(spec.yaw), std::sin(spec.yaw));
    Eigen::AlignedBox3d all;
    for (int k = 0; k < spec.steps; ++k) {
      const double top = (k + 1) * spec.rise;
      const Eigen::Vector2d c = spec.start + (k + 0.5) * spec.run * along;
      const Box box = Box::rotated_z({c.x(), c.y(), 0.5 * top}, {0.5 * spec.run, half_width, 0.5 * top}, spec.yaw);
      all.extend(box.aabb());
      parts.steps.push_back(scene.add_box(box, SurfaceKind::kWalkable));
      scene.set_name(parts.steps.back(), name + "_step_" + std::to_string(k));
    }
    parts.footprint = {all.min().x(), all.max().x(), all.min().y(), all.max().y()};
    return parts;
  }

  // Snap the direction to an axis so every box and the hole are exactly aligned.
  const long quarter = std::lround(spec.yaw / (0.5 * kPi<double>));
  const int q = static_cast<int>(((quarter % 4) + 4) % 4);
  const Eigen::Vector2d along(q == 0 ? 1.0 : (q == 2 ? -1.0 : 0.0), q == 1 ? 1.0 : (q == 3 ? -1.0 : 0.0));
  const Eigen::Vector2d across(-along.y(), along.x());
  // The xy rectangle from a to b along the flight, across its whole width.
  auto span = [&](double a, double b) {
    const Eigen::Vector2d p = spec.start + a * along - half_width * across;
    const Eigen::Vector2d r = spec.start + b * along + half_width * across;
    return Rect{std::min(p.x(), r.x()), std::max(p.x(), r.x()), std::min(p.y(), r.y()), std::max(p.y(), r.y())};
  };
  const Rect hole = span(0.0, spec.length());
  parts.footprint = hole;

  std::vector<std::uint32_t> floors;
  for (std::uint32_t id = 0; id < scene.size(); ++id) {
    if (scene.type(id) == ObjectType::kPlane && scene.plane(id).z == 0.0) floors.push_back(id);
  }
  if (floors.empty()) detail::throw_error("add_staircase: a descending staircase needs a plane at z = 0 to cut");
  for (std::uint32_t id : floors) scene.add_hole(id, hole);

  const double lower = -spec.steps * spec.rise;
  const double bottom = lower - kStairwellSlab;
  auto add_part = [&](const Rect& r, double z_min, double z_max, SurfaceKind kind, const std::string& part) {
    const Box box = Box::axis_aligned({r.x_min, r.y_min, z_min}, {r.x_max, r.y_max, z_max});
    const std::uint32_t id = scene.add_box(box, kind);
    scene.set_name(id, name + part);
    return id;
  };
  parts.lower_floor = add_part(hole, bottom, lower, SurfaceKind::kWalkable, "_lower_floor");
  for (int k = 0; k + 1 < spec.steps; ++k) {
    parts.steps.push_back(add_part(span(k * spec.run, (k + 1) * spec.run), lower, -(k + 1) * spec.rise,
                                   SurfaceKind::kWalkable, "_step_" + std::to_string(k)));
  }
  parts.steps.push_back(parts.lower_floor);
  const double t = kStairwellWall;
  const Rect walls[4] = {{hole.x_min - t, hole.x_max + t, hole.y_min - t, hole.y_min},
                         {hole.x_min - t, hole.x_max + t, hole.y_max, hole.y_max + t},
                         {hole.x_min - t, hole.x_min, hole.y_min, hole.y_max},
                         {hole.x_max, hole.x_max + t, hole.y_min, hole.y_max}};
  for (int i = 0; i < 4; ++i) {
    parts.walls.push_back(add_part(walls[i], bottom, 0.0, SurfaceKind::kObstacle, "_wall_" + std::to_string(i)));
  }
  return parts;
}

}  // namespace travkit::sim
