#pragma once
// Writing PCD v0.7 binary files, for fixtures and for exporting clouds to
// PCL tools. Fields are packed in the order given and stored little-endian.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <locale>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/io/pcd_header.hpp"

namespace travkit::io {

/// PCD's VIEWPOINT of a cloud taken at the origin of its own frame.
inline constexpr std::array<float, 7> kIdentityViewpoint{0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f};

namespace detail {

/// PCD TYPE letter of a PointField datatype code.
[[nodiscard]] constexpr char pcd_type_letter(std::uint8_t datatype) noexcept {
  return datatype == 7 || datatype == 8 ? 'F' : (datatype % 2 == 1 ? 'I' : 'U');
}

/// The packed point size [bytes].
/// \throw travkit::Error when the layout cannot be written as a PCD.
inline std::uint32_t check_pcd_writable(const PointCloud2Layout& layout, const std::uint8_t* data,
                                        std::size_t size) {
  using travkit::detail::throw_error;
  if (layout.fields.empty()) throw_error("write_pcd_binary: the layout has no fields");
  for (std::size_t i = 0; i < layout.fields.size(); ++i) {
    const PointField& f = layout.fields[i];
    const bool blank = f.name.empty() || f.name.find_first_of(" \t\r\n") != std::string::npos;
    if (blank) throw_error("write_pcd_binary: field name '", f.name, "' is empty or contains whitespace");
    const std::size_t element = point_field_type_size(f.datatype);
    if (element == 0) {
      throw_error("write_pcd_binary: field '", f.name, "' has datatype ", int(f.datatype),
                  ", allowed 1 to 8");
    }
    if (f.count == 0) throw_error("write_pcd_binary: field '", f.name, "' has count 0, must be >= 1");
    if (std::uint64_t(f.offset) + std::uint64_t(element) * f.count > layout.point_step) {
      throw_error("write_pcd_binary: field '", f.name, "' ends past point_step ", layout.point_step);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (layout.fields[j].name == f.name) {
        throw_error("write_pcd_binary: field '", f.name, "' appears twice");
      }
    }
  }
  if (layout.height > 0 && std::uint64_t(layout.point_step) * layout.width > layout.row_step) {
    throw_error("write_pcd_binary: point_step * width exceeds row_step = ", layout.row_step);
  }
  std::uint64_t packed_step = 0;
  for (const PointField& f : layout.fields)
    packed_step += point_field_type_size(f.datatype) * std::uint64_t(f.count);
  // The reader's caps apply to what is written, so every file written reads back.
  const auto packed_row = checked_mul(packed_step, layout.width, kMaxPcdDataBytes);
  if (!packed_row || !checked_mul(*packed_row, layout.height, kMaxPcdDataBytes)) {
    throw_error("write_pcd_binary: the packed points would exceed ", kMaxPcdDataBytes, " bytes");
  }
  const std::uint64_t needed = std::uint64_t(layout.row_step) * layout.height;
  if (needed > size || (needed > 0 && data == nullptr)) {
    throw_error("write_pcd_binary: row_step * height = ", needed, " bytes but the buffer holds ", size);
  }
  return static_cast<std::uint32_t>(packed_step);
}

/// The header text, formatted in the classic locale so it always reads back.
[[nodiscard]] inline std::string pcd_binary_header(const PointCloud2Layout& layout,
                                                   const std::array<float, 7>& viewpoint) {
  std::ostringstream h;
  h.imbue(std::locale::classic());
  h.precision(9);  // max_digits10 of float: the viewpoint reads back exactly
  h << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
  for (const PointField& f : layout.fields) h << ' ' << f.name;
  h << "\nSIZE";
  for (const PointField& f : layout.fields) h << ' ' << point_field_type_size(f.datatype);
  h << "\nTYPE";
  for (const PointField& f : layout.fields) h << ' ' << pcd_type_letter(f.datatype);
  h << "\nCOUNT";
  for (const PointField& f : layout.fields) h << ' ' << f.count;
  h << "\nWIDTH " << layout.width << "\nHEIGHT " << layout.height << "\nVIEWPOINT";
  for (const float v : viewpoint) h << ' ' << v;
  h << "\nPOINTS " << std::uint64_t(layout.width) * layout.height << "\nDATA binary\n";
  return h.str();
}

}  // namespace detail

/// Writes a cloud in any PointCloud2 layout (padding, row gaps and
/// big-endian data are fine) as a packed, little-endian PCD v0.7 binary file.
/// \throw travkit::Error when the layout is inconsistent with `size`, a field
///        name is empty, has whitespace or repeats, the packed points would
///        exceed kMaxPcdDataBytes (so read_pcd could not read them back), or
///        the stream fails.
inline void write_pcd_binary(std::ostream& out, const PointCloud2Layout& layout, const std::uint8_t* data,
                             std::size_t size, const std::array<float, 7>& viewpoint = kIdentityViewpoint) {
  const std::uint32_t packed_step = detail::check_pcd_writable(layout, data, size);
  out << detail::pcd_binary_header(layout, viewpoint);
  std::vector<std::uint8_t> row(std::size_t(packed_step) * layout.width);
  for (std::size_t r = 0; r < layout.height; ++r) {
    std::uint8_t* dst = row.data();
    for (std::size_t c = 0; c < layout.width; ++c) {
      const std::uint8_t* point = data + r * layout.row_step + c * layout.point_step;
      for (const PointField& f : layout.fields) {
        const std::size_t element = point_field_type_size(f.datatype);
        for (std::size_t k = 0; k < f.count; ++k, dst += element) {
          const std::uint8_t* src = point + f.offset + k * element;
          for (std::size_t b = 0; b < element; ++b) {
            dst[b] = layout.is_bigendian ? src[element - 1 - b] : src[b];
          }
        }
      }
    }
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
  detail::check_written(out, "write_pcd_binary");
}

/// Writes any travkit cloud (std::vector<Eigen::Vector3f>, PointSpan,
/// PointCloud2View, ...) as an unorganized x y z float PCD.
template <class Cloud>
void write_pcd_binary_xyz(std::ostream& out, const Cloud& cloud) {
  if (cloud_size(cloud) > std::numeric_limits<std::uint32_t>::max() / 12) {
    travkit::detail::throw_error("write_pcd_binary_xyz: ", cloud_size(cloud), " points do not fit one PCD");
  }
  PointCloud2Layout layout;
  const auto n = static_cast<std::uint32_t>(cloud_size(cloud));
  layout.width = n;
  layout.point_step = 12;
  layout.row_step = 12 * n;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  std::vector<std::uint8_t> data(layout.row_step);
  for_each_point(cloud, [&data](std::size_t i, float x, float y, float z) {
    detail::store_le(x, &data[12 * i]);
    detail::store_le(y, &data[12 * i + 4]);
    detail::store_le(z, &data[12 * i + 8]);
  });
  write_pcd_binary(out, layout, data.data(), data.size());
}

}  // namespace travkit::io
