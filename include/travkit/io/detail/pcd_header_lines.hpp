#pragma once
// The first pass over a PCD header: split it into key lines and keep each
// key's values as written. Consistency between keys is checked afterwards,
// in pcd_header.hpp, once every line is known.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/io/detail/parse.hpp"

namespace travkit::io::detail {

struct PcdKey {
  const char* name;
  std::size_t values;  ///< required number of values; 0 means one or more
};
// clang-format off
inline constexpr std::array<PcdKey, 10> kPcdKeys{{
    {"VERSION", 1}, {"FIELDS", 0}, {"SIZE", 0}, {"TYPE", 0}, {"COUNT", 0},
    {"WIDTH", 1}, {"HEIGHT", 1}, {"VIEWPOINT", 7}, {"POINTS", 1}, {"DATA", 1}}};
enum PcdKeyIndex : std::size_t {
    kVersion, kFields, kSize, kType, kCount, kWidth, kHeight, kViewpoint, kPoints, kData};
// clang-format on

/// The header's values as written; views into the parsed bytes.
struct PcdHeaderLines {
  std::string_view version, data;
  std::vector<std::string_view> names, sizes, types, counts;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint64_t points = 0;
  std::array<float, 7> viewpoint{0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f};
  std::size_t data_offset = 0;  ///< [bytes] just past the DATA line
  unsigned seen = 0;            ///< bit k set when key kPcdKeys[k] was read

  [[nodiscard]] bool has(std::size_t key) const noexcept { return (seen >> key) & 1u; }
};

template <class T>
T pcd_header_number(std::string_view word, std::size_t key, std::size_t line) {
  const auto value = parse_number<T>(word);
  if (!value) {
    travkit::detail::throw_error("PCD header line ", line, ": ", kPcdKeys[key].name, " value '", word,
                                 "' is not ",
                                 std::is_floating_point_v<T> ? "a number" : "an unsigned integer in range");
  }
  return *value;
}

/// Stores one key line; returns true for DATA, the last line of a header.
inline bool parse_pcd_header_line(const std::vector<std::string_view>& words, std::size_t line,
                                  PcdHeaderLines& lines) {
  using travkit::detail::throw_error;
  std::size_t key = 0;
  while (key < kPcdKeys.size() && words[0] != kPcdKeys[key].name) ++key;
  if (key == kPcdKeys.size()) {
    throw_error("PCD header line ", line, ": unknown key '", words[0],
                "' (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA)");
  }
  if (lines.has(key)) throw_error("PCD header line ", line, ": ", words[0], " appears twice");
  lines.seen |= 1u << key;
  const std::vector<std::string_view> values(words.begin() + 1, words.end());
  const std::size_t wanted = kPcdKeys[key].values;
  if (wanted == 0 && values.empty()) throw_error("PCD header line ", line, ": ", words[0], " has no values");
  if (wanted != 0 && values.size() != wanted) {
    throw_error("PCD header line ", line, ": ", words[0], " takes ", wanted, " value(s), got ",
                values.size());
  }
  switch (key) {
    case kVersion: lines.version = values[0]; break;
    case kFields: lines.names = values; break;
    case kSize: lines.sizes = values; break;
    case kType: lines.types = values; break;
    case kCount: lines.counts = values; break;
    case kWidth: lines.width = pcd_header_number<std::uint32_t>(values[0], key, line); break;
    case kHeight: lines.height = pcd_header_number<std::uint32_t>(values[0], key, line); break;
    case kPoints: lines.points = pcd_header_number<std::uint64_t>(values[0], key, line); break;
    case kViewpoint:
      for (std::size_t i = 0; i < 7; ++i) lines.viewpoint[i] = pcd_header_number<float>(values[i], key, line);
      break;
    default: lines.data = values[0]; return true;
  }
  return false;
}

/// Reads lines up to and including DATA; blank lines and '#' comments are skipped.
/// \throw travkit::Error for an unknown, repeated or malformed key, or no DATA line.
[[nodiscard]] inline PcdHeaderLines read_pcd_header_lines(const std::uint8_t* bytes, std::size_t size) {
  PcdHeaderLines lines;
  const std::string_view text(reinterpret_cast<const char*>(bytes), size);
  std::size_t pos = 0;
  std::size_t line = 0;
  bool data_line_read = false;
  while (!data_line_read && pos < text.size()) {
    const std::size_t newline = text.find('\n', pos);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    const std::vector<std::string_view> words = split_words(text.substr(pos, end - pos));
    pos = end == text.size() ? end : end + 1;
    ++line;
    if (words.empty() || words[0].front() == '#') continue;
    data_line_read = parse_pcd_header_line(words, line, lines);
  }
  if (!data_line_read) {
    travkit::detail::throw_error(
        "PCD header: no DATA line; the header must end with DATA ascii, binary or binary_compressed");
  }
  lines.data_offset = pos;
  return lines;
}

}  // namespace travkit::io::detail
