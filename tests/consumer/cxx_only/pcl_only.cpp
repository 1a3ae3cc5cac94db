// travkit::pcl from a C++-only project: a pcl::PointCloud read through
// travkit's cloud traits.
#include <cstdio>

#include <travkit/adapters/pcl.hpp>

#include <pcl/point_types.h>

int main() {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back(pcl::PointXYZ(1.0f, 2.0f, 3.0f));
  float sum_z = 0.0f;
  travkit::for_each_point(cloud, [&](std::size_t, float, float, float z) { sum_z += z; });
  if (travkit::cloud_size(cloud) != 1 || sum_z != 3.0f) {
    std::fprintf(stderr, "consumer_cxx_only: unexpected result\n");
    return 1;
  }
  std::printf("consumer_cxx_only: travkit::pcl works in a C++-only project\n");
  return 0;
}
