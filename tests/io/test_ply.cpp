#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "travkit/io/ply.hpp"

using Catch::Contains;
using travkit::io::PlyCloud;
using travkit::io::PlyFormat;

namespace {

PlyCloud parse(const std::string& file) {
  return travkit::io::parse_ply(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
}

/// Appends `value` big- or little-endian (the test host is little-endian).
template <class T>
void put(std::string& out, T value, bool big_endian) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (big_endian) std::reverse(raw, raw + sizeof(T));
  out.append(raw, sizeof(T));
}

const char* const kAllTypesHeader =
    "element vertex 2\n"
    "property char a\nproperty uchar b\nproperty short c\nproperty ushort d\n"
    "property int e\nproperty uint f\nproperty float z\nproperty double g\n"
    "property int8 h\nproperty uint8 k\nproperty int16 l\nproperty uint16 m\n"
    "property int32 n\nproperty uint32 o\nproperty float32 x\nproperty float32 y\nproperty float64 p\n";

/// Vertex `i` of the all-types file, in header order, as the values a reader must give.
std::vector<double> all_types_values(int i) {
  return {-100.0 - i, 250.0 + i, -32000.0 - i, 65000.0 + i, -2e9 - i, 4e9 + i, 0.5 + i, 1e30 * (i + 1),
          -5.0 - i,   7.0 + i,   -7.0 - i,     9.0 + i,     -70000.0 - i, 70000.0 + i, 1.25 + i, -3.5 - i, 1e-300};
}

std::string all_types_binary(bool big_endian) {
  std::string file = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                     " 1.0\ncomment every type\n" + kAllTypesHeader + "element face 1\n"
                     "property list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 2; ++i) {
    const std::vector<double> v = all_types_values(i);
    put(file, static_cast<std::int8_t>(v[0]), big_endian);
    put(file, static_cast<std::uint8_t>(v[1]), big_endian);
    put(file, static_cast<std::int16_t>(v[2]), big_endian);
    put(file, static_cast<std::uint16_t>(v[3]), big_endian);
    put(file, static_cast<std::int32_t>(v[4]), big_endian);
    put(file, static_cast<std::uint32_t>(v[5]), big_endian);
    put(file, static_cast<float>(v[6]), big_endian);
    put(file, v[7], big_endian);
    put(file, static_cast<std::int8_t>(v[8]), big_endian);
    put(file, static_cast<std::uint8_t>(v[9]), big_endian);
    put(file, static_cast<std::int16_t>(v[10]), big_endian);
    put(file, static_cast<std::uint16_t>(v[11]), big_endian);
    put(file, static_cast<std::int32_t>(v[12]), big_endian);
    put(file, static_cast<std::uint32_t>(v[13]), big_endian);
    put(file, static_cast<float>(v[14]), big_endian);
    put(file, static_cast<float>(v[15]), big_endian);
    put(file, v[16], big_endian);
  }
  // The face: a list of 3 ints, never read.
  put(file, std::uint8_t(3), big_endian);
  for (const std::int32_t index : {0, 1, 0}) put(file, index, big_endian);
  return file;
}

std::string all_types_ascii() {
  return std::string("ply\r\nformat ascii 1.0\r\n") + kAllTypesHeader +
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
         "-100 250 -32000 65000 -2000000000 4000000000 0.5 1e30 -5 7 -7 9 -70000 70000 1.25 -3.5 1e-300\n"
         "\n"  // blank lines are not vertices
         "-101 251 -32001 65001 -2000000001 4000000001 1.5 2e30 -6 8 -8 10 -70001 70001 2.25 -4.5 1e-300\n"
         "3 0 1 0\n";
}

void check_all_types(const PlyCloud& cloud) {
  REQUIRE(cloud.size() == 2);
  REQUIRE(cloud.layout.fields.size() == 17);
  REQUIRE(cloud.layout.point_step == 1 + 1 + 2 + 2 + 4 + 4 + 4 + 8 + 1 + 1 + 2 + 2 + 4 + 4 + 4 + 4 + 8);
  REQUIRE(cloud.layout.fields[7].name == "g");
  REQUIRE(cloud.layout.fields[7].offset == 18);
  REQUIRE(cloud.layout.fields[7].datatype == std::uint8_t(travkit::PointFieldType::kFloat64));
  const travkit::PointCloud2View view = cloud.view();
  for (int i = 0; i < 2; ++i) {
    CAPTURE(i);
    const std::vector<double> expected = all_types_values(i);
    for (std::size_t k = 0; k < expected.size(); ++k) {
      CAPTURE(k);
      const float value = view.field(cloud.layout.fields[k].name).read(view.point_bytes(0, std::size_t(i)));
      REQUIRE(value == static_cast<float>(expected[k]));
    }
    REQUIRE(view.position(std::size_t(i)) == Eigen::Vector3f(1.25f + float(i), -3.5f - float(i), 0.5f + float(i)));
  }
}

}  // namespace

TEST_CASE("PLY: every property type, ascii and both binary orders", "[io][ply]") {
  SECTION("ascii") {
    const PlyCloud cloud = parse(all_types_ascii());
    REQUIRE(cloud.format == PlyFormat::kAscii);
    REQUIRE_FALSE(cloud.layout.is_bigendian);
    check_all_types(cloud);
  }
  SECTION("binary_little_endian") {
    const PlyCloud cloud = parse(all_types_binary(false));
    REQUIRE(cloud.format == PlyFormat::kBinaryLittleEndian);
    REQUIRE_FALSE(cloud.layout.is_bigendian);
    check_all_types(cloud);
  }
  SECTION("binary_big_endian") {
    const PlyCloud cloud = parse(all_types_binary(true));
    REQUIRE(cloud.format == PlyFormat::kBinaryBigEndian);
    REQUIRE(cloud.layout.is_bigendian);
    check_all_types(cloud);
  }
}

TEST_CASE("PLY: fixed-size elements before the vertices are skipped", "[io][ply]") {
  const std::string header_tail =
      " 1.0\nelement camera 2\nproperty float fx\nproperty uchar id\nelement empty 5\n"
      "element vertex 2\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
  std::string binary = "ply\nformat binary_little_endian" + header_tail;
  for (int camera = 0; camera < 2; ++camera) {
    put(binary, 525.0f, false);
    put(binary, std::uint8_t(camera), false);
  }
  for (const double v : {1.0, 2.0, 3.0, -1.0, -2.0, -3.0}) put(binary, v, false);
  const std::string ascii = "ply\nformat ascii" + header_tail + "525 0\n525 1\n1 2 3\n-1 -2 -3\n";
  for (const std::string& file : {binary, ascii}) {
    const PlyCloud cloud = parse(file);
    const travkit::PointCloud2View view = cloud.view();
    REQUIRE(view.is_double());
    REQUIRE(view.position(0) == Eigen::Vector3f(1.0f, 2.0f, 3.0f));
    REQUIRE(view.position(1) == Eigen::Vector3f(-1.0f, -2.0f, -3.0f));
  }
}

TEST_CASE("PLY: NaN and inf are data; stream and empty clouds", "[io][ply]") {
  const PlyCloud cloud = parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                               "property float z\nend_header\nnan inf -inf\n");
  const Eigen::Vector3f p = cloud.view().position(0);
  REQUIRE(std::isnan(p.x()));
  REQUIRE(p.y() == std::numeric_limits<float>::infinity());
  REQUIRE(p.z() == -std::numeric_limits<float>::infinity());

  std::istringstream stream(all_types_binary(true));
  check_all_types(travkit::io::read_ply(stream));
  const PlyCloud empty = parse("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                               "property float y\nproperty float z\nend_header\n");
  REQUIRE(empty.view().empty());
  // Without x, y, z the file is read, but has no view.
  const PlyCloud colours = parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty uchar red\nend_header\n7\n");
  REQUIRE(colours.size() == 1);
  REQUIRE_THROWS_WITH(colours.view(), Contains("fields x, y and z are required"));
  REQUIRE_THROWS_WITH(travkit::io::read_ply_file("/nonexistent/cloud.ply"), Contains("cannot open"));
}

TEST_CASE("PLY: malformed headers throw, naming the line", "[io][ply]") {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  REQUIRE_THROWS_WITH(parse(""), Contains("ends without an end_header"));
  REQUIRE_THROWS_WITH(parse("PLY\nformat ascii 1.0\n"), Contains("wrong magic"));
  REQUIRE_THROWS_WITH(parse("plyformat ascii 1.0\n"), Contains("wrong magic"));
  REQUIRE_THROWS_WITH(parse("ply\nelement vertex 1\n" + xyz + "end_header\n"),
                      Contains("line 2: 'element' before the format line"));
  REQUIRE_THROWS_WITH(parse("ply\nformat binary 1.0\n"), Contains("format 'binary'"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 2.0\n"), Contains("version 2.0, expected 1.0"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii\n"), Contains("format takes a name and a version"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nformat ascii 1.0\n"), Contains("line 3: a second format line"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nproperty float x\n"), Contains("line 3: property before any element"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\n"),
                      Contains("line 4: unknown property type 'half'"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty float\n"),
                      Contains("line 4: expected 'property <type> <name>'"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex -1\n"), Contains("element count '-1'"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "texture foo\n"),
                      Contains("line 7: unknown keyword 'texture'"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz), Contains("ends without an end_header"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "end_header"),
                      Contains("no newline before the data"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nend_header\n"),
                      Contains("no 'element vertex' line"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\nend_header\n"),
                      Contains("element vertex has no properties"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "element vertex 1\n" + xyz +
                            "end_header\n"),
                      Contains("'vertex' appears twice"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "property float x\nend_header\n"),
                      Contains("vertex property 'x' appears twice"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                            "property list uchar float normals\nend_header\n"),
                      Contains("vertex property 'normals' is a list"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nelement vertex 1\n" +
                            xyz + "end_header\n"),
                      Contains("element 'face' has list property 'v' and comes before 'vertex'"));
}

TEST_CASE("PLY: data that does not match the header throws", "[io][ply]") {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 2\n" + xyz + "end_header\n";
  REQUIRE_THROWS_WITH(parse(binary + std::string(23, '\0')),
                      Contains("expected 24 bytes of vertices (2 x 12) after 0 bytes of other elements, found 23"));
  REQUIRE_NOTHROW(parse(binary + std::string(24, '\0')));
  REQUIRE_THROWS_WITH(parse("ply\nformat binary_big_endian 1.0\nelement tag 4\nproperty int id\nelement vertex 1\n" +
                            xyz + "end_header\n" + std::string(12, '\0')),
                      Contains("element 'tag' (4 instances before the vertices) does not fit in the 12 data bytes"));
  REQUIRE_THROWS_WITH(parse("ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\n" + xyz +
                            "end_header\n"),
                      Contains("18446744073709551615 vertices of 12 bytes exceed the limit"));
  REQUIRE_THROWS_WITH(parse("ply\nformat binary_little_endian 1.0\nelement tag 18446744073709551615\nproperty int id\n"
                            "element vertex 1\n" + xyz + "end_header\n" + std::string(12, '\0')),
                      Contains("does not fit in the 12 data bytes"));

  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 2\n" + xyz + "end_header\n";
  REQUIRE_THROWS_WITH(parse(ascii + "1 2\n"), Contains("2 vertices of 3 values need more than the 4 bytes"));
  REQUIRE_THROWS_WITH(parse(ascii + "1 2 3\n            \n"),
                      Contains("ascii data truncated: element vertex declares 2 vertices, found 1"));
  REQUIRE_THROWS_WITH(parse(ascii + "1 2 3\n4 5 6 7\n"),
                      Contains("ascii line 9 (vertex 1): 4 values, the header declares 3 properties"));
  REQUIRE_THROWS_WITH(parse(ascii + "1 2 3\n4 5\n6\n"), Contains("line 9 (vertex 1): 2 values"));
  REQUIRE_THROWS_WITH(parse(ascii + "1 2 3\n4 y 6\n"),
                      Contains("line 9 (vertex 1): property 'y' value 'y' is not a number of its type"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty uchar red\nend_header\n256\n"),
                      Contains("property 'red' value '256' is not a number"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement vertex 1\nproperty int red\nend_header\n1.5\n"),
                      Contains("value '1.5'"));
  REQUIRE_THROWS_WITH(parse("ply\nformat ascii 1.0\nelement tag 3\nproperty int id\nelement vertex 1\n" + xyz +
                            "end_header\n1\n2\n"),
                      Contains("element 'tag' declares 3 lines, found 2"));
}
