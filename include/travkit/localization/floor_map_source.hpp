#pragma once
// What MultiFloorAmcl needs of the maps of a building, and the choice of
// the link a robot came through. mapping::FloorMapSet is one such source;
// a user's type with the same two calls is another.
#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <utility>

#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::localization {

/// The FloorMapSource concept: what a type M needs for MultiFloorAmcl.
///   m.find_floor(id)        for an int floor id: a pointer (or anything
///                           that tests false when there is none and has
///                           ->grid) to the floor, whose `grid` meets the
///                           Grid concept of core/grid.hpp
/// Optionally m.link_ends(id): a range of the ways between `id` and other
/// floors, each element with
///   .link                   std::size_t index of the link
///   .pose                   Pose2 of its end on floor `id` (the map frame)
///   .other_floor            int, the floor at its other end
///   .other_pose             Pose2 of its end on other_floor
/// (mapping::FloorLinkEnd). Without it no link is known and every
/// arrival is global. All floors share one map frame, as FloorMapSet's do.
template <class M, class = void>
struct is_floor_map_source : std::false_type {};
template <class M>
struct is_floor_map_source<M, std::void_t<decltype(bool(std::declval<const M&>().find_floor(0))),
                                          decltype(std::declval<const M&>().find_floor(0)->grid)>>
    : std::bool_constant<is_grid_v<std::decay_t<decltype(std::declval<const M&>().find_floor(0)->grid)>>> {};
template <class M>
inline constexpr bool is_floor_map_source_v = is_floor_map_source<M>::value;

template <class M, class = void>
struct has_link_ends : std::false_type {};
template <class M>
struct has_link_ends<M, std::void_t<decltype(std::declval<const M&>().link_ends(0))>> : std::true_type {};
template <class M>
inline constexpr bool has_link_ends_v = has_link_ends<M>::value;

/// The link a robot came through, seen from the floor it reached.
struct LinkArrival {
  std::size_t link = 0;     ///< index of the link in the source
  Pose2 arrival;            ///< [m, m, rad] its end on the floor reached
  Pose2 departure;          ///< [m, m, rad] its end on the floor left
  double distance_m = 0.0;  ///< [m] from the departure end to the pose the robot left from
};

/// Of the links between from_floor and to_floor, the one whose end on
/// from_floor lies nearest `left_from` (the robot's pose when it left that
/// floor), if that end is within max_distance_m [m]; nullopt when there is
/// none, or when the source lists no links.
template <class FloorMaps>
[[nodiscard]] std::optional<LinkArrival> nearest_link_arrival(const FloorMaps& maps, int from_floor, int to_floor,
                                                              const Pose2& left_from, double max_distance_m) {
  static_assert(is_floor_map_source_v<FloorMaps>,
                "FloorMaps must have find_floor(int) giving a pointer to a floor with a Grid `grid`");
  std::optional<LinkArrival> best;
  if constexpr (has_link_ends_v<FloorMaps>) {
    for (const auto& end : maps.link_ends(to_floor)) {
      if (end.other_floor != from_floor) continue;
      const Pose2 departure(end.other_pose);
      const double d = std::hypot(departure.x - left_from.x, departure.y - left_from.y);
      if (!(d <= max_distance_m) || (best && !(d < best->distance_m))) continue;
      best = LinkArrival{std::size_t(end.link), Pose2(end.pose), departure, d};
    }
  } else {
    (void)maps, (void)from_floor, (void)to_floor, (void)left_from, (void)max_distance_m;
  }
  return best;
}

}  // namespace travkit::localization
