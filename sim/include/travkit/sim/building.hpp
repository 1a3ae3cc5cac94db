#pragma once
// A building of several floors for the simulator: one Scene per floor, in
// that floor's frame (z = 0 on it), each with the shared plan of
// building_plan.hpp (outer walls, corridor, stairwell, lift shaft) and rooms
// and furniture of its own, so a map that mixes floors up shows it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/sim/building_plan.hpp"
#include "travkit/sim/furniture.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/scene.hpp"
#include "travkit/sim/staircase.hpp"

namespace travkit::sim {

/// [m] doors are open from the floor up to this height.
inline constexpr double kDoorHeight = 2.1;

/// How many floors, and how high.
struct BuildingSpec {
  int floors = 3;              ///< levels 0 (bottom) to floors - 1, in [2, 8]
  double storey_m = 3.5;       ///< [m] floor to floor, in [2.5, 6]
  double wall_height_m = 2.8;  ///< [m] walls and furniture stop below the next floor's slab, in [1, storey_m]

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using travkit::detail::throw_error;
    if (floors < 2 || floors > 8) throw_error("BuildingSpec: floors = ", floors, " must be in [2, 8]");
    if (!(storey_m >= 2.5 && storey_m <= 6.0)) throw_error("BuildingSpec: storey_m = ", storey_m, " must be in [2.5, 6]");
    if (!(wall_height_m >= 1.0 && wall_height_m <= storey_m)) {
      throw_error("BuildingSpec: wall_height_m = ", wall_height_m, " must be in [1, storey_m]");
    }
  }
};

/// A room off the corridor, entered through one door in the corridor's wall.
struct BuildingRoom {
  std::string name;    ///< "north_<i>" or "south_<i>", west to east
  Rect interior;       ///< [m] inside its walls
  double door_x = 0.0; ///< [m] centre of its door
  bool north = true;   ///< north of the corridor, else south of it
};

/// One floor: its scene in its own frame and its rooms.
struct BuildingFloor {
  int level = 0;          ///< 0 at the bottom
  double height_m = 0.0;  ///< [m] of its floor above level 0's
  Scene scene;            ///< this floor alone, z = 0 on it: what a sensor on it sees
  std::vector<BuildingRoom> rooms;
};

/// The building: floors bottom to top, all in one planar frame.
struct Building {
  BuildingSpec spec;
  std::vector<BuildingFloor> floors;

  /// [m] each level's height above level 0, bottom first.
  [[nodiscard]] std::vector<double> level_heights_m() const {
    std::vector<double> h;
    for (const BuildingFloor& f : floors) h.push_back(f.height_m);
    return h;
  }
};

namespace building_parts {

/// A wall along x from x0 to x1, from y0 to y1 and from z_min up to
/// `height`, with door gaps {from, to} in x that are open from z = 0 to
/// `door_top` [m] (closed below the floor and above the door).
inline void add_wall_along_x(Scene& scene, const std::string& name, double x0, double x1, double y0, double y1,
                             std::vector<std::pair<double, double>> doors, double height, double z_min = 0.0,
                             double door_top = std::numeric_limits<double>::infinity()) {
  std::sort(doors.begin(), doors.end());
  int piece = 0;
  const auto add = [&](double a, double b, double z0, double z1) {
    if (b - a < 1e-6 || z1 - z0 < 1e-6) return;
    const std::uint32_t id = scene.add_box(Box::axis_aligned({a, y0, z0}, {b, y1, z1}));
    scene.set_name(id, name + "_" + std::to_string(piece++));
  };
  double x = x0;
  for (const auto& door : doors) {
    add(x, std::max(x, door.first), z_min, height);
    add(std::max(x, door.first), std::max(x, door.second), z_min, 0.0);
    add(std::max(x, door.first), std::max(x, door.second), std::min(door_top, height), height);
    x = std::max(x, door.second);
  }
  add(x, x1, z_min, height);
}

/// A wall along y from y0 to y1, from x0 to x1 and from z_min up to `height`, without doors.
inline void add_wall_along_y(Scene& scene, const std::string& name, double x0, double x1, double y0, double y1,
                             double height, double z_min = 0.0) {
  const std::uint32_t id = scene.add_box(Box::axis_aligned({x0, y0, z_min}, {x1, y1, height}));
  scene.set_name(id, name);
}

/// The rooms of one side of the corridor between x_from and x_to: `count`
/// rooms split by partitions of wall thickness, the inner ones moved by
/// `shift` [m]; the door of room i sits off its centre by a level-dependent
/// amount, kept `door_margin` from the room's side walls.
inline std::vector<BuildingRoom> side_rooms(bool north, int level, int count, double x_from, double x_to,
                                            double shift, double door_margin, double door_step) {
  const double t = BuildingPlan::kWallThickness;
  std::vector<double> bounds{x_from};
  for (int i = 1; i < count; ++i) bounds.push_back(x_from + (x_to - x_from) * i / count + shift);
  bounds.push_back(x_to);
  std::vector<BuildingRoom> rooms;
  for (int i = 0; i < count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double x0 = i == 0 ? bounds[k] : bounds[k] + 0.5 * t;
    const double x1 = i == count - 1 ? bounds[k + 1] : bounds[k + 1] - 0.5 * t;
    const Rect r = north ? Rect{x0, x1, BuildingPlan::kCorridorNorth + t, BuildingPlan::kDepth}
                         : Rect{x0, x1, 0.0, BuildingPlan::kCorridorSouth - t};
    const double offset = double((level + i + (north ? 0 : 1)) % 3 - 1) * door_step;
    const double door = std::clamp(0.5 * (x0 + x1) + offset, x0 + door_margin, x1 - door_margin);
    rooms.push_back({(north ? "north_" : "south_") + std::to_string(i), r, door, north});
  }
  return rooms;
}

}  // namespace building_parts

/// The rooms of a level: north of the corridor 2 + level % 3 rooms, south
/// of it (between the stairwell and the lift) 1 + (level + 1) % 3, with
/// partitions and doors moved by the level, so no two levels of an
/// 8-floor building share a wall layout.
[[nodiscard]] inline std::vector<BuildingRoom> building_rooms(int level) {
  static constexpr double kNorthShift[8] = {0.0, 0.9, -0.7, 1.6, -1.3, 0.4, -1.8, 1.1};
  static constexpr double kSouthShift[8] = {0.0, -0.8, 0.0, 0.6, -0.5, 0.3, 0.7, -0.4};
  const std::size_t k = static_cast<std::size_t>(level % 8);
  const double t = BuildingPlan::kWallThickness;
  std::vector<BuildingRoom> rooms = building_parts::side_rooms(true, level, 2 + level % 3, 0.0, BuildingPlan::kWidth,
                                                               kNorthShift[k], 1.2, 1.2);
  const std::vector<BuildingRoom> south = building_parts::side_rooms(
      false, level, 1 + (level + 1) % 3, 5.0 + t, BuildingPlan::kShaftXMin - t, kSouthShift[k], 0.8, 1.5);
  rooms.insert(rooms.end(), south.begin(), south.end());
  return rooms;
}

/// One floor's scene: the floor plane, the shared plan, the stairs (lane A
/// up unless it is the top level, lane B down and the lower half landing
/// unless it is level 0), the level's rooms and their furniture.
/// \throw travkit::Error when spec fails validate() or level is not one of its floors.
[[nodiscard]] inline BuildingFloor make_building_floor(const BuildingSpec& spec, int level) {
  using P = BuildingPlan;
  spec.validate();
  if (level < 0 || level >= spec.floors) {
    travkit::detail::throw_error("make_building_floor: level ", level, " must be in [0, ", spec.floors, ")");
  }
  BuildingFloor floor{level, level * spec.storey_m, Scene{}, building_rooms(level)};
  Scene& s = floor.scene;
  const double h = spec.wall_height_m, t = P::kWallThickness, half = 0.5 * spec.storey_m;
  const std::uint32_t plane = s.add_plane(HorizontalPlane{0.0, {}});
  // The walls every floor shares (outer, stairwell, shaft) reach half a
  // storey below the floor, and their doors are closed there and above
  // kDoorHeight: a sensor on the first metre down the stairs or in the lift
  // car sees the stairwell or the shaft, not the void under this floor's walls.
  const double below = -half;
  const Rect in = P::interior();
  building_parts::add_wall_along_x(s, "outer_south", in.x_min - t, in.x_max + t, in.y_min - t, in.y_min, {}, h, below);
  building_parts::add_wall_along_x(s, "outer_north", in.x_min - t, in.x_max + t, in.y_max, in.y_max + t, {}, h, below);
  building_parts::add_wall_along_y(s, "outer_west", in.x_min - t, in.x_min, in.y_min, in.y_max, h, below);
  building_parts::add_wall_along_y(s, "outer_east", in.x_max, in.x_max + t, in.y_min, in.y_max, h, below);

  // Stairwell: north wall with its door at the west end, east wall, the wall between the lanes.
  const double door_top = std::min(kDoorHeight, h);
  building_parts::add_wall_along_x(s, "stairwell_north", 0.0, 5.0 + t, P::kCorridorSouth - t, P::kCorridorSouth,
                                   {{0.0, 2.0 * P::kStairDoorX}}, h, below, door_top);
  building_parts::add_wall_along_y(s, "stairwell_east", 5.0, 5.0 + t, 0.0, P::kCorridorSouth - t, h, below);
  building_parts::add_wall_along_y(s, "stairwell_middle", P::kStairLaneStartX, P::kStairLaneEndX, 1.0, 1.2, h, below);
  StaircaseSpec flight;
  flight.steps = P::kStairSteps;
  flight.rise = half / P::kStairSteps;
  flight.run = P::kStairRun;
  flight.width = 1.0;
  if (level + 1 < spec.floors) {
    flight.start = P::stairs_up();
    add_staircase(s, flight, "stairs_up");
    const std::uint32_t landing = s.add_box(Box::axis_aligned({P::kStairLaneEndX, 0.0, half - 0.15}, {5.0, 2.2, half}),
                                            SurfaceKind::kWalkable);
    s.set_name(landing, "stairs_upper_landing");
  }
  if (level > 0) {
    flight.start = P::stairs_down();
    flight.descending = true;
    add_staircase(s, flight, "stairs_down");
    s.add_hole(plane, {P::kStairLaneEndX, 5.0, 0.0, 2.2});
    const std::uint32_t landing = s.add_box(Box::axis_aligned({P::kStairLaneEndX, 0.0, -half - 0.15}, {5.0, 2.2, -half}),
                                            SurfaceKind::kWalkable);
    s.set_name(landing, "stairs_lower_landing");
  }

  // The shaft (its north wall with the lift door), the corridor's south
  // wall (doors of the south rooms) and north wall (doors of the north rooms).
  const double car_x = P::lift_car().x();
  building_parts::add_wall_along_x(s, "shaft_north", P::kShaftXMin - t, P::kShaftXMax + t, P::kCorridorSouth - t,
                                   P::kCorridorSouth,
                                   {{car_x - P::kShaftDoorHalfWidth, car_x + P::kShaftDoorHalfWidth}}, h, below,
                                   door_top);
  building_parts::add_wall_along_y(s, "shaft_west", P::kShaftXMin - t, P::kShaftXMin, 0.0, P::kCorridorSouth - t, h,
                                   below);
  building_parts::add_wall_along_y(s, "shaft_east", P::kShaftXMax, P::kShaftXMax + t, 0.0, P::kCorridorSouth - t, h,
                                   below);
  std::vector<std::pair<double, double>> south_doors, north_doors;
  for (const BuildingRoom& r : floor.rooms) {
    const double half_door = r.north ? 0.5 : 0.45;
    (r.north ? north_doors : south_doors).push_back({r.door_x - half_door, r.door_x + half_door});
  }
  building_parts::add_wall_along_x(s, "corridor_south", 5.0 + t, P::kShaftXMin - t, P::kCorridorSouth - t,
                                   P::kCorridorSouth, south_doors, h);
  building_parts::add_wall_along_x(s, "closet_north", P::kShaftXMax + t, P::kWidth, P::kCorridorSouth - t,
                                   P::kCorridorSouth, {}, h);
  building_parts::add_wall_along_x(s, "corridor_north", 0.0, P::kWidth, P::kCorridorNorth, P::kCorridorNorth + t,
                                   north_doors, h);

  // Partitions between rooms of one side, and furniture that differs by level and room.
  for (std::size_t i = 0; i < floor.rooms.size(); ++i) {
    const BuildingRoom& r = floor.rooms[i];
    const int n = level + static_cast<int>(i);
    const std::string name = r.name;
    const bool last_of_side = i + 1 == floor.rooms.size() || floor.rooms[i + 1].north != r.north;
    if (!last_of_side) building_parts::add_wall_along_y(s, name + "_east_wall", r.interior.x_max, r.interior.x_max + t,
                                                        r.interior.y_min, r.interior.y_max, h);
    const double cx = 0.5 * (r.interior.x_min + r.interior.x_max);
    if (r.north) {
      // A cabinet against the north wall, a shelf against the east wall, a table inside the walking loop.
      add_block(s, name + "_cabinet", {cx + double(n % 3 - 1), P::kDepth - 0.3}, {1.6, 0.6, 1.9});
      add_block(s, name + "_shelf", {r.interior.x_max - 0.25, 7.0 + 1.5 * double(n % 4)}, {1.2, 0.5, 1.2}, 0.5 * kPi<double>);
      const double loop_width = r.interior.width() - 2.4;
      if (loop_width >= 2.6) {
        add_block(s, name + "_table", {cx, 8.5 + 0.8 * double(n % 3 - 1)},
                  {std::min(2.0, loop_width - 1.4), 1.0 + 0.2 * double(n % 2), 0.75});
      }
    } else {
      add_block(s, name + "_cabinet", {cx + double(n % 3 - 1), 0.2}, {0.8, 0.4, 1.0});
    }
  }
  return floor;
}

/// All floors of `spec`, level 0 first.
/// \throw travkit::Error when spec fails validate().
[[nodiscard]] inline Building make_building(const BuildingSpec& spec = {}) {
  spec.validate();
  Building b{spec, {}};
  for (int level = 0; level < spec.floors; ++level) b.floors.push_back(make_building_floor(spec, level));
  return b;
}

/// The truth a map of `level` is scored against: fill_ground_truth of that
/// floor's scene over the building's interior and its outer walls (so a
/// map's hits on their faces have a wall cell beside them), in `grid`'s geometry.
/// \throw travkit::Error for a level the building does not have, or as fill_ground_truth.
inline void fill_floor_truth(const Building& building, int level, const GroundTruthBand& band,
                             mapping::OccupancyGrid& grid) {
  if (level < 0 || level >= static_cast<int>(building.floors.size())) {
    travkit::detail::throw_error("fill_floor_truth: level ", level, " must be in [0, ", building.floors.size(), ")");
  }
  const double t = BuildingPlan::kWallThickness;
  const Rect in = BuildingPlan::interior();
  fill_ground_truth(building.floors[static_cast<std::size_t>(level)].scene,
                    {in.x_min - t, in.x_max + t, in.y_min - t, in.y_max + t}, band, grid);
}

}  // namespace travkit::sim
