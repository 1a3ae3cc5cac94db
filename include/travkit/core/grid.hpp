#pragma once
// The one grid concept every map reader accepts (exploration, the
// likelihood field, AMCL, the traversable area, map files): travkit's own
// OccupancyGrid, a nav_msgs/OccupancyGrid's data seen in place, a
// map_server image, or a user's grid type, none of them copied.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"

namespace travkit {

/// The Grid concept: what a type G needs for travkit to read it as a map.
///   g.width(), g.height()   int [cells]; cell (i, j), i along the origin's +x
///                           (columns), j along its +y (rows)
///   g.resolution()          double [m], the side of a cell
///   g.origin()              Pose2 of cell (0, 0)'s lower-left corner in the
///                           world frame (map_server's origin)
///   g.occupancy(i, j)       float P(occupied) in [0, 1] for 0 <= i < width,
///                           0 <= j < height; NaN or any value outside
///                           [0, 1] means unknown
/// Optionally g.free_threshold() and g.occupied_threshold(): the
/// probabilities below / above which its cells are free / occupied (see
/// grid_thresholds). Readers check the geometry once with check_grid.
template <class G, class = void>
struct is_grid : std::false_type {};
template <class G>
struct is_grid<G, std::void_t<decltype(int(std::declval<const G&>().width())),
                              decltype(int(std::declval<const G&>().height())),
                              decltype(double(std::declval<const G&>().resolution())),
                              decltype(Pose2(std::declval<const G&>().origin())),
                              decltype(float(std::declval<const G&>().occupancy(0, 0)))>> : std::true_type {};
template <class G>
inline constexpr bool is_grid_v = is_grid<G>::value;

/// What a cell is, by a grid's thresholds.
enum class CellState : std::uint8_t { kUnknown, kFree, kOccupied };

/// Probabilities below `free` are free, above `occupied` occupied. The
/// defaults are map_server's free_thresh and occupied_thresh.
struct GridThresholds {
  float free = 0.196f;
  float occupied = 0.65f;
};

namespace detail {
template <class G, class = void>
struct has_thresholds : std::false_type {};
template <class G>
struct has_thresholds<G, std::void_t<decltype(float(std::declval<const G&>().free_threshold())),
                                     decltype(float(std::declval<const G&>().occupied_threshold()))>>
    : std::true_type {};
}  // namespace detail

/// The grid's own thresholds when it has them, map_server's otherwise.
template <class G>
[[nodiscard]] GridThresholds grid_thresholds(const G& grid) noexcept {
  if constexpr (detail::has_thresholds<G>::value) {
    return {float(grid.free_threshold()), float(grid.occupied_threshold())};
  } else {
    (void)grid;
    return {};
  }
}

/// The state of cell (i, j) (inside the grid) under thresholds `t`.
template <class G>
[[nodiscard]] CellState cell_state(const G& grid, int i, int j, const GridThresholds& t) noexcept {
  const float p = float(grid.occupancy(i, j));
  if (!(p >= 0.0f && p <= 1.0f)) return CellState::kUnknown;
  if (p > t.occupied) return CellState::kOccupied;
  if (p < t.free) return CellState::kFree;
  return CellState::kUnknown;
}

/// The cell (i, j) holding world point (x, y) [m], or nullopt outside the
/// grid (or for a non-finite point).
template <class G>
[[nodiscard]] std::optional<Eigen::Vector2i> world_to_cell(const G& grid, double x, double y) noexcept {
  const Eigen::Vector2d g = Pose2(grid.origin()).inverse().transform(Eigen::Vector2d(x, y)) / double(grid.resolution());
  if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < double(grid.width()) && g.y() < double(grid.height()))) {
    return std::nullopt;
  }
  return Eigen::Vector2i(static_cast<int>(g.x()), static_cast<int>(g.y()));
}

/// Caps width * height so a bad size cannot allocate more than ~320 MiB in
/// the per-cell buffers readers build.
inline constexpr std::int64_t kMaxGridCells = std::int64_t(1) << 26;

/// Checks the geometry a reader relies on.
/// \throw travkit::Error naming `who` unless width and height are positive
///        with width * height <= kMaxGridCells, the resolution is finite and
///        > 0 and the origin is finite.
template <class G>
void check_grid(const G& grid, const char* who) {
  static_assert(is_grid_v<G>,
                "the grid type needs width(), height(), resolution(), origin() and occupancy(i, j); "
                "see the Grid concept in travkit/core/grid.hpp");
  const int w = int(grid.width()), h = int(grid.height());
  if (w <= 0 || h <= 0) detail::throw_error(who, ": grid size ", w, " x ", h, " must be positive");
  if (std::int64_t(w) * h > kMaxGridCells) {
    detail::throw_error(who, ": grid of ", w, " x ", h, " cells exceeds the limit of ", kMaxGridCells);
  }
  const double resolution = double(grid.resolution());
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    detail::throw_error(who, ": grid resolution ", resolution, " m must be finite and > 0");
  }
  if (!is_finite(Pose2(grid.origin()))) detail::throw_error(who, ": grid origin must be finite");
}

/// nav_msgs/OccupancyGrid data seen as a Grid, in place: row-major from cell
/// (0, 0), rows along +y; v in 0..100 is P = v / 100, anything else (-1)
/// unknown. Fill it from a message's info (width, height, resolution,
/// origin's x, y and yaw) and data.data(); the data must outlive the view.
struct RosGridView {
  int width_cells = 0;
  int height_cells = 0;
  double resolution_m = 0.05;
  Pose2 origin_pose;
  const std::int8_t* data = nullptr;  ///< width_cells * height_cells values

  [[nodiscard]] int width() const noexcept { return width_cells; }
  [[nodiscard]] int height() const noexcept { return height_cells; }
  [[nodiscard]] double resolution() const noexcept { return resolution_m; }
  [[nodiscard]] Pose2 origin() const noexcept { return origin_pose; }
  [[nodiscard]] float occupancy(int i, int j) const noexcept {
    const int v = data[std::size_t(j) * std::size_t(width_cells) + std::size_t(i)];
    return v < 0 || v > 100 ? std::numeric_limits<float>::quiet_NaN() : float(v) / 100.0f;
  }
};

}  // namespace travkit
