#pragma once
// Reading PLY point clouds (ascii, binary_little_endian, binary_big_endian)
// into a PointCloud2-layout byte buffer, as the PCD reader does: the
// vertex element becomes packed points with one field per property, so
// PointCloud2View reads x, y, z and every extra property.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/io/ply_header.hpp"

namespace travkit::io {

/// Caps the vertex data a PLY may declare (vertices * bytes per vertex), so
/// a corrupt header cannot make the reader allocate gigabytes.
inline constexpr std::uint64_t kMaxPlyDataBytes = std::uint64_t(1) << 30;

/// The vertices of a PLY file as a PointCloud2 layout and its bytes.
struct PlyCloud {
  PointCloud2Layout layout;        ///< one row; a field per vertex property, in file order, packed
  std::vector<std::uint8_t> data;  ///< layout.row_step bytes, in the byte order layout.is_bigendian says
  PlyFormat format = PlyFormat::kAscii;  ///< as the file stored it

  [[nodiscard]] std::size_t size() const noexcept { return layout.width; }
  /// x, y, z and every other property. Points into this cloud, so not on a temporary.
  /// \throw travkit::Error when x, y, z are missing or not float / double.
  [[nodiscard]] PointCloud2View view() const& { return PointCloud2View(layout, data.data(), data.size()); }
  PointCloud2View view() const&& = delete;
};

namespace detail {

inline std::uint64_t ply_element_bytes(const PlyElement& element) {
  std::uint64_t bytes = 0;
  for (const PlyProperty& p : element.properties) bytes += point_field_type_size(std::uint8_t(p.type));
  return bytes;
}

template <class T>
bool store_ply_word(std::string_view word, std::uint8_t* dst) {
  const auto value = parse_number<T>(word);
  if (value) store_le(*value, dst);
  return value.has_value();
}

/// Parses one ascii value as `type` into `dst`, little-endian.
inline bool store_ply_word(PointFieldType type, std::string_view word, std::uint8_t* dst) {
  switch (type) {
    case PointFieldType::kInt8: return store_ply_word<std::int8_t>(word, dst);
    case PointFieldType::kUInt8: return store_ply_word<std::uint8_t>(word, dst);
    case PointFieldType::kInt16: return store_ply_word<std::int16_t>(word, dst);
    case PointFieldType::kUInt16: return store_ply_word<std::uint16_t>(word, dst);
    case PointFieldType::kInt32: return store_ply_word<std::int32_t>(word, dst);
    case PointFieldType::kUInt32: return store_ply_word<std::uint32_t>(word, dst);
    case PointFieldType::kFloat32: return store_ply_word<float>(word, dst);
    case PointFieldType::kFloat64: return store_ply_word<double>(word, dst);
  }
  return false;
}

/// Cursor over the non-blank lines of ascii data, counting file lines.
class PlyLines {
 public:
  PlyLines(const std::uint8_t* bytes, std::size_t size, std::size_t first_line) noexcept
      : text_(reinterpret_cast<const char*>(bytes), size), line_(first_line - 1) {}

  /// The words of the next non-blank line; empty at the end of the data.
  std::vector<std::string_view> next() {
    while (pos_ < text_.size()) {
      const std::size_t newline = text_.find('\n', pos_);
      const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
      std::vector<std::string_view> words = split_words(text_.substr(pos_, end - pos_));
      pos_ = end == text_.size() ? end : end + 1;
      ++line_;
      if (!words.empty()) return words;
    }
    return {};
  }
  [[nodiscard]] std::size_t line() const noexcept { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

/// One vertex per line, each line exactly one value per property, so a
/// header that declares the wrong properties is caught, not misread.
inline void decode_ply_ascii(const PlyHeader& header, const std::uint8_t* body, std::size_t size,
                             std::uint32_t point_step, std::vector<std::uint8_t>& data) {
  using travkit::detail::throw_error;
  PlyLines lines(body, size, header.data_line);
  for (std::size_t e = 0; e < header.vertex; ++e) {
    const PlyElement& element = header.elements[e];
    if (element.properties.empty()) continue;  // nothing stored, not even a line
    for (std::uint64_t i = 0; i < element.count; ++i) {
      if (lines.next().empty()) {
        throw_error("PLY ascii data truncated: element '", element.name, "' declares ", element.count,
                    " lines, found ", i);
      }
    }
  }
  const PlyElement& vertex = header.elements[header.vertex];
  std::uint8_t* out = data.data();
  for (std::uint64_t i = 0; i < vertex.count; ++i, out += point_step) {
    const std::vector<std::string_view> words = lines.next();
    if (words.empty()) {
      throw_error("PLY ascii data truncated: element vertex declares ", vertex.count, " vertices, found ", i);
    }
    if (words.size() != vertex.properties.size()) {
      throw_error("PLY ascii line ", lines.line(), " (vertex ", i, "): ", words.size(), " values, the header declares ",
                  vertex.properties.size(), " properties");
    }
    std::uint8_t* dst = out;
    for (std::size_t k = 0; k < words.size(); ++k) {
      const PlyProperty& p = vertex.properties[k];
      if (!store_ply_word(p.type, words[k], dst)) {
        throw_error("PLY ascii line ", lines.line(), " (vertex ", i, "): property '", p.name, "' value '", words[k],
                    "' is not a number of its type");
      }
      dst += point_field_type_size(std::uint8_t(p.type));
    }
  }
}

}  // namespace detail

/// Parses a whole PLY file held in memory; the core of every reader. Bytes
/// after the vertex data (faces, edges, anything) are not read.
/// \throw travkit::Error as parse_ply_header, for vertices * bytes per
///        vertex over kMaxPlyDataBytes (overflow included), fewer data bytes
///        or lines than the header declares, an ascii line with another
///        number of values than the vertex properties, or an ascii value
///        that does not parse as its type (integers must fit it).
[[nodiscard]] inline PlyCloud parse_ply(const std::uint8_t* bytes, std::size_t size) {
  using travkit::detail::throw_error;
  const PlyHeader header = parse_ply_header(bytes, size);
  const PlyElement& vertex = header.elements[header.vertex];
  const std::uint64_t step = detail::ply_element_bytes(vertex);
  const auto vertex_bytes = detail::checked_mul(vertex.count, step, kMaxPlyDataBytes);
  if (!vertex_bytes) {
    throw_error("PLY header: ", vertex.count, " vertices of ", step, " bytes exceed the limit of ",
                kMaxPlyDataBytes, " bytes");
  }
  const std::uint8_t* body = bytes + header.data_offset;
  const std::size_t body_size = size - header.data_offset;
  PlyCloud cloud;
  cloud.format = header.format;
  cloud.layout.width = static_cast<std::uint32_t>(vertex.count);  // bounded by kMaxPlyDataBytes
  cloud.layout.height = 1;
  cloud.layout.point_step = static_cast<std::uint32_t>(step);
  cloud.layout.row_step = static_cast<std::uint32_t>(*vertex_bytes);
  cloud.layout.is_bigendian = header.format == PlyFormat::kBinaryBigEndian;
  std::uint32_t offset = 0;
  for (const PlyProperty& p : vertex.properties) {
    cloud.layout.fields.push_back(PointField{p.name, offset, std::uint8_t(p.type), 1});
    offset += static_cast<std::uint32_t>(point_field_type_size(std::uint8_t(p.type)));
  }
  if (header.format == PlyFormat::kAscii) {
    // Every value takes at least one byte, which bounds the allocation by the input.
    const std::uint64_t values = vertex.count * vertex.properties.size();
    if (values > body_size) {
      throw_error("PLY ascii data truncated: ", vertex.count, " vertices of ", vertex.properties.size(),
                  " values need more than the ", body_size, " bytes after the header");
    }
    cloud.data.resize(static_cast<std::size_t>(*vertex_bytes));
    detail::decode_ply_ascii(header, body, body_size, cloud.layout.point_step, cloud.data);
    return cloud;
  }
  std::uint64_t skip = 0;  // fixed-size elements stored before the vertices
  for (std::size_t e = 0; e < header.vertex; ++e) {
    const PlyElement& element = header.elements[e];
    const auto bytes_of = detail::checked_mul(element.count, detail::ply_element_bytes(element), body_size);
    if (!bytes_of || skip + *bytes_of > body_size) {
      throw_error("PLY binary data truncated: element '", element.name, "' (", element.count,
                  " instances before the vertices) does not fit in the ", body_size, " data bytes");
    }
    skip += *bytes_of;
  }
  if (*vertex_bytes > body_size - skip) {
    throw_error("PLY binary data truncated: expected ", *vertex_bytes, " bytes of vertices (", vertex.count, " x ",
                step, ") after ", skip, " bytes of other elements, found ", body_size - skip);
  }
  cloud.data.assign(body + skip, body + skip + *vertex_bytes);
  return cloud;
}

/// Reads a PLY from the rest of `in` (open it in binary mode).
/// \throw travkit::Error as parse_ply, or when the stream cannot be read.
[[nodiscard]] inline PlyCloud read_ply(std::istream& in) {
  const std::vector<std::uint8_t> bytes = detail::read_stream(in, "PLY");
  return parse_ply(bytes.data(), bytes.size());
}

/// \throw travkit::Error as parse_ply, or naming the path it cannot open.
[[nodiscard]] inline PlyCloud read_ply_file(const std::string& path) {
  const std::vector<std::uint8_t> bytes = detail::read_file(path, "PLY");
  return parse_ply(bytes.data(), bytes.size());
}

}  // namespace travkit::io
