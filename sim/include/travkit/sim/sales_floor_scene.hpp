#pragma once
// Paper 003 Sec. 4.4: the RFID Lab's 17 m x 12 m mock sales floor.
#include <string>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/sim/furniture.hpp"
#include "travkit/sim/scene.hpp"
#include "travkit/sim/scene_info.hpp"

namespace travkit::sim {

/// Paper 003 Sec. 4.4 (Fig. 4.10): a 17 m x 12 m (204 m^2) enclosed clothing
/// store, walls 3 m high outside the area. The paper's blueprint is not
/// dimensioned, so positions are ours; kinds and the names used by its
/// obstacle-error Table 1 follow the text:
/// - "metal_shelf" along the north wall and "wooden_shelf" in the middle:
///   stocked with jeans, solid blocks 2.0 m and 1.5 m high;
/// - "lingerie_table", "controller_table": 0.75 m tops on 0.04 m legs, so a
///   2D LiDAR at 0.25 m sees only the legs (Sec. 4.4.3: the table is in the
///   Kinect map, not in the LiDAR map);
/// - "rack_1" .. "rack_6": clothes racks, bar at 1.4 m (dresses: 1.6 m),
///   garments from 0.6 m (dresses: 0.3 m) down, 0.04 m feet;
/// - "island_rack": a round rack, clothes from 0.7 to 1.3 m, r = 0.6 m;
/// - "shoe_rack": open shelving 1.2 x 0.4 x 1.2 m, boards at 0.05-1.2 m;
/// - "seating": a sofa (seat 0.45 m, back 0.85 m), a coffee table (top
///   0.42 m) and two chairs in the north-east corner.
[[nodiscard]] inline SceneWithInfo sales_floor_scene() {
  SceneWithInfo s{Scene{}, "sales_floor", Rect{0.0, 17.0, 0.0, 12.0}, Pose2{1.0, 6.0, 0.0},
                  "Paper 003 Sec. 4.4: 17 m x 12 m mock sales floor with shelves, racks and tables"};
  Scene& sc = s.scene;
  const double half_pi = 0.5 * kPi<double>;
  sc.set_name(sc.add_plane({0.0, {}}), "floor");
  add_walls(sc, "wall", s.area, 3.0);
  add_block(sc, "metal_shelf", {6.0, 11.75}, {6.0, 0.5, 2.0});
  add_block(sc, "wooden_shelf", {8.5, 6.0}, {3.0, 1.2, 1.5});

  TableSpec table;
  table.height = 0.75;
  table.size = {1.8, 0.9};
  add_table(sc, "lingerie_table", {3.0, 3.0}, 0.0, table);
  table.size = {1.5, 0.75};
  add_table(sc, "controller_table", {15.0, 1.0}, 0.0, table);

  RackSpec shirts;
  shirts.length = 1.5;
  add_clothes_rack(sc, "rack_1", {3.0, 6.0}, 0.0, shirts);
  add_clothes_rack(sc, "rack_2", {3.0, 7.5}, 0.0, shirts);
  add_clothes_rack(sc, "rack_3", {6.0, 3.0}, half_pi, shirts);
  add_clothes_rack(sc, "rack_4", {7.5, 3.0}, half_pi, shirts);
  RackSpec dresses = shirts;
  dresses.bar_height = 1.6;
  dresses.garment_bottom = 0.3;
  add_clothes_rack(sc, "rack_5", {11.5, 9.0}, 0.0, dresses);
  add_clothes_rack(sc, "rack_6", {11.5, 10.3}, 0.0, dresses);
  add_round_rack(sc, "island_rack", {12.0, 5.0});

  ShelvingSpec shoes;
  shoes.size = {1.2, 0.4, 1.2};
  shoes.boards = 4;
  add_shelving(sc, "shoe_rack", {16.75, 6.0}, half_pi, shoes);

  add_block(sc, "seating_sofa_seat", {14.5, 11.55}, {2.0, 0.8, 0.45});
  add_block(sc, "seating_sofa_back", {14.5, 11.9}, {2.0, 0.2, 0.85});
  TableSpec coffee;
  coffee.size = {1.0, 0.5};
  coffee.height = 0.42;
  add_table(sc, "seating_coffee_table", {14.5, 10.5}, 0.0, coffee);
  add_chair(sc, "seating_chair_0", {13.2, 10.5}, 0.0);
  add_chair(sc, "seating_chair_1", {15.8, 10.5}, kPi<double>);
  return s;
}

}  // namespace travkit::sim
