// PCL headers are heavy, so every PCL test lives in this one translation unit.
#include "travkit/adapters/pcl.hpp"

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <type_traits>

#include <catch2/catch.hpp>

#include "travkit/io/pcd.hpp"

namespace {
template <class P>
pcl::PointCloud<P> ramp_cloud(std::size_t n) {
  pcl::PointCloud<P> cloud;
  for (std::size_t i = 0; i < n; ++i) {
    P p;
    p.x = static_cast<float>(i);
    p.y = -0.5f * static_cast<float>(i);
    p.z = 0.25f;
    cloud.push_back(p);
  }
  return cloud;
}
}  // namespace

TEMPLATE_TEST_CASE("pcl::PointCloud<P> is a travkit cloud for PCL point types", "[adapters][pcl]", pcl::PointXYZ,
                   pcl::PointXYZI, pcl::PointXYZRGB, pcl::PointXYZINormal, pcl::PointNormal) {
  STATIC_REQUIRE(travkit::is_point_v<TestType>);
  const auto cloud = ramp_cloud<TestType>(7);
  REQUIRE(travkit::cloud_size(cloud) == 7);
  CHECK(travkit::cloud_position(cloud, 6) == Eigen::Vector3f(6.0f, -3.0f, 0.25f));
  float sum_x = 0.0f;
  travkit::for_each_point(cloud, [&](std::size_t, float x, float, float) { sum_x += x; });
  CHECK(sum_x == 21.0f);
}

TEST_CASE("a PCLPointCloud2 blob reads through PointCloud2View", "[adapters][pcl]") {
  STATIC_REQUIRE_FALSE(std::is_constructible_v<travkit::PointCloud2View, travkit::PointCloud2Layout&&,
                                               const std::uint8_t*, std::size_t>);
  const auto cloud = ramp_cloud<pcl::PointXYZI>(5);
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(cloud, blob);
  const travkit::PointCloud2Layout layout = travkit::adapters::layout_of(blob);
  const travkit::PointCloud2View view(layout, blob.data.data(), blob.data.size());
  REQUIRE(view.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(view.position(i) == travkit::point_position(cloud[i]));
  CHECK(view.has_field("intensity"));
}

TEST_CASE("travkit's PCD reader agrees with PCL's on the real recordings", "[adapters][pcl][data]") {
  for (const char* name : {"vlp16_indoor_room.pcd", "kinect_grabber_frame.pcd", "kinect2_stairs_frontal.pcd"}) {
    INFO(name);
    const std::string path = std::string(TRAVKIT_TEST_DATA_DIR) + "/" + name;
    pcl::PCLPointCloud2 blob;
    REQUIRE(pcl::io::loadPCDFile(path, blob) == 0);
    const travkit::io::PcdCloud ours = travkit::io::read_pcd_file(path);
    const travkit::PointCloud2Layout theirs_layout = travkit::adapters::layout_of(blob);  // the view points into it
    const travkit::PointCloud2View theirs_view(theirs_layout, blob.data.data(), blob.data.size());
    const travkit::PointCloud2View ours_view = ours.view();
    REQUIRE(ours_view.size() == theirs_view.size());
    REQUIRE(ours_view.width() == theirs_view.width());
    REQUIRE(ours_view.height() == theirs_view.height());
    std::size_t compared = 0;
    for (std::size_t i = 0; i < ours_view.size(); ++i) {
      const Eigen::Vector3f a = ours_view.position(i);
      const Eigen::Vector3f b = theirs_view.position(i);
      if (!a.allFinite() || !b.allFinite()) {
        REQUIRE(a.allFinite() == b.allFinite());
        continue;
      }
      REQUIRE(a == b);
      ++compared;
    }
    CHECK(compared > 10000);
  }
}
