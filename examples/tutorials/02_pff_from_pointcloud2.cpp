// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 2: PFF on a ROS sensor_msgs/PointCloud2 without ROS. Copy the
// message's metadata into a PointCloud2Layout; PointCloud2View checks every
// offset against the buffer once, then reads the points where they are.
// Here the "message" is built from a PCD's points as a LiDAR driver fills
// one; in a ROS node, give layout_of() the message your callback receives.
//
//   tutorial_02_pff_from_pointcloud2 tests/data/vlp16_indoor_room.pcd
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "travkit/io/pcd.hpp"
#include "travkit/pff/filter.hpp"

namespace {

// The fields of sensor_msgs/PointField and sensor_msgs/PointCloud2.
struct PointFieldMsg {
  std::string name;
  std::uint32_t offset;
  std::uint8_t datatype;  // 1 INT8, 2 UINT8, ... 7 FLOAT32, 8 FLOAT64
  std::uint32_t count;
};
struct PointCloud2Msg {
  std::uint32_t height = 1, width = 0, point_step = 0, row_step = 0;
  std::vector<PointFieldMsg> fields;
  bool is_bigendian = false, is_dense = false;
  std::vector<std::uint8_t> data;
};

// The part to copy into a ROS node: the message's metadata, field by field.
travkit::PointCloud2Layout layout_of(const PointCloud2Msg& msg) {
  travkit::PointCloud2Layout layout;
  layout.height = msg.height;
  layout.width = msg.width;
  for (const PointFieldMsg& f : msg.fields) layout.fields.push_back({f.name, f.offset, f.datatype, f.count});
  layout.is_bigendian = msg.is_bigendian;
  layout.point_step = msg.point_step;
  layout.row_step = msg.row_step;
  layout.is_dense = msg.is_dense;
  return layout;
}

// A driver's message: x y z intensity as FLOAT32, 16-byte points, in the
// host's byte order: little-endian on x86 and ARM.
PointCloud2Msg driver_message(const travkit::PointCloud2View& points) {
  PointCloud2Msg msg;
  msg.width = static_cast<std::uint32_t>(points.size());
  msg.point_step = 16;
  msg.row_step = msg.point_step * msg.width;
  msg.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1}};
  msg.data.resize(msg.row_step);
  const travkit::FieldAccessor intensity = points.field("intensity");  // UINT8 in the file
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f p = points.position(i);
    const float xyzi[4] = {p.x(), p.y(), p.z(), intensity.read(points.point_bytes(0, i))};
    std::memcpy(&msg.data[i * msg.point_step], xyzi, sizeof xyzi);
  }
  return msg;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s cloud.pcd\n", argv[0]);
    return 2;
  }
  try {
    const travkit::io::PcdCloud pcd = travkit::io::read_pcd_file(argv[1]);
    const PointCloud2Msg msg = driver_message(pcd.view());
    const travkit::PointCloud2Layout layout = layout_of(msg);  // must outlive the view, which points into it
    const travkit::PointCloud2View cloud(layout, msg.data.data(), msg.data.size());

    travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(0.046f);  // as in tutorial 1
    params.robot_height_m = 0.40f;
    params.intensity_field = "intensity";  // each beam gets the intensity of its nearest point
    travkit::pff::Filter pff(params);
    const travkit::LaserScan scan = pff.process(cloud, /*stamp [s]=*/0.0);  // a copy: the filter runs again below

    std::size_t hits = 0;
    for (const float r : scan.ranges) hits += scan.is_hit(r) ? 1 : 0;
    std::printf("message: %u points of %u bytes, %zu fields; scan: %zu beams, %zu hits, %zu intensities\n",
                msg.width, msg.point_step, msg.fields.size(), scan.size(), hits, scan.intensities.size());

    // The same points read straight from the file must give the same ranges.
    if (pff.process(pcd.view(), 0.0).ranges != scan.ranges || hits < scan.size() / 2 ||
        scan.intensities.size() != scan.size()) {
      std::fprintf(stderr, "the message's scan differs from the file's, or is implausible\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
