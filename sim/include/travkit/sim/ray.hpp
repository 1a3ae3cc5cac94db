#pragma once
#include <cstdint>
#include <limits>

#include <Eigen/Core>

namespace travkit::sim {

/// A ray in the scene (world) frame. The simulator works in double so that
/// ground-truth tests can demand closed-form answers to 1e-9 m.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();     ///< [m]
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX(); ///< unit length
};

/// What a ray hit first.
struct RayHit {
  double distance = std::numeric_limits<double>::infinity();  ///< [m] along the ray
  Eigen::Vector3d point = Eigen::Vector3d::Zero();            ///< [m] world frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();          ///< unit, facing the ray
  std::uint32_t object_id = 0;  ///< the scene object hit, as returned by Scene::add_*
};

}  // namespace travkit::sim
