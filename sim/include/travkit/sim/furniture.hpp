#pragma once
// Builders for the furniture of the ready scenes, so every scene places the
// same chair, table or rack model. Each adds its parts to a Scene, names them
// "<name>_<part>" (Scene::find_prefix(name) collects one piece of furniture)
// and returns their ids. Furniture stands on the floor at z = 0; `yaw` [rad]
// turns it about its centre, its local x axis being "length" or "front".
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "travkit/sim/primitives.hpp"
#include "travkit/sim/scene.hpp"

namespace travkit::sim {

/// A solid upright box: a cabinet, a carton, a wall, a fully stocked shelf.
/// `size` [m] is length (along yaw), depth and height; it rests on z_base [m].
inline std::uint32_t add_block(Scene& scene, const std::string& name, const Eigen::Vector2d& center,
                               const Eigen::Vector3d& size, double yaw = 0.0, double z_base = 0.0) {
  const std::uint32_t id =
      scene.add_box(Box::rotated_z({center.x(), center.y(), z_base + 0.5 * size.z()}, 0.5 * size, yaw));
  scene.set_name(id, name);
  return id;
}

namespace detail {
/// A point given in a piece of furniture's frame, in the world.
inline Eigen::Vector2d place(const Eigen::Vector2d& center, double yaw, double local_x, double local_y) {
  return center + Eigen::Vector2d(std::cos(yaw) * local_x - std::sin(yaw) * local_y,
                                  std::sin(yaw) * local_x + std::cos(yaw) * local_y);
}
inline std::uint32_t add_named_cylinder(Scene& scene, const std::string& name, const Eigen::Vector2d& center,
                                        double radius, double z_min, double z_max) {
  const std::uint32_t id = scene.add_cylinder({center, radius, z_min, z_max});
  scene.set_name(id, name);
  return id;
}
}  // namespace detail

/// Four walls [m] around `interior`, outside it, so interior stays free.
inline std::vector<std::uint32_t> add_walls(Scene& scene, const std::string& name, const Rect& interior,
                                            double height = 2.5, double thickness = 0.1) {
  const Rect& r = interior;
  const double t = thickness;
  const Rect sides[4] = {{r.x_min - t, r.x_max + t, r.y_min - t, r.y_min},
                         {r.x_min - t, r.x_max + t, r.y_max, r.y_max + t},
                         {r.x_min - t, r.x_min, r.y_min, r.y_max},
                         {r.x_max, r.x_max + t, r.y_min, r.y_max}};
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < 4; ++i) {
    const Rect& s = sides[i];
    const std::uint32_t id = scene.add_box(Box::axis_aligned({s.x_min, s.y_min, 0.0}, {s.x_max, s.y_max, height}));
    scene.set_name(id, name + "_" + std::to_string(i));
    ids.push_back(id);
  }
  return ids;
}

/// An office swivel chair, the Fig. 6 model by default: a 2D LiDAR plane at
/// 0.25 m crosses only the thin pole, a 3D sensor also sees the wide base
/// below it (0.04-0.12 m) that stops a robot of any height.
struct ChairSpec {
  double base_radius = 0.30;     ///< [m] the five-star base, modelled as a disk (wheels left out)
  double base_z_min = 0.04;      ///< [m] underside of the base
  double base_z_max = 0.12;      ///< [m] top of the base
  double pole_radius = 0.025;    ///< [m] gas spring from the base to the seat
  double seat_z = 0.43;          ///< [m] underside of the seat
  double seat_thickness = 0.05;  ///< [m]
  double seat_size = 0.45;       ///< [m] side of the square seat
  double back_height = 0.45;     ///< [m] backrest above the seat's top
  double back_thickness = 0.05;  ///< [m]
};

/// A chair at `position` facing `yaw` (its backrest behind, at -x local).
inline std::vector<std::uint32_t> add_chair(Scene& scene, const std::string& name, const Eigen::Vector2d& position,
                                            double yaw = 0.0, const ChairSpec& spec = {}) {
  const double seat_top = spec.seat_z + spec.seat_thickness;
  const double back_x = -0.5 * (spec.seat_size - spec.back_thickness);
  return {detail::add_named_cylinder(scene, name + "_base", position, spec.base_radius, spec.base_z_min,
                                     spec.base_z_max),
          detail::add_named_cylinder(scene, name + "_pole", position, spec.pole_radius, spec.base_z_max, spec.seat_z),
          add_block(scene, name + "_seat", position, {spec.seat_size, spec.seat_size, spec.seat_thickness}, yaw,
                    spec.seat_z),
          add_block(scene, name + "_back", detail::place(position, yaw, back_x, 0.0),
                    {spec.back_thickness, spec.seat_size, spec.back_height}, yaw, seat_top)};
}

/// A table: a slab top on four thin square legs, so a sensor plane below
/// the top's underside (height - top_thickness) crosses only the legs.
struct TableSpec {
  Eigen::Vector2d size{1.2, 0.6};  ///< [m] length (along yaw) and depth of the top
  double height = 0.72;            ///< [m] the top's upper surface
  double top_thickness = 0.04;     ///< [m]
  double leg_size = 0.04;          ///< [m] side of the square legs
  double leg_inset = 0.03;         ///< [m] from the top's edges to the legs' outer faces
};

inline std::vector<std::uint32_t> add_table(Scene& scene, const std::string& name, const Eigen::Vector2d& center,
                                            double yaw = 0.0, const TableSpec& spec = {}) {
  const double underside = spec.height - spec.top_thickness;
  std::vector<std::uint32_t> ids{add_block(scene, name + "_top", center,
                                           {spec.size.x(), spec.size.y(), spec.top_thickness}, yaw, underside)};
  const double lx = 0.5 * spec.size.x() - spec.leg_inset - 0.5 * spec.leg_size;
  const double ly = 0.5 * spec.size.y() - spec.leg_inset - 0.5 * spec.leg_size;
  const double corners[4][2] = {{lx, ly}, {-lx, ly}, {-lx, -ly}, {lx, -ly}};
  for (int i = 0; i < 4; ++i) {
    ids.push_back(add_block(scene, name + "_leg_" + std::to_string(i),
                            detail::place(center, yaw, corners[i][0], corners[i][1]),
                            {spec.leg_size, spec.leg_size, underside}, yaw));
  }
  return ids;
}

/// A straight clothes rack: two poles on floor feet holding a bar, with the
/// hanging garments as one box below the bar. Only the feet and the poles
/// reach the height of a low 2D LiDAR.
struct RackSpec {
  double length = 1.2;          ///< [m] along the bar
  double bar_height = 1.4;      ///< [m] the bar's centre line
  double bar_size = 0.03;       ///< [m] bar cross-section, also the poles' diameter
  double garment_bottom = 0.6;  ///< [m] hem of the clothes; <= 0 hangs none
  double garment_depth = 0.45;  ///< [m] across the bar
  double foot_length = 0.5;     ///< [m] across the bar
  double foot_height = 0.04;    ///< [m]
};

inline std::vector<std::uint32_t> add_clothes_rack(Scene& scene, const std::string& name,
                                                   const Eigen::Vector2d& center, double yaw = 0.0,
                                                   const RackSpec& spec = {}) {
  const double end = 0.5 * (spec.length - spec.bar_size);
  const double bar_bottom = spec.bar_height - 0.5 * spec.bar_size;
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d at = detail::place(center, yaw, i == 0 ? end : -end, 0.0);
    const std::string side = std::to_string(i);
    ids.push_back(
        add_block(scene, name + "_foot_" + side, at, {spec.bar_size, spec.foot_length, spec.foot_height}, yaw));
    ids.push_back(detail::add_named_cylinder(scene, name + "_pole_" + side, at, 0.5 * spec.bar_size,
                                             spec.foot_height, bar_bottom));
  }
  ids.push_back(add_block(scene, name + "_bar", center, {spec.length, spec.bar_size, spec.bar_size}, yaw, bar_bottom));
  if (spec.garment_bottom > 0.0 && spec.garment_bottom < bar_bottom) {
    ids.push_back(add_block(scene, name + "_garments", center,
                            {spec.length - 2.0 * spec.bar_size, spec.garment_depth, bar_bottom - spec.garment_bottom},
                            yaw, spec.garment_bottom));
  }
  return ids;
}

/// Open shelving (a shoe rack, a metal shelf): four corner posts and evenly
/// spaced boards; between the boards a sensor sees through.
struct ShelvingSpec {
  Eigen::Vector3d size{1.2, 0.4, 1.2};  ///< [m] length (along yaw), depth, height
  int boards = 4;                       ///< boards from the bottom one up to the top, >= 1
  double bottom_board = 0.05;           ///< [m] upper surface of the lowest board
  double board_thickness = 0.02;        ///< [m]
  double post_size = 0.03;              ///< [m] side of the square posts
};

inline std::vector<std::uint32_t> add_shelving(Scene& scene, const std::string& name, const Eigen::Vector2d& center,
                                               double yaw = 0.0, const ShelvingSpec& spec = {}) {
  std::vector<std::uint32_t> ids;
  const double px = 0.5 * (spec.size.x() - spec.post_size);
  const double py = 0.5 * (spec.size.y() - spec.post_size);
  const double corners[4][2] = {{px, py}, {-px, py}, {-px, -py}, {px, -py}};
  for (int i = 0; i < 4; ++i) {
    ids.push_back(add_block(scene, name + "_post_" + std::to_string(i),
                            detail::place(center, yaw, corners[i][0], corners[i][1]),
                            {spec.post_size, spec.post_size, spec.size.z()}, yaw));
  }
  const double step = spec.boards > 1 ? (spec.size.z() - spec.bottom_board) / (spec.boards - 1) : 0.0;
  for (int i = 0; i < spec.boards; ++i) {
    const double top = spec.boards > 1 ? spec.bottom_board + i * step : spec.size.z();
    ids.push_back(add_block(scene, name + "_board_" + std::to_string(i), center,
                            {spec.size.x(), spec.size.y(), spec.board_thickness}, yaw, top - spec.board_thickness));
  }
  return ids;
}

/// A round (island) rack: a floor disk, a central pole and the ring of
/// hanging clothes as one cylinder from their hem to the ring.
struct RoundRackSpec {
  double garment_radius = 0.6;  ///< [m] outer reach of the hanging clothes
  double ring_height = 1.3;     ///< [m]
  double garment_bottom = 0.7;  ///< [m] hem of the clothes
  double pole_radius = 0.025;   ///< [m]
  double base_radius = 0.3;     ///< [m]
  double base_height = 0.04;    ///< [m]
};

inline std::vector<std::uint32_t> add_round_rack(Scene& scene, const std::string& name, const Eigen::Vector2d& center,
                                                 const RoundRackSpec& spec = {}) {
  return {detail::add_named_cylinder(scene, name + "_base", center, spec.base_radius, 0.0, spec.base_height),
          detail::add_named_cylinder(scene, name + "_pole", center, spec.pole_radius, spec.base_height,
                                     spec.ring_height),
          detail::add_named_cylinder(scene, name + "_garments", center, spec.garment_radius, spec.garment_bottom,
                                     spec.ring_height)};
}

}  // namespace travkit::sim
