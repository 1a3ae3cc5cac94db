#pragma once
// Reading PCD files (point cloud library format) into a PointCloud2-layout
// byte buffer: a PCD body is a strided array of packed points, so the result
// is viewed with PointCloud2View like any sensor_msgs/PointCloud2.
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/pcd_data.hpp"
#include "travkit/io/pcd_header.hpp"

namespace travkit::io {

/// A PCD cloud as a PointCloud2 layout and its little-endian bytes.
struct PcdCloud {
  PointCloud2Layout layout;        ///< packed fields, row_step = width * point_step
  std::vector<std::uint8_t> data;  ///< layout.row_step * layout.height bytes
  std::array<float, 7> viewpoint{0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f};  ///< tx ty tz [m], qw qx qy qz
  std::string data_encoding;  ///< as the file stored it: ascii, binary or binary_compressed

  /// x, y, z and every other field. The view points into this cloud, so it
  /// is not available on a temporary.
  /// \throw travkit::Error when x, y, z are missing or not F4 / F8.
  [[nodiscard]] PointCloud2View view() const& { return PointCloud2View(layout, data.data(), data.size()); }
  PointCloud2View view() const&& = delete;

  /// The acquisition viewpoint as a pose (sensor in the cloud's frame).
  [[nodiscard]] Eigen::Isometry3f viewpoint_pose() const noexcept {
    Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
    pose.linear() = Eigen::Quaternionf(viewpoint[3], viewpoint[4], viewpoint[5], viewpoint[6])
                        .normalized()
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3f(viewpoint[0], viewpoint[1], viewpoint[2]);
    return pose;
  }
};

/// The PointCloud2 layout of a checked header: fields at their packed
/// offsets (padding fields "_" take space but get no entry), little-endian.
[[nodiscard]] inline PointCloud2Layout pcd_layout(const PcdHeader& header) {
  PointCloud2Layout layout;
  layout.width = header.width;
  layout.height = header.height;
  layout.point_step = header.point_step;
  layout.row_step = header.width * header.point_step;  // the header bounds it by kMaxPcdDataBytes
  layout.is_bigendian = false;
  layout.is_dense = false;  // PCD does not say; consumers check every point anyway
  std::uint32_t offset = 0;
  for (const PcdField& f : header.fields) {
    if (f.name != "_") {
      layout.fields.push_back(PointField{f.name, offset, pcd_datatype(f.type, f.size), f.count});
    }
    offset += f.size * f.count;
  }
  return layout;
}

/// Parses a whole PCD file held in memory; the core of every reader.
/// \throw travkit::Error naming the first inconsistency: a missing or
///        repeated header key, FIELDS / SIZE / TYPE / COUNT of different
///        lengths, an unsupported TYPE and SIZE, WIDTH * HEIGHT != POINTS,
///        sizes over kMaxPcdDataBytes, unknown DATA, truncated or malformed
///        data, or LZF data that does not expand to the declared size.
[[nodiscard]] inline PcdCloud parse_pcd(const std::uint8_t* bytes, std::size_t size) {
  const PcdHeader header = parse_pcd_header(bytes, size);
  const std::uint8_t* body = bytes + header.data_offset;
  const std::size_t body_size = size - header.data_offset;
  PcdCloud cloud;
  cloud.layout = pcd_layout(header);
  cloud.viewpoint = header.viewpoint;
  cloud.data_encoding = header.data_encoding;
  if (header.data_encoding == "ascii") {
    cloud.data = detail::decode_pcd_ascii(header, body, body_size);
  } else if (header.data_encoding == "binary") {
    cloud.data = detail::decode_pcd_binary(header, body, body_size);
  } else {
    cloud.data = detail::decode_pcd_compressed(header, body, body_size);
  }
  return cloud;
}

/// Reads a PCD from the rest of `in` (open it in binary mode).
/// \throw travkit::Error as parse_pcd, or when the stream cannot be read.
[[nodiscard]] inline PcdCloud read_pcd(std::istream& in) {
  const std::vector<std::uint8_t> bytes = detail::read_stream(in, "PCD");
  return parse_pcd(bytes.data(), bytes.size());
}

/// \throw travkit::Error as parse_pcd, or naming the path it cannot open.
[[nodiscard]] inline PcdCloud read_pcd_file(const std::string& path) {
  const std::vector<std::uint8_t> bytes = detail::read_file(path, "PCD");
  return parse_pcd(bytes.data(), bytes.size());
}

}  // namespace travkit::io
