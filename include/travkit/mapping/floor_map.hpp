#pragma once
// One floor's map in a floor-map set, how the set makes the grid of a floor
// it meets for the first time, and the one geometry every floor shares.
#include <functional>
#include <type_traits>
#include <utility>

#include "travkit/core/error.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/floor_map_set_params.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit::mapping {

/// One floor's map: the grid of a BasicFloorMapSet<Grid>.
template <class Grid>
struct BasicFloorMap {
  int id = 0;            ///< the estimator's floor id
  double height_m = 0.0; ///< [m] above the first floor the set met, up positive
  Grid grid;
};
using FloorMap = BasicFloorMap<OccupancyGrid>;

/// Makes the empty grid of floor `floor_id` with the set's geometry
/// (width_cells, height_cells, resolution_m, origin of the params).
template <class Grid>
using FloorGridMaker = std::function<Grid(const FloorMapSetParams& params, int floor_id)>;

/// True for grid types the set can make without a FloorGridMaker: those
/// constructible as OccupancyGrid is, from (width, height, resolution,
/// origin, LogOddsParams).
template <class Grid>
inline constexpr bool is_default_floor_grid_v =
    std::is_constructible_v<Grid, int, int, double, const Pose2&, const LogOddsParams&>;

/// The maker used when none is given: the grid type's (width, height,
/// resolution, origin, log-odds) constructor.
template <class Grid>
[[nodiscard]] FloorGridMaker<Grid> default_floor_grid_maker() {
  static_assert(is_default_floor_grid_v<Grid>,
                "this grid type has no (width, height, resolution, origin, LogOddsParams) constructor: "
                "give the floor-map set a FloorGridMaker that makes an empty floor grid");
  return [](const FloorMapSetParams& p, int) {
    return Grid(p.width_cells, p.height_cells, p.resolution_m, p.origin, p.log_odds);
  };
}

/// \throw travkit::Error naming `who` and the floor unless `grid` has the
///        params' geometry exactly (size, resolution, origin): a link's two
///        ends and the floors' files are only comparable in one frame.
template <class Grid>
void check_floor_geometry(const Grid& grid, const FloorMapSetParams& params, int floor_id, const char* who) {
  check_grid(grid, who);
  const Pose2 o(grid.origin());
  if (int(grid.width()) != params.width_cells || int(grid.height()) != params.height_cells ||
      double(grid.resolution()) != params.resolution_m || o.x != params.origin.x || o.y != params.origin.y ||
      o.yaw != params.origin.yaw) {
    travkit::detail::throw_error(who, ": floor ", floor_id, " grid (", int(grid.width()), " x ", int(grid.height()),
                                 " at ", double(grid.resolution()), " m) differs from the set's geometry (",
                                 params.width_cells, " x ", params.height_cells, " at ", params.resolution_m,
                                 " m, same origin)");
  }
}

}  // namespace travkit::mapping
