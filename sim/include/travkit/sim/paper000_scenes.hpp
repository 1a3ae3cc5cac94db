#pragma once
// The scenes of paper 000's experiments (Sec. IV-C, IV-D: Fig. 6, 7, 8 and
// Table IV). Comments give the heights that make the paper's observations
// hold for a 2D LiDAR at h_f = 0.25 m and robots of height h_r = 0.25, 0.40
// and 1.00 m.
#include <string>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/sim/furniture.hpp"
#include "travkit/sim/scene.hpp"
#include "travkit/sim/scene_info.hpp"
#include "travkit/sim/staircase.hpp"

namespace travkit::sim {

/// Paper 000 Fig. 6: the robot at the origin facing +x, a 6 m x 5 m room
/// (walls 2.5 m) and three obstacles 2-2.5 m ahead, within +-30 deg:
/// - chair at (2.0, 1.0): base disk r = 0.30 m at z 0.04-0.12, pole
///   r = 0.025 m up to the seat at 0.43-0.48 m, backrest to 0.93 m. A 2D
///   LiDAR at 0.25 m sees only the pole; h_r = 0.25 and 0.40 both see the base.
/// - box at (2.5, 0.0): 0.4 x 0.4 x 0.20 m, below the 2D LiDAR's 0.25 m.
/// - table at (2.0, -1.0): 0.8 x 0.6 m top from 0.30 to 0.34 m on four
///   0.03 m legs. Underside 0.30 lies in (0.25, 0.40): a 25 cm robot passes
///   under it (only legs block), a 40 cm robot does not.
[[nodiscard]] inline SceneWithInfo fig6_static_scene() {
  SceneWithInfo s{Scene{}, "fig6_static", Rect{-1.5, 4.5, -2.5, 2.5}, Pose2{0.0, 0.0, 0.0},
                  "Paper 000 Fig. 6: chair, low box and low table in front of a static robot"};
  s.scene.set_name(s.scene.add_plane({0.0, {}}), "floor");
  add_walls(s.scene, "wall", s.area, 2.5);
  add_chair(s.scene, "chair", {2.0, 1.0}, kPi<double>);  // facing the robot
  add_block(s.scene, "box", {2.5, 0.0}, {0.4, 0.4, 0.20});
  TableSpec low_table;
  low_table.size = {0.8, 0.6};
  low_table.height = 0.34;
  low_table.top_thickness = 0.04;
  low_table.leg_size = 0.03;
  add_table(s.scene, "table", {2.0, -1.0}, 0.0, low_table);
  return s;
}

/// Paper 000 Fig. 7 / Table IV: a 9 m x 8 m office (72 m^2 inside the walls)
/// with cabinets, boxes, desks, low tables and Fig. 6 chairs. Heights:
/// - solid at 0.25 m (seen by the 2D LiDAR): cabinets, shelves and a
///   radiator 0.6-2.0 m high, boxes 0.30-0.50 m; 2D free area 66.9 m^2
///   (Table IV: 66.8).
/// - below 0.25 m: chair bases (0.04-0.12 m), two 0.20 m boxes; h_r = 0.25
///   free 64.9 (Table IV: 64.7).
/// - low tables, undersides 0.31-0.39 m, four of them forming the "wide
///   section of tables" in the bottom-left corner (x, y < 2.4 m); h_r = 0.40
///   free 62.2 (Table IV: 62.1).
/// - desks (top 0.72 m), a meeting table (0.74 m), chair seats (0.43 m), a
///   counter (0.95 m) and a wall shelf at 0.90 m; h_r = 1.00 free 53.8
///   (Table IV: 53.5). The 2D LiDAR sees only their legs and poles.
[[nodiscard]] inline SceneWithInfo office_scene() {
  SceneWithInfo s{Scene{}, "office", Rect{0.0, 9.0, 0.0, 8.0}, Pose2{6.0, 3.2, 0.0},
                  "Paper 000 Fig. 7: office with desks, low tables, chairs, boxes and cabinets"};
  Scene& sc = s.scene;
  sc.set_name(sc.add_plane({0.0, {}}), "floor");
  add_walls(sc, "wall", s.area, 2.5);
  const double half_pi = 0.5 * kPi<double>;
  // Solid furniture, seen by a 2D LiDAR.
  add_block(sc, "cabinet_0", {1.0, 7.75}, {1.0, 0.5, 1.9});
  add_block(sc, "cabinet_1", {2.1, 7.75}, {1.0, 0.5, 1.9});
  add_block(sc, "cabinet_2", {7.9, 7.775}, {0.8, 0.45, 1.2});
  add_block(sc, "filing_cabinet_0", {3.3, 7.7}, {0.5, 0.6, 1.0});
  add_block(sc, "filing_cabinet_1", {3.85, 7.7}, {0.5, 0.6, 1.0});
  add_block(sc, "bookshelf", {0.175, 5.0}, {1.8, 0.35, 2.0}, half_pi);
  add_block(sc, "sideboard", {0.25, 3.2}, {1.2, 0.5, 0.9}, half_pi);
  add_block(sc, "printer", {8.65, 6.6}, {0.6, 0.5, 1.0});
  add_block(sc, "server_rack", {8.65, 7.55}, {0.6, 0.8, 1.8});
  add_block(sc, "radiator", {4.5, 0.05}, {1.0, 0.1, 0.6});
  add_block(sc, "box_0", {3.5, 0.6}, {0.6, 0.4, 0.45});
  add_block(sc, "box_1", {6.0, 0.5}, {0.5, 0.5, 0.30});
  add_block(sc, "box_2", {6.8, 2.5}, {0.6, 0.6, 0.50});
  add_block(sc, "box_3", {2.8, 5.8}, {0.4, 0.4, 0.35});
  // Below the 2D LiDAR plane.
  add_block(sc, "low_box_0", {5.5, 2.0}, {0.5, 0.4, 0.20});
  add_block(sc, "low_box_1", {3.0, 3.0}, {0.4, 0.3, 0.20}, 0.3);
  // The wide section of low tables, bottom-left.
  const double low_tops[4] = {0.36, 0.40, 0.42, 0.44};
  const Eigen::Vector2d low_centres[4] = {{0.9, 0.7}, {2.1, 0.7}, {0.9, 1.6}, {2.1, 1.6}};
  for (int i = 0; i < 4; ++i) {
    TableSpec low;
    low.size = {1.0, 0.65};
    low.height = low_tops[i];
    low.top_thickness = 0.05;
    add_table(sc, "low_table_" + std::to_string(i), low_centres[i], 0.0, low);
  }
  // Desks and their chairs: three along the east wall, two along the north wall.
  TableSpec desk;
  desk.size = {1.4, 0.7};
  for (int i = 0; i < 3; ++i) {
    const double y = 1.6 + 1.6 * i;
    add_table(sc, "desk_" + std::to_string(i), {8.6, y}, half_pi, desk);
    add_chair(sc, "chair_" + std::to_string(i), {7.85, y}, 0.0);
  }
  for (int i = 0; i < 2; ++i) {
    const double x = 5.0 + 1.6 * i;
    add_table(sc, "desk_" + std::to_string(3 + i), {x, 7.6}, 0.0, desk);
    add_chair(sc, "chair_" + std::to_string(3 + i), {x, 6.85}, half_pi);
  }
  TableSpec meeting;
  meeting.size = {2.0, 1.0};
  meeting.height = 0.74;
  add_table(sc, "meeting_table", {4.2, 4.2}, 0.0, meeting);
  add_chair(sc, "chair_5", {4.2, 3.4}, half_pi);
  TableSpec counter;
  counter.size = {1.6, 0.6};
  counter.height = 0.95;
  add_table(sc, "counter", {2.0, 6.3}, 0.0, counter);
  add_block(sc, "wall_shelf", {7.0, 0.15}, {2.0, 0.3, 0.05}, 0.0, 0.90);
  return s;
}

/// Paper 000 Fig. 8: a 6 m x 4 m room (24 m^2) with a descending staircase,
/// 10 steps of 0.17 m x 0.28 m, 1.0 m wide, cut into the floor along the
/// south wall (stairwell x 3.0-5.8, y 0.15-1.15, 2.8 m^2, floor down to
/// -1.70 m) and no railing, so a 2D LiDAR at 0.25 m never sees it. The 2D
/// LiDAR's free area, stairwell included, is 18.7 m^2 (Table IV: 18.42).
[[nodiscard]] inline SceneWithInfo stairs_scene() {
  SceneWithInfo s{Scene{}, "stairs", Rect{0.0, 6.0, 0.0, 4.0}, Pose2{1.0, 2.2, 0.0},
                  "Paper 000 Fig. 8: small room with a descending staircase a 2D LiDAR cannot see"};
  Scene& sc = s.scene;
  sc.set_name(sc.add_plane({0.0, {}}), "floor");
  add_walls(sc, "wall", s.area, 2.5);
  StaircaseSpec stairs;
  stairs.start = {3.0, 0.65};
  stairs.yaw = 0.0;
  stairs.steps = 10;
  stairs.rise = 0.17;
  stairs.run = 0.28;
  stairs.width = 1.0;
  stairs.descending = true;
  add_staircase(sc, stairs, "stairs");
  for (int i = 0; i < 3; ++i) add_block(sc, "cabinet_" + std::to_string(i), {0.6 + 1.0 * i, 3.7}, {1.0, 0.6, 1.9});
  add_block(sc, "shelf", {5.0, 3.8}, {2.0, 0.4, 2.0});
  add_block(sc, "crate", {0.5, 0.5}, {1.0, 1.0, 0.8});
  add_block(sc, "lockers", {3.8, 3.75}, {1.0, 0.5, 1.8});
  add_block(sc, "small_cabinet", {5.6, 2.4}, {0.8, 0.5, 1.2}, 0.5 * kPi<double>);
  for (int i = 0; i < 3; ++i) add_block(sc, "box_" + std::to_string(i), {1.6 + 0.7 * i, 0.3}, {0.6, 0.5, 0.5});
  add_table(sc, "table", {2.4, 2.2}, 0.0, TableSpec{});
  add_chair(sc, "chair", {2.4, 1.5}, 0.5 * kPi<double>);
  return s;
}

}  // namespace travkit::sim
