#pragma once
// What a FloorMapSet needs to know before the first floor is seen: the
// geometry every floor's grid gets, how the grids and the links are updated,
// and how long poses are remembered.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "travkit/core/error.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit::mapping {

/// Parameters of FloorMapSet. Every floor gets a grid of the same geometry,
/// so a staircase's two ends can be compared in one frame and the files of
/// all floors line up.
struct FloorMapSetParams {
  int width_cells = 800;       ///< [cells] each floor's grid along its origin's +x, > 0
  int height_cells = 800;      ///< [cells] each floor's grid along its origin's +y, > 0
  double resolution_m = 0.05;  ///< [m] cell side, finite and > 0
  Pose2 origin{-20.0, -20.0, 0.0};  ///< [m, m, rad] cell (0, 0)'s lower-left corner (map_server's origin), finite
  LogOddsParams log_odds;      ///< the inverse sensor model of every floor's grid
  CloudBandParams cloud_band;  ///< the obstacle band of insert_cloud, in the floor's frame (z = 0 on it)
  /// [m] a trip between the same two floors whose both ends lie within this
  /// of an existing link's ends is the same staircase or elevator again.
  /// 2 m: a flight of stairs is 1-1.5 m wide and a landing a few metres
  /// long, so two trips through one stairwell land within it, while two
  /// stairwells or a lift and its building's stairs are further apart. In (0, 100].
  double link_merge_distance_m = 2.0;
  /// [s] how long poses are remembered: a transition is reported after it
  /// ended, and its start must still be in the history. A 42-storey climb
  /// takes 8-11 minutes (tests/data/baro, everest), plus the up to 40 s
  /// the estimator waits to be sure it ended. In (0, 86400].
  double pose_history_s = 1800.0;
  /// The most poses remembered, however fast they come (50 Hz for 30
  /// minutes is 90,000 poses, 2.9 MB). In [1, 10^7].
  std::size_t max_history_poses = 100000;
  /// [s] a transition's end is placed at the newest pose at or before its
  /// time, and only if that pose is at most this much older: a robot moves
  /// about 1 m/s, so an older pose puts the staircase too far off. In [0, 3600].
  double max_pose_age_s = 5.0;

  /// \throw travkit::Error naming the first field out of its range.
  void validate() const {
    using travkit::detail::throw_error;
    if (width_cells <= 0 || height_cells <= 0) {
      throw_error("FloorMapSetParams: width_cells x height_cells = ", width_cells, " x ", height_cells,
                  " must be positive");
    }
    if (std::int64_t(width_cells) * height_cells > kMaxGridCells) {
      throw_error("FloorMapSetParams: ", width_cells, " x ", height_cells, " cells exceed the limit of ",
                  kMaxGridCells);
    }
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) {
      throw_error("FloorMapSetParams: resolution_m = ", resolution_m, " m must be finite and > 0");
    }
    if (!is_finite(origin)) throw_error("FloorMapSetParams: origin must be finite");
    log_odds.validate();
    cloud_band.validate();
    if (!(link_merge_distance_m > 0.0 && link_merge_distance_m <= 100.0)) {
      throw_error("FloorMapSetParams: link_merge_distance_m = ", link_merge_distance_m, " m must be in (0, 100]");
    }
    if (!(pose_history_s > 0.0 && pose_history_s <= 86400.0)) {
      throw_error("FloorMapSetParams: pose_history_s = ", pose_history_s, " s must be in (0, 86400]");
    }
    if (!(max_history_poses >= 1 && max_history_poses <= 10000000)) {
      throw_error("FloorMapSetParams: max_history_poses = ", max_history_poses, " must be in [1, 10^7]");
    }
    if (!(max_pose_age_s >= 0.0 && max_pose_age_s <= 3600.0)) {
      throw_error("FloorMapSetParams: max_pose_age_s = ", max_pose_age_s, " s must be in [0, 3600]");
    }
  }
};

}  // namespace travkit::mapping
