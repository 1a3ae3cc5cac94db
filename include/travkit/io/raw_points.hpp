#pragma once
// Raw binary point files (KITTI .bin and friends): a bare array of
// fixed-size records with no header, so nothing in the file says what a
// record holds. The caller states the layout; the reader checks the file
// against it and never guesses (a 34,688-point file of 20-byte records is
// also 43,360 records of 16 bytes).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/io/byte_order.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/detail/parse.hpp"

namespace travkit::io {

/// One field of a raw record.
struct RawField {
  std::string name;
  std::uint32_t offset = 0;                         ///< [bytes] from the start of the record
  PointFieldType type = PointFieldType::kFloat32;  ///< one element per field
};

/// The stated layout of every record of a raw point file.
struct RawLayout {
  std::uint32_t record_size = 0;  ///< [bytes] from one record to the next, >= the end of every field
  std::vector<RawField> fields;   ///< must include x, y, z (all float32 or all float64)
  ByteOrder byte_order = ByteOrder::kLittleEndian;
};

namespace detail {

/// The PointField type of a spec's type word, false when there is none.
inline bool raw_field_type(std::string_view word, PointFieldType& type) noexcept {
  struct Name {
    const char* short_name;
    const char* long_name;
    PointFieldType type;
  };
  static constexpr Name kNames[] = {
      {"f4", "float32", PointFieldType::kFloat32}, {"f8", "float64", PointFieldType::kFloat64},
      {"i1", "int8", PointFieldType::kInt8},       {"u1", "uint8", PointFieldType::kUInt8},
      {"i2", "int16", PointFieldType::kInt16},     {"u2", "uint16", PointFieldType::kUInt16},
      {"i4", "int32", PointFieldType::kInt32},     {"u4", "uint32", PointFieldType::kUInt32}};
  for (const Name& name : kNames) {
    if (word == name.short_name || word == name.long_name) {
      type = name.type;
      return true;
    }
  }
  return false;
}

inline std::uint32_t raw_field_size(PointFieldType type) noexcept {
  return static_cast<std::uint32_t>(point_field_type_size(static_cast<std::uint8_t>(type)));
}

/// `text` without blanks at either end, so "x, y, z" reads as "x,y,z".
inline std::string_view trim_blanks(std::string_view text) noexcept {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

}  // namespace detail

/// Checks a layout: a non-zero record size, fields with names, known types,
/// inside the record and not overlapping, no name twice, and x, y, z
/// present as float32 or float64 (the same for all three).
/// \throw travkit::Error naming the field and the numbers involved.
inline void validate_raw_layout(const RawLayout& layout) {
  using travkit::detail::throw_error;
  if (layout.record_size == 0) throw_error("raw points: record_size is 0 bytes, must be >= 1");
  for (std::size_t i = 0; i < layout.fields.size(); ++i) {
    const RawField& f = layout.fields[i];
    if (f.name.empty()) throw_error("raw points: field ", i, " has no name");
    const std::uint32_t size = detail::raw_field_size(f.type);
    if (size == 0) throw_error("raw points: field '", f.name, "' has unknown type code ", int(f.type));
    const std::uint64_t end = std::uint64_t(f.offset) + size;
    if (end > layout.record_size) {
      throw_error("raw points: field '", f.name, "' ends at byte ", end, " but the record is ",
                  layout.record_size, " bytes");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const RawField& g = layout.fields[j];
      if (g.name == f.name) throw_error("raw points: field '", f.name, "' appears twice");
      const bool overlap = f.offset < g.offset + detail::raw_field_size(g.type) && g.offset < end;
      if (overlap) {
        throw_error("raw points: fields '", g.name, "' (byte ", g.offset, ") and '", f.name, "' (byte ",
                    f.offset, ") overlap");
      }
    }
  }
  const RawField* xyz[3] = {nullptr, nullptr, nullptr};
  for (const RawField& f : layout.fields) {
    if (f.name.size() == 1 && f.name[0] >= 'x' && f.name[0] <= 'z') xyz[f.name[0] - 'x'] = &f;
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (xyz[axis] == nullptr) {
      throw_error("raw points: the layout has no field '", char('x' + axis), "' (x, y and z are required)");
    }
    const bool is_float = xyz[axis]->type == PointFieldType::kFloat32 || xyz[axis]->type == PointFieldType::kFloat64;
    if (!is_float || xyz[axis]->type != xyz[0]->type) {
      throw_error("raw points: x, y and z must all be float32 or all float64; '", xyz[axis]->name,
                  "' has type code ", int(xyz[axis]->type));
    }
  }
}

/// Parses a layout spec: comma-separated fields packed in order, each
/// `name` (float32) or `name:type` with type f4 f8 i1 u1 i2 u2 i4 u4 (or
/// float32 float64 int8 uint8 int16 uint16 int32 uint32); `_:N` skips N
/// bytes of padding. "x,y,z,i,ring" is five float32 (20 bytes);
/// "x:f4,y:f4,z:f4,_:4,ring:u2" is 18 bytes with ring at byte 16.
/// \param record_size [bytes] the record size when larger than the fields
///        (trailing padding); 0 takes the sum of the fields.
/// \throw travkit::Error for an empty field, an unknown type, a padding
///        without a byte count, a record_size smaller than the fields, or a
///        layout validate_raw_layout refuses.
[[nodiscard]] inline RawLayout parse_raw_layout(std::string_view spec, std::uint32_t record_size = 0,
                                                ByteOrder byte_order = ByteOrder::kLittleEndian) {
  using travkit::detail::throw_error;
  RawLayout layout;
  layout.byte_order = byte_order;
  std::uint64_t offset = 0;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string_view item = detail::trim_blanks(spec.substr(start, comma - start));
    start = comma + 1;
    const std::size_t colon = item.find(':');
    const std::string_view name = detail::trim_blanks(item.substr(0, colon));
    const std::string_view type =
        colon == std::string_view::npos ? std::string_view() : detail::trim_blanks(item.substr(colon + 1));
    if (name.empty()) throw_error("raw points: layout '", spec, "' has an empty field name");
    if (name == "_") {
      const auto bytes = detail::parse_number<std::uint32_t>(type);
      if (!bytes || *bytes == 0) {
        throw_error("raw points: padding '", item, "' needs a byte count >= 1, as in _:4");
      }
      offset += *bytes;
    } else {
      RawField field;
      field.name = std::string(name);
      if (!type.empty() && !detail::raw_field_type(type, field.type)) {
        throw_error("raw points: field '", name, "' has type '", type,
                    "' (known: f4 f8 i1 u1 i2 u2 i4 u4, or float32 ... uint32)");
      }
      if (colon != std::string_view::npos && type.empty()) {
        throw_error("raw points: field '", name, "' has an empty type after ':'");
      }
      field.offset = static_cast<std::uint32_t>(offset);
      offset += detail::raw_field_size(field.type);
      layout.fields.push_back(std::move(field));
    }
    if (offset > std::numeric_limits<std::uint32_t>::max()) {
      throw_error("raw points: layout '", spec, "' describes records over 4 GiB");
    }
  }
  if (record_size != 0 && record_size < offset) {
    throw_error("raw points: record_size ", record_size, " bytes is smaller than the ", offset,
                " bytes of the fields in '", spec, "'");
  }
  layout.record_size = record_size != 0 ? record_size : static_cast<std::uint32_t>(offset);
  validate_raw_layout(layout);
  return layout;
}

/// The PointCloud2 layout of `size_bytes` bytes of records: one row of
/// size_bytes / record_size points. With it, a PointCloud2View reads the
/// bytes where they are, with no copy.
/// \throw travkit::Error as validate_raw_layout, when size_bytes is not a
///        multiple of record_size (naming both), or when the bytes exceed
///        the 4 GiB a PointCloud2 row can span.
[[nodiscard]] inline PointCloud2Layout raw_points_layout(const RawLayout& layout, std::uint64_t size_bytes) {
  using travkit::detail::throw_error;
  validate_raw_layout(layout);
  if (size_bytes % layout.record_size != 0) {
    throw_error("raw points: ", size_bytes, " bytes is not a multiple of the ", layout.record_size,
                "-byte record (", size_bytes / layout.record_size, " records and ", size_bytes % layout.record_size,
                " bytes left over)");
  }
  if (size_bytes > std::numeric_limits<std::uint32_t>::max()) {
    throw_error("raw points: ", size_bytes, " bytes exceed the 4294967295 bytes one PointCloud2 row can span");
  }
  PointCloud2Layout cloud;
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(size_bytes / layout.record_size);
  cloud.point_step = layout.record_size;
  cloud.row_step = static_cast<std::uint32_t>(size_bytes);
  cloud.is_bigendian = layout.byte_order == ByteOrder::kBigEndian;
  cloud.is_dense = false;  // raw files say nothing; consumers check every point anyway
  for (const RawField& f : layout.fields) {
    cloud.fields.push_back(PointField{f.name, f.offset, static_cast<std::uint8_t>(f.type), 1});
  }
  return cloud;
}

/// A raw point file read into memory with its stated layout.
struct RawPointCloud {
  PointCloud2Layout layout;        ///< one row of `size()` records
  std::vector<std::uint8_t> data;  ///< the file's bytes, unchanged

  [[nodiscard]] std::size_t size() const noexcept { return layout.width; }
  /// x, y, z and every other field; points into this cloud, so not on a temporary.
  [[nodiscard]] PointCloud2View view() const& { return PointCloud2View(layout, data.data(), data.size()); }
  PointCloud2View view() const&& = delete;
};

/// Copies `size` bytes of records into a cloud (the fuzzers' entry point;
/// to read memory in place, view it with raw_points_layout instead).
/// \throw travkit::Error as raw_points_layout.
[[nodiscard]] inline RawPointCloud parse_raw_points(const std::uint8_t* bytes, std::size_t size,
                                                    const RawLayout& layout) {
  RawPointCloud cloud;
  cloud.layout = raw_points_layout(layout, size);
  cloud.data.assign(bytes, bytes + size);
  return cloud;
}

/// Reads the rest of `in` (open it in binary mode).
/// \throw travkit::Error as raw_points_layout, or when the stream cannot be read.
[[nodiscard]] inline RawPointCloud read_raw_points(std::istream& in, const RawLayout& layout) {
  validate_raw_layout(layout);  // before reading a file the layout cannot describe
  RawPointCloud cloud;
  cloud.data = detail::read_stream(in, "raw points");
  cloud.layout = raw_points_layout(layout, cloud.data.size());
  return cloud;
}

/// \throw travkit::Error as raw_points_layout (the message names the path),
///        or naming the path it cannot open.
[[nodiscard]] inline RawPointCloud read_raw_points_file(const std::string& path, const RawLayout& layout) {
  validate_raw_layout(layout);
  RawPointCloud cloud;
  cloud.data = detail::read_file(path, "raw points");
  try {
    cloud.layout = raw_points_layout(layout, cloud.data.size());
  } catch (const Error& error) {
    travkit::detail::throw_error("'", path, "': ", error.what());
  }
  return cloud;
}

}  // namespace travkit::io
