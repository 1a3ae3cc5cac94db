#pragma once
// travkit <-> OctoMap. Link travkit::octomap to use it.
#include <cmath>

#include <octomap/Pointcloud.h>

#include "travkit/core/cloud_traits.hpp"

namespace travkit::adapters {

/// Copies the finite points of any travkit cloud into an octomap::Pointcloud,
/// the input of octomap::OcTree::insertPointCloud. NaN and inf points are
/// dropped: OctoMap would otherwise trace rays to them.
template <class Cloud>
octomap::Pointcloud to_octomap_pointcloud(const Cloud& cloud) {
  octomap::Pointcloud out;
  out.reserve(cloud_size(cloud));
  for_each_point(cloud, [&](std::size_t, float x, float y, float z) {
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) out.push_back(x, y, z);
  });
  return out;
}

}  // namespace travkit::adapters
