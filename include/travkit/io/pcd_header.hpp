#pragma once
// The text header of a PCD file (point cloud library format, v0.6 and v0.7),
// parsed and checked for consistency before any data byte is touched.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/io/detail/pcd_header_lines.hpp"

namespace travkit::io {

/// Caps the bytes a PCD may declare (POINTS * point_step, and the
/// uncompressed size of binary_compressed data), so a corrupt header cannot
/// make the reader allocate gigabytes.
inline constexpr std::uint64_t kMaxPcdDataBytes = std::uint64_t(1) << 30;

/// One column of FIELDS / SIZE / TYPE / COUNT.
struct PcdField {
  std::string name;         ///< "_" marks padding, which readers skip
  std::uint32_t size = 4;   ///< [bytes] per element: 1, 2, 4 or 8
  char type = 'F';          ///< 'F' float, 'U' unsigned, 'I' signed integer
  std::uint32_t count = 1;  ///< elements per point, >= 1
};

/// A checked PCD header: the fields are consistent, WIDTH * HEIGHT == POINTS
/// and POINTS * point_step is within kMaxPcdDataBytes.
struct PcdHeader {
  std::string version;  ///< as written ("0.7", ".7", "0.6"), empty when absent
  std::vector<PcdField> fields;
  std::uint32_t point_step = 0;  ///< [bytes] sum of size * count: fields are packed
  std::uint32_t width = 0;       ///< points per row
  std::uint32_t height = 0;      ///< rows; 1 for an unorganized cloud
  std::uint64_t points = 0;      ///< width * height
  std::array<float, 7> viewpoint{0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f};  ///< tx ty tz [m], qw qx qy qz
  std::string data_encoding;    ///< "ascii", "binary" or "binary_compressed"
  std::size_t data_offset = 0;  ///< [bytes] from the start of the file to the first data byte
};

/// ROS PointField datatype code of a PCD TYPE and SIZE, 0 when there is none
/// (F1, F2, U8, I8 and anything else).
[[nodiscard]] constexpr std::uint8_t pcd_datatype(char type, std::uint32_t size) noexcept {
  if (type == 'F') return size == 4 ? 7 : (size == 8 ? 8 : 0);
  if (type == 'U') return size == 1 ? 2 : (size == 2 ? 4 : (size == 4 ? 6 : 0));
  if (type == 'I') return size == 1 ? 1 : (size == 2 ? 3 : (size == 4 ? 5 : 0));
  return 0;
}

namespace detail {

/// One field from column i of FIELDS / SIZE / TYPE / COUNT.
inline PcdField make_pcd_field(const PcdHeaderLines& lines, std::size_t i) {
  using travkit::detail::throw_error;
  PcdField field;
  field.name = std::string(lines.names[i]);
  const auto size = parse_number<std::uint32_t>(lines.sizes[i]);
  if (!size) {
    throw_error("PCD header: field '", field.name, "' has SIZE '", lines.sizes[i], "', not an integer");
  }
  field.size = *size;
  if (lines.types[i].size() != 1) {
    throw_error("PCD header: field '", field.name, "' has TYPE '", lines.types[i], "', expected F, U or I");
  }
  field.type = lines.types[i][0];
  if (pcd_datatype(field.type, field.size) == 0) {
    throw_error("PCD header: field '", field.name, "' is TYPE ", field.type, " SIZE ", field.size,
                ", which has no PointCloud2 datatype (supported: F4 F8 I1 I2 I4 U1 U2 U4)");
  }
  if (lines.has(kCount)) {
    const auto count = parse_number<std::uint32_t>(lines.counts[i]);
    if (!count || *count == 0) {
      throw_error("PCD header: field '", field.name, "' has COUNT '", lines.counts[i],
                  "', must be an integer >= 1");
    }
    field.count = *count;
  }
  return field;
}

/// Combines FIELDS / SIZE / TYPE / COUNT into fields and sums point_step.
inline void build_pcd_fields(const PcdHeaderLines& lines, PcdHeader& header) {
  using travkit::detail::throw_error;
  const std::size_t n = lines.names.size();
  for (const std::size_t key : {kSize, kType, kCount}) {
    const std::size_t got = key == kSize   ? lines.sizes.size()
                            : key == kType ? lines.types.size()
                                           : lines.counts.size();
    if (lines.has(key) && got != n) {
      throw_error("PCD header: FIELDS has ", n, " names but ", kPcdKeys[key].name, " has ", got, " values");
    }
  }
  std::uint64_t point_step = 0;
  for (std::size_t i = 0; i < n; ++i) {
    PcdField field = make_pcd_field(lines, i);
    for (const PcdField& earlier : header.fields) {
      if (earlier.name == field.name && field.name != "_") {
        throw_error("PCD header: field '", field.name, "' appears twice");
      }
    }
    point_step += std::uint64_t(field.size) * field.count;
    if (point_step > kMaxPcdDataBytes) {
      throw_error("PCD header: a point of more than ", kMaxPcdDataBytes, " bytes is not supported");
    }
    header.fields.push_back(std::move(field));
  }
  header.point_step = static_cast<std::uint32_t>(point_step);
}

inline void check_pcd_keys(const PcdHeaderLines& lines) {
  using travkit::detail::throw_error;
  std::string missing;
  // Files older than v0.7 may give POINTS alone for an unorganized cloud.
  const bool size_implied = !lines.has(kWidth) && !lines.has(kHeight);
  for (const std::size_t key : {kFields, kSize, kType, kWidth, kHeight, kPoints}) {
    const bool implied = size_implied && (key == kWidth || key == kHeight);
    if (!lines.has(key) && !implied) missing += std::string(" ") + kPcdKeys[key].name;
  }
  if (!missing.empty()) throw_error("PCD header: missing required key(s):", missing);
  const std::string_view v = lines.version;
  if (lines.has(kVersion) && v != "0.7" && v != ".7" && v != "0.6" && v != ".6") {
    throw_error("PCD header: VERSION '", v, "' is not supported (0.6 or 0.7)");
  }
  if (lines.data != "ascii" && lines.data != "binary" && lines.data != "binary_compressed") {
    throw_error("PCD header: unknown DATA '", lines.data, "' (expected ascii, binary or binary_compressed)");
  }
  const auto& vp = lines.viewpoint;
  const bool finite = std::all_of(vp.begin(), vp.end(), [](float x) { return std::isfinite(x); });
  if (!finite || vp[3] * vp[3] + vp[4] * vp[4] + vp[5] * vp[5] + vp[6] * vp[6] == 0.0f) {
    throw_error("PCD header: VIEWPOINT must be 7 finite numbers (tx ty tz qw qx qy qz), quaternion non-zero");
  }
}

inline void check_pcd_sizes(const PcdHeader& header) {
  using travkit::detail::throw_error;
  if (std::uint64_t(header.width) * header.height != header.points) {
    throw_error("PCD header: WIDTH * HEIGHT = ", header.width, " * ", header.height, " = ",
                std::uint64_t(header.width) * header.height, " but POINTS = ", header.points);
  }
  // Checking the row as well keeps row_step in range for an empty HEIGHT 0 cloud.
  if (!checked_mul(header.points, header.point_step, kMaxPcdDataBytes) ||
      !checked_mul(header.width, header.point_step, kMaxPcdDataBytes)) {
    throw_error("PCD header: POINTS * point_step = ", header.points, " * ", header.point_step,
                " bytes exceeds the limit of ", kMaxPcdDataBytes, " bytes");
  }
}

}  // namespace detail

/// Parses and checks the header at the start of `bytes`.
/// \throw travkit::Error naming the key or field that is missing or inconsistent.
[[nodiscard]] inline PcdHeader parse_pcd_header(const std::uint8_t* bytes, std::size_t size) {
  const detail::PcdHeaderLines lines = detail::read_pcd_header_lines(bytes, size);
  detail::check_pcd_keys(lines);
  PcdHeader header;
  detail::build_pcd_fields(lines, header);
  header.version = std::string(lines.version);
  header.data_encoding = std::string(lines.data);
  header.viewpoint = lines.viewpoint;
  header.data_offset = lines.data_offset;
  header.points = lines.points;
  const bool size_implied = !lines.has(detail::kWidth) && !lines.has(detail::kHeight);
  if (size_implied && lines.points > std::numeric_limits<std::uint32_t>::max()) {
    travkit::detail::throw_error("PCD header: POINTS ", lines.points, " does not fit WIDTH");
  }
  header.width = size_implied ? static_cast<std::uint32_t>(lines.points) : lines.width;
  header.height = size_implied ? 1 : lines.height;
  detail::check_pcd_sizes(header);
  return header;
}

}  // namespace travkit::io
