#pragma once
// Decodes the body of a PCD file into the packed little-endian
// array-of-structures layout its header describes, for all three encodings.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/io/lzf.hpp"
#include "travkit/io/pcd_header.hpp"

namespace travkit::io::detail {

template <class T>
bool store_ascii_value(std::string_view word, std::uint8_t* dst) {
  const auto value = parse_number<T>(word);
  if (value) store_le(*value, dst);
  return value.has_value();
}

/// Parses one ascii word as the field's TYPE/SIZE into `dst`.
inline bool store_ascii_value(const PcdField& field, std::string_view word, std::uint8_t* dst) {
  switch (pcd_datatype(field.type, field.size)) {
    case 1: return store_ascii_value<std::int8_t>(word, dst);
    case 2: return store_ascii_value<std::uint8_t>(word, dst);
    case 3: return store_ascii_value<std::int16_t>(word, dst);
    case 4: return store_ascii_value<std::uint16_t>(word, dst);
    case 5: return store_ascii_value<std::int32_t>(word, dst);
    case 6: return store_ascii_value<std::uint32_t>(word, dst);
    case 7: return store_ascii_value<float>(word, dst);
    default: return store_ascii_value<double>(word, dst);
  }
}

/// Whitespace-separated values, point after point, field after field.
inline std::vector<std::uint8_t> decode_pcd_ascii(const PcdHeader& header, const std::uint8_t* body,
                                                  std::size_t size) {
  using travkit::detail::throw_error;
  std::uint64_t values_per_point = 0;
  for (const PcdField& f : header.fields) values_per_point += f.count;
  // Every value takes at least one byte, so this bounds the allocation by the input.
  const std::uint64_t values = header.points * values_per_point;
  if (values > size) {
    throw_error("PCD ascii data truncated: expected ", values, " values (POINTS ", header.points, " x ",
                values_per_point, " per point) but only ", size, " bytes follow the header");
  }
  std::vector<std::uint8_t> data(static_cast<std::size_t>(header.points) * header.point_step);
  WordScanner scanner(body, size);
  std::uint8_t* out = data.data();
  std::uint64_t found = 0;
  for (std::uint64_t point = 0; point < header.points; ++point) {
    for (const PcdField& field : header.fields) {
      for (std::uint32_t k = 0; k < field.count; ++k, ++found, out += field.size) {
        const std::string_view word = scanner.next();
        if (word.empty()) {
          throw_error("PCD ascii data truncated: expected ", values, " values (POINTS ", header.points, " x ",
                      values_per_point, " per point), found ", found);
        }
        if (!store_ascii_value(field, word, out)) {
          throw_error("PCD ascii data: point ", point, ", field '", field.name, "': cannot read '", word,
                      "' as TYPE ", field.type, " SIZE ", field.size);
        }
      }
    }
  }
  if (const std::string_view extra = scanner.next(); !extra.empty()) {
    throw_error("PCD ascii data: more values than POINTS * values per point = ", values, " (next is '", extra,
                "')");
  }
  return data;
}

/// Raw little-endian points, copied as they are.
inline std::vector<std::uint8_t> decode_pcd_binary(const PcdHeader& header, const std::uint8_t* body,
                                                   std::size_t size) {
  const std::size_t expected = static_cast<std::size_t>(header.points) * header.point_step;
  if (size < expected) {
    travkit::detail::throw_error("PCD binary data truncated: expected ", expected, " bytes (POINTS ",
                                 header.points, " x point_step ", header.point_step, "), found ", size);
  }
  return std::vector<std::uint8_t>(body, body + expected);
}

/// uint32 compressed size, uint32 uncompressed size, then LZF data that
/// expands to one block per field (structure of arrays), re-interleaved here.
inline std::vector<std::uint8_t> decode_pcd_compressed(const PcdHeader& header, const std::uint8_t* body,
                                                       std::size_t size) {
  using travkit::detail::throw_error;
  if (size < 8) {
    throw_error("PCD binary_compressed data truncated: the 8-byte size header is missing (found ", size,
                " bytes)");
  }
  const std::uint32_t compressed = load_le<std::uint32_t>(body);
  const std::uint32_t uncompressed = load_le<std::uint32_t>(body + 4);
  const std::uint64_t expected = header.points * header.point_step;
  if (uncompressed > kMaxPcdDataBytes) {
    throw_error("PCD binary_compressed: declared uncompressed size ", uncompressed, " exceeds the limit of ",
                kMaxPcdDataBytes, " bytes");
  }
  if (uncompressed != expected) {
    throw_error("PCD binary_compressed: declared uncompressed size ", uncompressed,
                " bytes differs from POINTS ", header.points, " x point_step ", header.point_step, " = ",
                expected);
  }
  if (compressed > size - 8) {
    throw_error("PCD binary_compressed data truncated: expected ", compressed, " compressed bytes, found ",
                size - 8);
  }
  if (uncompressed > std::uint64_t(compressed) * kLzfMaxExpansion) {
    throw_error("PCD binary_compressed: ", compressed, " compressed bytes cannot expand to the declared ",
                uncompressed, " bytes");
  }
  std::vector<std::uint8_t> fields_first(uncompressed);
  const std::size_t written = lzf_decompress(body + 8, compressed, fields_first.data(), fields_first.size());
  if (written != uncompressed) {
    throw_error("PCD binary_compressed: decompressed size mismatch: LZF data expands to ", written,
                " bytes, header says ", uncompressed);
  }
  // Fields are packed, so field f's block starts at points * offset(f).
  const auto points = static_cast<std::size_t>(header.points);
  std::vector<std::uint8_t> data(fields_first.size());
  std::size_t offset = 0;
  for (const PcdField& field : header.fields) {
    const std::size_t bytes = std::size_t(field.size) * field.count;
    const std::uint8_t* src = fields_first.data() + points * offset;
    for (std::size_t i = 0; i < points; ++i) {
      std::memcpy(data.data() + i * header.point_step + offset, src + i * bytes, bytes);
    }
    offset += bytes;
  }
  return data;
}

}  // namespace travkit::io::detail
