// The PCD reader on real recordings: a Velodyne VLP-16 sweep (binary, fields
// at unaligned offsets), a Kinect frame (binary_compressed, organized, NaNs)
// and a Kinect v2 staircase (binary, organized).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

#include "travkit/io/pcd.hpp"

using travkit::io::PcdCloud;
using travkit::io::read_pcd_file;

namespace {
const std::string kDataDir = TRAVKIT_TEST_DATA_DIR;
}  // namespace

TEST_CASE("PCD: VLP-16 sweep with 32-byte points at unaligned offsets", "[io][pcd][data]") {
  const PcdCloud cloud = read_pcd_file(kDataDir + "/vlp16_indoor_room.pcd");
  REQUIRE(cloud.data_encoding == "binary");
  REQUIRE(cloud.layout.width == 14831);
  REQUIRE(cloud.layout.height == 1);
  REQUIRE(cloud.layout.point_step == 32);
  REQUIRE(cloud.layout.row_step == 32 * 14831);
  REQUIRE(cloud.data.size() == 32u * 14831u);
  REQUIRE_FALSE(cloud.layout.is_bigendian);

  const char* names[] = {"x",       "y",       "z",         "intensity", "return_type",
                         "channel", "azimuth", "elevation", "distance",  "time_stamp"};
  const std::uint32_t offsets[] = {0, 4, 8, 12, 13, 14, 16, 20, 24, 28};
  const std::uint8_t types[] = {7, 7, 7, 2, 2, 4, 7, 7, 7, 6};
  REQUIRE(cloud.layout.fields.size() == 10);
  for (std::size_t i = 0; i < 10; ++i) {
    CAPTURE(i);
    REQUIRE(cloud.layout.fields[i].name == names[i]);
    REQUIRE(cloud.layout.fields[i].offset == offsets[i]);
    REQUIRE(cloud.layout.fields[i].datatype == types[i]);
    REQUIRE(cloud.layout.fields[i].count == 1);
  }

  const travkit::PointCloud2View view = cloud.view();
  REQUIRE(view.size() == 14831);
  REQUIRE(view.position(0).allFinite());
  REQUIRE(view.position(7000).allFinite());
  REQUIRE(view.position(14830).allFinite());

  const travkit::FieldAccessor channel = view.field("channel");
  const travkit::FieldAccessor distance = view.field("distance");
  std::size_t per_ring[16] = {};
  std::size_t bad_ring = 0, distance_agrees = 0;
  for (std::size_t i = 0; i < view.size(); ++i) {
    const std::uint8_t* point = view.point_bytes(0, i);
    const float ring = channel.read(point);
    if (ring >= 0.0f && ring <= 15.0f) {
      ++per_ring[static_cast<std::size_t>(ring)];
    } else {
      ++bad_ring;
    }
    if (std::abs(view.position(i).norm() - distance.read(point)) < 0.01f) ++distance_agrees;
  }
  REQUIRE(bad_ring == 0);
  REQUIRE(per_ring[0] == 0);  // ring 0 (-15 deg) saw nothing in this sweep
  for (std::size_t ring = 1; ring < 16; ++ring) REQUIRE(per_ring[ring] > 0);
  REQUIRE(distance_agrees > view.size() * 99 / 100);
  REQUIRE(cloud.viewpoint_pose().isApprox(Eigen::Isometry3f::Identity()));
}

TEST_CASE("PCD: Kinect frame, binary_compressed, organized with NaNs", "[io][pcd][data]") {
  const PcdCloud cloud = read_pcd_file(kDataDir + "/kinect_grabber_frame.pcd");
  REQUIRE(cloud.data_encoding == "binary_compressed");
  const travkit::PointCloud2View view = cloud.view();
  REQUIRE(view.width() == 640);
  REQUIRE(view.height() == 480);
  REQUIRE(view.is_organized());
  REQUIRE(cloud.layout.point_step == 16);
  REQUIRE(cloud.layout.fields.size() == 4);
  REQUIRE(cloud.layout.fields[3].name == "rgba");
  REQUIRE(cloud.layout.fields[3].offset == 12);
  REQUIRE(cloud.layout.fields[3].datatype == 6);

  std::size_t valid = 0, invalid = 0, in_range = 0;
  view.for_each([&](std::size_t, float x, float y, float z) {
    if (!std::isfinite(z)) {
      ++invalid;
      return;
    }
    ++valid;
    const float range = std::sqrt(x * x + y * y + z * z);
    if (range > 0.7f && range < 2.0f && z > 0.6f && z < 1.9f) ++in_range;
  });
  REQUIRE(valid + invalid == 640u * 480u);
  REQUIRE(valid > 250000);
  REQUIRE(invalid > 10000);  // no-return pixels stay in place as NaN
  REQUIRE(in_range == valid);
  // VIEWPOINT 0 0 0 0 1 0 0: the grabber stored the optical frame turned half a turn about x.
  REQUIRE(cloud.viewpoint_pose().linear().isApprox(Eigen::Vector3f(1, -1, -1).asDiagonal().toDenseMatrix()));
}

TEST_CASE("PCD: Kinect v2 staircase, binary, 512 x 424", "[io][pcd][data]") {
  const PcdCloud cloud = read_pcd_file(kDataDir + "/kinect2_stairs_frontal.pcd");
  REQUIRE(cloud.data_encoding == "binary");
  const travkit::PointCloud2View view = cloud.view();
  REQUIRE(view.width() == 512);
  REQUIRE(view.height() == 424);
  REQUIRE(view.has_field("rgba"));
  std::size_t not_finite = 0, no_return = 0, in_sensor_range = 0, near_stairs = 0;
  for (std::size_t i = 0; i < view.size(); ++i) {
    const float range = view.position(i).norm();
    if (!std::isfinite(range)) ++not_finite;
    if (range == 0.0f) ++no_return;
    if (range > 0.3f && range <= 4.5f) ++in_sensor_range;
    if (range > 0.5f && range < 2.0f) ++near_stairs;
  }
  REQUIRE(not_finite == 0);  // this writer marks no return with zeros, not NaN
  REQUIRE(no_return < view.size() / 100);
  REQUIRE(in_sensor_range > view.size() * 95 / 100);
  REQUIRE(near_stairs > view.size() / 2);
}

TEST_CASE("PCD: read_pcd from a stream and a missing file", "[io][pcd]") {
  std::istringstream in(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  const PcdCloud cloud = travkit::io::read_pcd(in);
  REQUIRE(cloud.view().position(0).isApprox(Eigen::Vector3f(1, 2, 3)));
  REQUIRE_THROWS_WITH(read_pcd_file(kDataDir + "/no_such.pcd"),
                      Catch::Contains("cannot open") && Catch::Contains("no_such.pcd"));
}
