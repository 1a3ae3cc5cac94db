// Uses the optional components: a pcl::PointCloud through travkit's cloud
// traits, and a travkit cloud turned into an octomap::Pointcloud.
#include <cstdio>

#include <travkit/adapters/octomap.hpp>
#include <travkit/adapters/pcl.hpp>

#include <pcl/point_types.h>

int main() {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back(pcl::PointXYZ(1.0f, 2.0f, 3.0f));
  cloud.push_back(pcl::PointXYZ(-1.0f, 0.0f, 0.5f));
  const octomap::Pointcloud converted = travkit::adapters::to_octomap_pointcloud(cloud);
  if (travkit::cloud_size(cloud) != 2 || converted.size() != 2 || converted[1].z() != 0.5f) {
    std::fprintf(stderr, "consumer_adapters: unexpected result\n");
    return 1;
  }
  std::printf("consumer_adapters: travkit::pcl and travkit::octomap work\n");
  return 0;
}
