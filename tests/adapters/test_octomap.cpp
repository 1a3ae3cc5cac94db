#include "travkit/adapters/octomap.hpp"

#include <limits>
#include <vector>

#include <octomap/OcTree.h>

#include <catch2/catch.hpp>

TEST_CASE("a travkit cloud converts to an octomap::Pointcloud without non-finite points", "[adapters][octomap]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> cloud = {{2.0f, 0.0f, 0.5f}, {nan, 1.0f, 1.0f}, {0.0f, 3.0f, 0.2f}};
  const octomap::Pointcloud converted = travkit::adapters::to_octomap_pointcloud(cloud);
  REQUIRE(converted.size() == 2);
  CHECK(converted[1].y() == 3.0f);

  octomap::OcTree tree(0.05);
  tree.insertPointCloud(converted, octomap::point3d(0, 0, 0.5f));
  const octomap::OcTreeNode* hit = tree.search(2.0, 0.0, 0.5);
  REQUIRE(hit != nullptr);
  CHECK(tree.isNodeOccupied(hit));
  const octomap::OcTreeNode* passed = tree.search(1.0, 0.0, 0.5);
  REQUIRE(passed != nullptr);
  CHECK_FALSE(tree.isNodeOccupied(passed));
}
