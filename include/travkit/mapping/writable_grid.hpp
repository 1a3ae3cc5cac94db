#pragma once
// What scan and cloud insertion need of a grid beyond the read-only Grid
// concept: the two evidence updates of an inverse sensor model. travkit's
// OccupancyGrid keeps log-odds; a user's grid may keep hit and miss counts,
// a costmap layer or anything else, and insertion does not care how.
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::mapping {

/// The WritableGrid concept: a Grid (core/grid.hpp) that also takes
///   g.update_hit(i, j)    one observation that cell (i, j) is occupied
///   g.update_miss(i, j)   one observation that cell (i, j) is free
/// Insertion calls them only for cells inside the grid (0 <= i < width,
/// 0 <= j < height), so they need no bounds check of their own; a value
/// they return is ignored.
template <class G, class = void>
struct is_writable_grid : std::false_type {};
template <class G>
struct is_writable_grid<G, std::void_t<decltype(std::declval<G&>().update_hit(0, 0)),
                                       decltype(std::declval<G&>().update_miss(0, 0))>>
    : std::bool_constant<is_grid_v<G>> {};
template <class G>
inline constexpr bool is_writable_grid_v = is_writable_grid<G>::value;

/// A grid's geometry as insertion uses it, read once per call: the
/// origin's inverse costs a sine and a cosine, which a per-beam or
/// per-point conversion should not pay again.
class GridGeometry {
 public:
  template <class G>
  explicit GridGeometry(const G& grid)
      : grid_from_world_(Pose2(grid.origin()).inverse()),
        resolution_(double(grid.resolution())),
        width_(int(grid.width())),
        height_(int(grid.height())) {}

  /// World point [m] to continuous grid coordinates [cells]: cell (i, j)
  /// spans [i, i+1) x [j, j+1) (as OccupancyGrid::world_to_grid).
  [[nodiscard]] Eigen::Vector2d to_grid(double x, double y) const noexcept {
    return grid_from_world_.transform(Eigen::Vector2d(x, y)) / resolution_;
  }
  [[nodiscard]] bool contains(int i, int j) const noexcept { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }

 private:
  Pose2 grid_from_world_;
  double resolution_;
  int width_, height_;
};

/// Fails to compile, with a message naming the concept, for a grid
/// insertion cannot write.
template <class G>
constexpr void require_writable_grid() noexcept {
  static_assert(is_writable_grid_v<G>,
                "the grid type needs the Grid concept's width(), height(), resolution(), origin() and "
                "occupancy(i, j), and update_hit(i, j) and update_miss(i, j); see travkit/mapping/writable_grid.hpp");
}

}  // namespace travkit::mapping
