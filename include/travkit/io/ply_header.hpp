#pragma once
// The text header of a PLY file (Stanford polygon format), parsed and
// checked before any data byte is touched: the format, the elements in
// file order and the properties of each.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/io/detail/parse.hpp"

namespace travkit::io {

/// How the data after `end_header` is stored.
enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

/// One `property` line.
struct PlyProperty {
  std::string name;
  PointFieldType type = PointFieldType::kFloat32;  ///< of the value, or of each list item
  bool is_list = false;                             ///< `property list <count type> <item type> <name>`
  PointFieldType count_type = PointFieldType::kUInt8;  ///< of a list's length; unused otherwise
};

/// One `element` line and the properties that follow it.
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;  ///< instances stored in the data
  std::vector<PlyProperty> properties;
};

/// A checked PLY header: one `vertex` element without list properties,
/// and only fixed-size elements before it.
struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;  ///< in file order
  std::size_t vertex = 0;            ///< index of the vertex element in `elements`
  std::size_t data_offset = 0;       ///< [bytes] from the start of the file to the first data byte
  std::size_t data_line = 0;         ///< line number of the first data line (ascii error messages)
};

namespace detail {

/// The datatype of a PLY type word (char ... double, int8 ... float64), false for none.
inline bool ply_type(std::string_view word, PointFieldType& type) noexcept {
  struct Name {
    const char* classic;
    const char* sized;
    PointFieldType type;
  };
  static constexpr Name kNames[] = {
      {"char", "int8", PointFieldType::kInt8},       {"uchar", "uint8", PointFieldType::kUInt8},
      {"short", "int16", PointFieldType::kInt16},    {"ushort", "uint16", PointFieldType::kUInt16},
      {"int", "int32", PointFieldType::kInt32},      {"uint", "uint32", PointFieldType::kUInt32},
      {"float", "float32", PointFieldType::kFloat32}, {"double", "float64", PointFieldType::kFloat64}};
  for (const Name& name : kNames) {
    if (word == name.classic || word == name.sized) {
      type = name.type;
      return true;
    }
  }
  return false;
}

inline PointFieldType ply_type_or_throw(std::string_view word, std::size_t line) {
  PointFieldType type{};
  if (!ply_type(word, type)) {
    travkit::detail::throw_error("PLY header line ", line, ": unknown property type '", word,
                                 "' (known: char uchar short ushort int uint float double, int8 ... float64)");
  }
  return type;
}

/// Stores one `format`, `element` or `property` line of words.
inline void parse_ply_header_line(const std::vector<std::string_view>& words, std::size_t line, bool& has_format,
                                  PlyHeader& header) {
  using travkit::detail::throw_error;
  if (words[0] == "format") {
    if (has_format) throw_error("PLY header line ", line, ": a second format line");
    if (words.size() != 3) throw_error("PLY header line ", line, ": format takes a name and a version");
    if (words[1] == "ascii") {
      header.format = PlyFormat::kAscii;
    } else if (words[1] == "binary_little_endian") {
      header.format = PlyFormat::kBinaryLittleEndian;
    } else if (words[1] == "binary_big_endian") {
      header.format = PlyFormat::kBinaryBigEndian;
    } else {
      throw_error("PLY header line ", line, ": format '", words[1],
                  "' (known: ascii, binary_little_endian, binary_big_endian)");
    }
    if (words[2] != "1.0" && words[2] != "1") throw_error("PLY header line ", line, ": version ", words[2], ", expected 1.0");
    has_format = true;
  } else if (words[0] == "element") {
    if (words.size() != 3) throw_error("PLY header line ", line, ": element takes a name and a count");
    const auto count = parse_number<std::uint64_t>(words[2]);
    if (!count) throw_error("PLY header line ", line, ": element count '", words[2], "' is not an unsigned integer");
    header.elements.push_back(PlyElement{std::string(words[1]), *count, {}});
  } else if (words[0] == "property") {
    if (header.elements.empty()) throw_error("PLY header line ", line, ": property before any element");
    PlyProperty property;
    if (words.size() == 5 && words[1] == "list") {
      property.is_list = true;
      property.count_type = ply_type_or_throw(words[2], line);
      property.type = ply_type_or_throw(words[3], line);
      property.name = std::string(words[4]);
    } else if (words.size() == 3 && words[1] != "list") {
      property.type = ply_type_or_throw(words[1], line);
      property.name = std::string(words[2]);
    } else {
      throw_error("PLY header line ", line,
                  ": expected 'property <type> <name>' or 'property list <count type> <item type> <name>'");
    }
    header.elements.back().properties.push_back(std::move(property));
  } else {
    throw_error("PLY header line ", line, ": unknown keyword '", words[0],
                "' (expected format, comment, obj_info, element, property or end_header)");
  }
}

/// The vertex element's index, after checking what the data reader needs.
inline std::size_t check_ply_elements(const PlyHeader& header) {
  using travkit::detail::throw_error;
  const auto is_vertex = [](const PlyElement& element) { return element.name == "vertex"; };
  const auto first = std::find_if(header.elements.begin(), header.elements.end(), is_vertex);
  if (first == header.elements.end()) throw_error("PLY header: no 'element vertex' line");
  if (std::find_if(first + 1, header.elements.end(), is_vertex) != header.elements.end()) {
    throw_error("PLY header: element 'vertex' appears twice");
  }
  const auto vertex = static_cast<std::size_t>(first - header.elements.begin());
  // Elements after the vertices are never read; those before are skipped by size.
  for (std::size_t e = 0; e < vertex; ++e) {
    for (const PlyProperty& p : header.elements[e].properties) {
      if (p.is_list) {
        throw_error("PLY header: element '", header.elements[e].name, "' has list property '", p.name,
                    "' and comes before 'vertex'; only fixed-size elements can be skipped there");
      }
    }
  }
  const std::vector<PlyProperty>& properties = first->properties;
  if (properties.empty()) throw_error("PLY header: element vertex has no properties");
  for (std::size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].is_list) {
      throw_error("PLY header: vertex property '", properties[i].name,
                  "' is a list; a point cloud's vertices take fixed-size properties only");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (properties[j].name == properties[i].name) {
        throw_error("PLY header: vertex property '", properties[i].name, "' appears twice");
      }
    }
  }
  return vertex;
}

}  // namespace detail

/// Parses and checks the header, up to and including the `end_header` line.
/// \throw travkit::Error when the file does not start with a `ply` line,
///        for a missing or repeated format line, an unknown format, version,
///        keyword or type, a malformed line (its number is named), no
///        `end_header`, no vertex element or two, list properties in the
///        vertex element or in an element before it, or a vertex property
///        named twice.
[[nodiscard]] inline PlyHeader parse_ply_header(const std::uint8_t* bytes, std::size_t size) {
  using travkit::detail::throw_error;
  const std::string_view text(reinterpret_cast<const char*>(bytes), size);
  PlyHeader header;
  bool has_format = false;
  std::size_t pos = 0;
  for (std::size_t line = 1;; ++line) {
    if (pos >= text.size()) throw_error("PLY header: ends without an end_header line");
    const std::size_t newline = text.find('\n', pos);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    const std::string_view content = text.substr(pos, end - pos);
    pos = end == text.size() ? end : end + 1;
    const std::vector<std::string_view> words = detail::split_words(content);
    if (line == 1) {
      if (words.size() != 1 || words[0] != "ply") throw_error("PLY: wrong magic: the first line must be 'ply'");
      continue;
    }
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    if (words[0] == "end_header") {
      if (words.size() != 1) throw_error("PLY header line ", line, ": end_header takes no values");
      if (end == text.size()) throw_error("PLY header: end_header line has no newline before the data");
      header.data_offset = pos;
      header.data_line = line + 1;
      break;
    }
    if (!has_format && words[0] != "format") {
      throw_error("PLY header line ", line, ": '", words[0], "' before the format line");
    }
    detail::parse_ply_header_line(words, line, has_format, header);
  }
  if (!has_format) throw_error("PLY header: no format line");
  header.vertex = detail::check_ply_elements(header);
  return header;
}

}  // namespace travkit::io
