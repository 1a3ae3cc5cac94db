#pragma once
// Multi-layer mapping (paper 003, Sec. 4.3): a LiDAR layer and a 3D-sensor
// (depth) layer of identical geometry, both updated with the pose the LiDAR
// SLAM estimated, merged cell by cell into a navigation layer.
#include <utility>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"

namespace travkit::mapping {

/// True when a and b have the same size, resolution and origin (exactly:
/// layers are meant to be built from one description, not matched loosely).
[[nodiscard]] inline bool same_geometry(const OccupancyGrid& a, const OccupancyGrid& b) noexcept {
  return a.width() == b.width() && a.height() == b.height() && a.resolution() == b.resolution() &&
         a.origin().x == b.origin().x && a.origin().y == b.origin().y && a.origin().yaw == b.origin().yaw;
}

/// Two occupancy layers sharing one geometry. Why two and not one fused
/// grid: in a single grid a cell the LiDAR has cleared many times would
/// need many 3D-sensor hits to turn occupied, so obstacles below or above
/// the LiDAR plane (table tops, boxes, stairs) get lost as noise. Keeping
/// the layers apart and merging with "occupied wins" keeps them.
///
/// The layers are exposed read-only so their geometry cannot be changed
/// behind the map's back; they are updated through insert_lidar/insert_depth.
class MultiLayerMap {
 public:
  /// Both layers empty (all unknown), same geometry and params.
  /// \throw travkit::Error as OccupancyGrid's constructor does.
  MultiLayerMap(int width, int height, double resolution_m, const Pose2& origin = {},
                const LogOddsParams& params = {})
      : lidar_(width, height, resolution_m, origin, params), depth_(width, height, resolution_m, origin, params) {}

  /// Adopts existing layers (e.g. maps read from files). Params may differ.
  /// \throw travkit::Error unless the two layers have the same geometry.
  MultiLayerMap(OccupancyGrid lidar_layer, OccupancyGrid depth_layer)
      : lidar_(std::move(lidar_layer)), depth_(std::move(depth_layer)) {
    if (!same_geometry(lidar_, depth_)) {
      travkit::detail::throw_error("MultiLayerMap: lidar layer ", lidar_.width(), " x ", lidar_.height(), " at ",
                                   lidar_.resolution(), " m and depth layer ", depth_.width(), " x ",
                                   depth_.height(), " at ", depth_.resolution(),
                                   " m must have the same size, resolution and origin");
    }
  }

  [[nodiscard]] const OccupancyGrid& lidar_layer() const noexcept { return lidar_; }
  /// The 3D-sensor layer (depth camera or 3D LiDAR flattened to a scan, e.g. by PFF).
  [[nodiscard]] const OccupancyGrid& depth_layer() const noexcept { return depth_; }

  /// A 2D LiDAR scan taken at T_map_sensor (the pose SLAM estimated from it).
  InsertionStats insert_lidar(const LaserScan& scan, const Pose2& T_map_sensor, const InsertionParams& params = {}) {
    return insert_scan(lidar_, scan, T_map_sensor, params);
  }
  /// The 3D sensor's virtual scan, registered with the SAME pose the LiDAR
  /// layer used (T_map_sensor of the 3D sensor, i.e. the LiDAR-estimated
  /// robot pose times the sensor's mounting), so both layers stay consistent.
  InsertionStats insert_depth(const LaserScan& scan, const Pose2& T_map_sensor, const InsertionParams& params = {}) {
    return insert_scan(depth_, scan, T_map_sensor, params);
  }

  /// Merged state of cell (i, j), precondition lidar_layer().contains(i, j):
  /// kOccupied if either layer is occupied; else kFree if at least one layer
  /// is free; else kUnknown (both unknown).
  [[nodiscard]] CellState navigation_state(int i, int j) const noexcept {
    const CellState a = lidar_.state(i, j), b = depth_.state(i, j);
    if (a == CellState::kOccupied || b == CellState::kOccupied) return CellState::kOccupied;
    if (a == CellState::kFree || b == CellState::kFree) return CellState::kFree;
    return CellState::kUnknown;
  }

  /// A new grid (lidar layer's params) holding navigation_state: occupied
  /// cells at clamp_max, free at clamp_min, unknown cells left unobserved.
  [[nodiscard]] OccupancyGrid navigation_layer() const {
    OccupancyGrid out(lidar_.width(), lidar_.height(), lidar_.resolution(), lidar_.origin(), lidar_.params());
    write_navigation_layer(out);
    return out;
  }

  /// Writes navigation_state into a caller's grid without allocating.
  /// Occupied cells get out's clamp_max, free cells its clamp_min. An
  /// unknown cell that out has never observed stays unobserved; one it has
  /// observed is set halfway between out's thresholds (the grid cannot
  /// forget an observation), so state() is kUnknown either way.
  /// \throw travkit::Error unless out has this map's geometry.
  void write_navigation_layer(OccupancyGrid& out) const {
    if (!same_geometry(out, lidar_)) {
      travkit::detail::throw_error("MultiLayerMap::write_navigation_layer: out grid ", out.width(), " x ",
                                   out.height(), " at ", out.resolution(),
                                   " m must have the layers' size, resolution and origin");
    }
    const LogOddsParams& p = out.params();
    const float unknown_p = 0.5f * (p.free_threshold + p.occupied_threshold);
    for (int j = 0; j < out.height(); ++j) {
      for (int i = 0; i < out.width(); ++i) {
        switch (navigation_state(i, j)) {
          case CellState::kOccupied: out.set_probability(i, j, p.clamp_max); break;
          case CellState::kFree: out.set_probability(i, j, p.clamp_min); break;
          case CellState::kUnknown:
            if (out.observed(i, j)) out.set_probability(i, j, unknown_p);
            break;
        }
      }
    }
  }

 private:
  OccupancyGrid lidar_;
  OccupancyGrid depth_;
};

}  // namespace travkit::mapping
