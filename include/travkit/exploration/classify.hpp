#pragma once
// Classification of any occupancy grid into open / unknown / occupied by
// thresholds around the prior probability: travkit's OccupancyGrid, ROS
// nav_msgs/OccupancyGrid data (0..100, -1 unknown), map_server PGM images,
// or a user's grid through the small Grid concept below.
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "travkit/core/error.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit::exploration {

/// Thresholds on P(occupied). The defaults are map_server's free_thresh and
/// occupied_thresh, so a map_saver PGM (254 free, 205 unknown, 0 occupied)
/// and a ROS trinary map (0 / -1 / 100) classify as they were written.
struct ClassificationParams {
  float free_threshold = 0.196f;     ///< open below this probability, in [0, 0.5]
  float occupied_threshold = 0.65f;  ///< occupied above this probability, in [0.5, 1], > free_threshold

  /// \throw travkit::Error naming the field unless 0 <= free_threshold <= 0.5
  ///        <= occupied_threshold <= 1 and free_threshold < occupied_threshold:
  ///        the prior 0.5 must itself classify as unknown.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(free_threshold >= 0.0f && free_threshold <= 0.5f)) {
      throw_error("ClassificationParams.free_threshold = ", free_threshold, " must be in [0, 0.5]");
    }
    if (!(occupied_threshold >= 0.5f && occupied_threshold <= 1.0f)) {
      throw_error("ClassificationParams.occupied_threshold = ", occupied_threshold, " must be in [0.5, 1]");
    }
    if (!(free_threshold < occupied_threshold)) {
      throw_error("ClassificationParams.free_threshold = ", free_threshold, " must be < occupied_threshold = ",
                  occupied_threshold);
    }
  }

  /// The class of probability p; NaN or p outside [0, 1] is unknown.
  [[nodiscard]] CellClass classify(float p) const noexcept {
    if (!(p >= 0.0f && p <= 1.0f)) return CellClass::kUnknown;
    if (p < free_threshold) return CellClass::kOpen;
    if (p > occupied_threshold) return CellClass::kOccupied;
    return CellClass::kUnknown;
  }
};

/// The Grid concept (core/grid.hpp) and the in-place view of
/// nav_msgs/OccupancyGrid data, under the names exploration always had.
using travkit::is_grid;
using travkit::RosGridView;

/// A map_server PGM (io::read_pnm_file) seen as a Grid: image row 0 is the
/// top of the map, so cell (i, j) is pixel (i, height - 1 - j), and
/// P = (maxval - v) / maxval, or v / maxval when `negate` (map_server's
/// rule). The image is not copied and must outlive the view.
struct PgmGridView {
  const io::GrayImage* image = nullptr;
  double resolution_m = 0.05;
  Pose2 origin_pose;
  bool negate = false;

  [[nodiscard]] int width() const noexcept { return static_cast<int>(image->width); }
  [[nodiscard]] int height() const noexcept { return static_cast<int>(image->height); }
  [[nodiscard]] double resolution() const noexcept { return resolution_m; }
  [[nodiscard]] Pose2 origin() const noexcept { return origin_pose; }
  [[nodiscard]] float occupancy(int i, int j) const noexcept {
    const std::size_t row = std::size_t(height() - 1 - j);
    const float v = float(image->pixels[row * image->width + std::size_t(i)]);
    const float maxval = float(image->maxval);
    return negate ? v / maxval : (maxval - v) / maxval;
  }
};

/// Classifies the cells of `window` (clipped to the grid) into `out`, which
/// must already have the grid's geometry (classify() sets it up). This is
/// the per-scan step of an incremental update.
/// \throw travkit::Error when params are invalid.
template <class Grid>
void classify_window(const Grid& grid, const ClassificationParams& params, const CellWindow& window,
                     ClassifiedGrid& out) {
  static_assert(is_grid<Grid>::value,
                "classify: the grid type needs width(), height(), resolution(), origin() and occupancy(i, j); "
                "see the Grid concept in travkit/core/grid.hpp");
  params.validate();
  const CellWindow w = window.clipped(out.width(), out.height());
  for (int j = w.j_begin; j < w.j_end; ++j) {
    for (int i = w.i_begin; i < w.i_end; ++i) out.set(i, j, params.classify(float(grid.occupancy(i, j))));
  }
}

/// Classifies a whole Grid into `out`, giving it the grid's geometry.
/// \throw travkit::Error for invalid params or geometry (as ClassifiedGrid::reset).
template <class Grid>
void classify(const Grid& grid, const ClassificationParams& params, ClassifiedGrid& out) {
  static_assert(is_grid<Grid>::value,
                "classify: the grid type needs width(), height(), resolution(), origin() and occupancy(i, j); "
                "see the Grid concept in travkit/core/grid.hpp");
  params.validate();
  out.reset(grid.width(), grid.height(), double(grid.resolution()), Pose2(grid.origin()));
  classify_window(grid, params, CellWindow::whole(out.width(), out.height()), out);
}

/// travkit's grid with thresholds of the caller's choosing: never observed
/// is unknown, otherwise P against the thresholds, compared in log-odds so
/// no exp() is taken per cell.
/// \throw travkit::Error when params are invalid.
inline void classify_window(const mapping::OccupancyGrid& grid, const ClassificationParams& params,
                            const CellWindow& window, ClassifiedGrid& out) {
  params.validate();
  // log_odds(0) = -inf and log_odds(1) = +inf keep the comparisons right at the ends.
  const float l_free = params.free_threshold <= 0.0f ? -HUGE_VALF : mapping::log_odds(params.free_threshold);
  const float l_occupied =
      params.occupied_threshold >= 1.0f ? HUGE_VALF : mapping::log_odds(params.occupied_threshold);
  const CellWindow w = window.clipped(out.width(), out.height());
  for (int j = w.j_begin; j < w.j_end; ++j) {
    for (int i = w.i_begin; i < w.i_end; ++i) {
      CellClass c = CellClass::kUnknown;
      if (grid.observed(i, j)) {
        const float l = grid.log_odds_at(i, j);
        c = l < l_free ? CellClass::kOpen : l > l_occupied ? CellClass::kOccupied : CellClass::kUnknown;
      }
      out.set(i, j, c);
    }
  }
}

/// The thresholds an OccupancyGrid's own state() uses.
[[nodiscard]] inline ClassificationParams grid_thresholds(const mapping::OccupancyGrid& grid) noexcept {
  return {grid.params().free_threshold, grid.params().occupied_threshold};
}

/// travkit's grid classified as its own state() does (the same thresholds).
inline void classify(const mapping::OccupancyGrid& grid, ClassifiedGrid& out) {
  out.reset(grid.width(), grid.height(), grid.resolution(), grid.origin());
  classify_window(grid, grid_thresholds(grid), CellWindow::whole(grid.width(), grid.height()), out);
}

}  // namespace travkit::exploration
