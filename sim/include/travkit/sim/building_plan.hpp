#pragma once
// The fixed plan every floor of the simulated building shares: the outer
// walls, the corridor, the stairwell in the south-west corner and the lift
// shaft in the south-east, and the places where the stairs and the lift car
// are entered and left. Floor-specific rooms are in building.hpp.
#include <Eigen/Core>

#include "travkit/sim/primitives.hpp"

namespace travkit::sim {

/// The shared plan of the building [m], in the map frame all floors share
/// (x east, y north, each floor's z = 0 on its own floor).
///
///     y 14 +-----------------------------------------------+
///          |  north rooms (floor-specific partitions)      |
///     4.6  +--door---------door-----------door-------------+
///          |  corridor (centre line y = 3.4)               |
///     2.4  +door+----------+--door--+-door-+--+door+--+----+
///          |stairwell      | south rooms (per floor) |lift|closet
///        0 +---------------+-------------------------+----+----+
///          0               5.2                     19.8  22.2  24
///
/// The stairwell (x 0-5, y 0-2.2) holds a half-landing stair: lane A
/// (y 1.2-2.2) climbs east from the stair foot to the half landing at
/// x 4-5, lane B (y 0-1.0) climbs west from there to the next floor, with a
/// wall between the lanes. So on every floor the way up starts at the foot
/// of lane A and the way down at the top of lane B.
struct BuildingPlan {
  static constexpr double kWidth = 24.0;         ///< [m] interior along x
  static constexpr double kDepth = 14.0;         ///< [m] interior along y
  static constexpr double kWallThickness = 0.2;  ///< [m] every wall
  static constexpr double kCorridorY = 3.4;      ///< [m] centre line of the corridor
  static constexpr double kCorridorSouth = 2.4;  ///< [m] south face of the corridor (north face of the south walls)
  static constexpr double kCorridorNorth = 4.4;  ///< [m] north face of the corridor (south face of its north wall)
  static constexpr double kStairDoorX = 0.55;    ///< [m] centre of the stairwell door, 1.1 m wide from x = 0
  static constexpr double kStairLaneStartX = 1.2;  ///< [m] where both flights meet the floor
  static constexpr double kStairLaneEndX = 4.0;    ///< [m] where both flights meet the half landing
  static constexpr double kLaneAY = 1.7;           ///< [m] centre of lane A (up from this floor)
  static constexpr double kLaneBY = 0.5;           ///< [m] centre of lane B (down from this floor)
  static constexpr double kLandingTurnX = 4.5;     ///< [m] where a walker turns on the half landing
  static constexpr double kFloorLandingX = 0.6;    ///< [m] where a walker turns on a floor's landing
  static constexpr int kStairSteps = 10;           ///< steps per flight (two flights per storey)
  static constexpr double kStairRun = 0.28;        ///< [m] tread depth: 10 x 0.28 = 2.8 m per flight
  static constexpr double kShaftXMin = 20.0;       ///< [m] lift shaft interior, x from
  static constexpr double kShaftXMax = 22.0;       ///< [m] lift shaft interior, x to (y 0 to 2.2)
  static constexpr double kShaftDoorHalfWidth = 0.5;  ///< [m] the shaft door is 1 m wide

  /// The floor inside the outer walls, where maps are scored.
  [[nodiscard]] static Rect interior() noexcept { return {0.0, kWidth, 0.0, kDepth}; }
  /// [m] the foot of the way up on every floor: lane A's first step edge.
  [[nodiscard]] static Eigen::Vector2d stairs_up() noexcept { return {kStairLaneStartX, kLaneAY}; }
  /// [m] the top of the way down on every floor: lane B's top edge.
  [[nodiscard]] static Eigen::Vector2d stairs_down() noexcept { return {kStairLaneStartX, kLaneBY}; }
  /// [m] where a rider stands in the lift car, on every floor.
  [[nodiscard]] static Eigen::Vector2d lift_car() noexcept { return {0.5 * (kShaftXMin + kShaftXMax), 1.1}; }
  /// [m] a point in the corridor every floor has: where routes start and maps are scored from.
  [[nodiscard]] static Eigen::Vector2d hub() noexcept { return {12.0, kCorridorY}; }
};

}  // namespace travkit::sim
