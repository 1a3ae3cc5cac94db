#pragma once
// Test fixture for the AMCL tests: maps of the simulator's scenes and of the
// real Willow Garage map, routes through their free space, simulated scans
// and odometry with realistic, seeded errors.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/distance_transform.hpp"
#include "travkit/localization/particle_rng.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sim/ground_truth_grid.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/path.hpp"
#include "travkit/sim/scene_info.hpp"

namespace amcl_test {

using travkit::LaserScan;
using travkit::Pose2;
using travkit::mapping::CellState;
using travkit::mapping::OccupancyGrid;

constexpr double kPi = travkit::kPi<double>;
inline double deg_to_rad_d(double d) { return travkit::deg_to_rad(d); }

/// A 360 deg, 1 deg, 25 m LiDAR (the range of an RPLIDAR A3) at 0.25 m; the
/// tests add 2 cm range noise.
inline travkit::sensors::Lidar2dParams lidar() {
  travkit::sensors::Lidar2dParams p;  // 360 beams from -pi
  p.range_min_m = 0.1f;
  p.range_max_m = 25.0f;
  p.mount_height_m = 0.25f;
  return p;
}

/// The map a 2D LiDAR at 0.25 m would have of a scene: its ground truth
/// over the room and its walls, 5 cm cells.
inline OccupancyGrid scene_map(const travkit::sim::SceneWithInfo& s) {
  return travkit::sim::lidar_truth_map(s.scene, s.area, 0.25);
}

/// The Willow Garage map with every cell that is not free made occupied:
/// its walls are mostly the border of free and unknown space (only 544
/// cells are occupied), and a LiDAR stops at them all the same.
inline OccupancyGrid willow_map() {
  const OccupancyGrid raw =
      travkit::mapping::read_map(std::string(TRAVKIT_TEST_DATA_DIR) + "/willow-2010-02-18-0.10.yaml").grid;
  OccupancyGrid grid(raw.width(), raw.height(), raw.resolution(), raw.origin());
  for (int j = 0; j < raw.height(); ++j) {
    for (int i = 0; i < raw.width(); ++i) grid.set_probability(i, j, raw.state(i, j) == CellState::kFree ? 0.0f : 1.0f);
  }
  return grid;
}

/// Distance [m] from each cell to the nearest non-free cell, capped at 2 m.
class Clearance {
 public:
  explicit Clearance(const OccupancyGrid& grid) : grid_(grid) {
    dt_.compute(grid.width(), grid.height(), static_cast<int>(2.0 / grid.resolution()),
                [&grid](int i, int j) { return grid.state(i, j) != CellState::kFree; });
  }
  [[nodiscard]] double at(double x, double y) const {
    const auto c = grid_.world_to_cell(x, y);
    if (!c) return 0.0;
    return std::sqrt(double(dt_.squared(c->x(), c->y()))) * grid_.resolution();
  }
  /// Smallest clearance along the segment a-b, sampled every 5 cm.
  [[nodiscard]] double along(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.05));
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (double(k) / n);
      best = std::min(best, at(p.x(), p.y()));
    }
    return best;
  }

 private:
  const OccupancyGrid& grid_;
  travkit::localization::DistanceTransform dt_;
};

/// A random walk of straight legs (1.5-6 m, turns of at most 100 deg when
/// possible) through free space at least `clearance_m` from any obstacle,
/// from `start`, until it is `length_m` long. Deterministic for a seed.
inline std::vector<Eigen::Vector2d> random_route(const OccupancyGrid& grid, Eigen::Vector2d start, double length_m,
                                                 double clearance_m, std::uint32_t seed) {
  const Clearance clearance(grid);
  travkit::localization::ParticleRng rng(seed);
  std::vector<Eigen::Vector2d> route = {start};
  double heading = 2.0 * kPi * rng.uniform(), total = 0.0;
  while (total < length_m) {
    bool found = false;
    for (int attempt = 0; attempt < 400 && !found; ++attempt) {
      const double spread = attempt < 300 ? deg_to_rad_d(100.0) : kPi;
      const double h = heading + spread * (2.0 * rng.uniform() - 1.0);
      const double len = 1.5 + 4.5 * rng.uniform();
      const Eigen::Vector2d next = route.back() + len * Eigen::Vector2d(std::cos(h), std::sin(h));
      if (clearance.along(route.back(), next) < clearance_m) continue;
      route.push_back(next);
      heading = h;
      total += len;
      found = true;
    }
    if (!found) break;  // boxed in: the caller checks the length
  }
  return route;
}

/// A range [m] from `origin` along `angle` until the first non-free cell
/// of `grid` (exact cell entry), or +inf within max_range.
inline double cast_grid(const OccupancyGrid& grid, const Eigen::Vector2d& origin, double angle, double max_range) {
  const Eigen::Vector2d a = grid.world_to_grid(origin.x(), origin.y());
  const double yaw = angle - grid.origin().yaw;
  const Eigen::Vector2d d(std::cos(yaw), std::sin(yaw));
  int i = static_cast<int>(std::floor(a.x())), j = static_cast<int>(std::floor(a.y()));
  const int si = d.x() > 0 ? 1 : -1, sj = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0.0 ? std::abs(1.0 / d.x()) : inf, dty = d.y() != 0.0 ? std::abs(1.0 / d.y()) : inf;
  double tx = d.x() != 0.0 ? ((si > 0 ? i + 1 - a.x() : a.x() - i) * dtx) : inf;
  double ty = d.y() != 0.0 ? ((sj > 0 ? j + 1 - a.y() : a.y() - j) * dty) : inf;
  const double max_cells = max_range / grid.resolution();
  double t = 0.0;
  while (t <= max_cells) {
    if (!grid.contains(i, j)) return inf;
    if (grid.state(i, j) != CellState::kFree) return t * grid.resolution();
    if (tx < ty) {
      t = tx;
      tx += dtx;
      i += si;
    } else {
      t = ty;
      ty += dty;
      j += sj;
    }
  }
  return inf;
}

/// Where the scans come from: the scene (exact ray casting) or the grid.
struct World {
  std::function<void(const Pose2&, travkit::sim::NoiseSource&, LaserScan&)> scan;
};

inline World scene_world(const travkit::sim::Scene& scene) {
  return {[&scene](const Pose2& pose, travkit::sim::NoiseSource& noise, LaserScan& out) {
    travkit::sim::simulate_scan(scene, pose, lidar(), &noise, out);
  }};
}

inline World grid_world(const OccupancyGrid& grid) {
  return {[&grid](const Pose2& pose, travkit::sim::NoiseSource& noise, LaserScan& out) {
    const travkit::sensors::Lidar2dParams p = lidar();
    out = travkit::sensors::make_empty_scan(p);
    for (std::size_t k = 0; k < out.ranges.size(); ++k) {
      const double r = cast_grid(grid, {pose.x, pose.y}, pose.yaw + double(out.angle(k)), double(p.range_max_m));
      const double measured = noise.perturb(r);
      if (measured < double(p.range_max_m)) out.ranges[k] = static_cast<float>(measured);
    }
  }};
}

/// Odometry of a robot with a 1% scale error, 0.5 deg/m of yaw drift and
/// random errors of 2% of each step's translation, 1 deg/m and 2% of its
/// rotation: odometry_k+1 = odometry_k * perturbed(true increment).
class OdometrySim {
 public:
  explicit OdometrySim(std::uint64_t seed) : rng_(seed) {}
  Pose2 step(const Pose2& truth_before, const Pose2& truth_after) {
    const Pose2 inc = truth_before.inverse() * truth_after;
    const double t = std::hypot(inc.x, inc.y);
    const double scale = 1.01 + 0.02 * normal();
    const double dyaw = inc.yaw * (1.0 + 0.02 * normal()) + t * (deg_to_rad_d(0.5) + deg_to_rad_d(1.0) * normal());
    odometry_ = odometry_ * Pose2{inc.x * scale, inc.y * scale, dyaw};
    return odometry_;
  }
  [[nodiscard]] const Pose2& pose() const noexcept { return odometry_; }

 private:
  double normal() { return rng_.normal(); }
  travkit::localization::ParticleRng rng_;
  Pose2 odometry_{10.0, -5.0, 1.0};  // the odometry frame is not the map frame
};

}  // namespace amcl_test
