#pragma once
// travkit <-> PCL. The only travkit header besides octomap.hpp that includes
// PCL; link travkit::pcl to use it.
#include <cstddef>

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/pointcloud2_view.hpp"

namespace travkit {

/// pcl::PointCloud<P> is a contiguous cloud: blocks loop over its points
/// directly. Every PCL point type has x, y, z members, so point_traits needs
/// no registration.
template <class P>
struct cloud_traits<pcl::PointCloud<P>, std::enable_if_t<is_point_v<P>>> {
  using point_type = P;
  static std::size_t size(const pcl::PointCloud<P>& c) noexcept { return c.size(); }
  static const P* points(const pcl::PointCloud<P>& c) noexcept { return c.points.data(); }
  static Eigen::Vector3f position(const pcl::PointCloud<P>& c, std::size_t i) noexcept {
    return point_position(c[i]);
  }
};

namespace adapters {

/// The layout of a pcl::PCLPointCloud2 (PCL's untyped cloud, whose field
/// codes are ROS's), so that a PointCloud2View can read it:
///     const auto layout = travkit::adapters::layout_of(blob);
///     travkit::PointCloud2View view(layout, blob.data.data(), blob.data.size());
inline PointCloud2Layout layout_of(const pcl::PCLPointCloud2& cloud) {
  PointCloud2Layout layout;
  layout.height = cloud.height;
  layout.width = cloud.width;
  layout.is_bigendian = cloud.is_bigendian != 0;
  layout.point_step = cloud.point_step;
  layout.row_step = cloud.row_step;
  layout.is_dense = cloud.is_dense != 0;
  layout.fields.reserve(cloud.fields.size());
  for (const pcl::PCLPointField& f : cloud.fields) {
    layout.fields.push_back({f.name, f.offset, f.datatype, f.count});
  }
  return layout;
}

}  // namespace adapters
}  // namespace travkit
