#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "travkit/io/pcd.hpp"

using Catch::Contains;
using travkit::io::PcdCloud;
using Bytes = std::vector<std::uint8_t>;

namespace {

PcdCloud parse(const std::string& text) {
  return travkit::io::parse_pcd(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

std::string xyz_header(int points, const std::string& data) {
  const std::string n = std::to_string(points);
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + n +
         "\nHEIGHT 1\nPOINTS " + n + "\nDATA " + data + "\n";
}

void append_le(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xffu);
}

// Literal-only LZF: valid input for any decoder, so fixtures need no encoder.
std::string lzf_literals(const Bytes& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t run = std::min<std::size_t>(32, raw.size() - i);
    out += static_cast<char>(run - 1);
    out.append(reinterpret_cast<const char*>(raw.data()) + i, run);
  }
  return out;
}

template <class T>
T load(const PcdCloud& c, std::size_t byte) {
  T v;
  std::memcpy(&v, c.data.data() + byte, sizeof(T));
  return v;
}

}  // namespace

TEST_CASE("PCD ascii: every type, COUNT > 1, nan and padding", "[io][pcd]") {
  const PcdCloud c = parse(
      "# ascii fixture\nVERSION 0.7\nFIELDS x y z i8 u16 i32 normal _ d\nSIZE 4 4 4 1 2 4 4 1 8\n"
      "TYPE F F F I U I F U F\nCOUNT 1 1 1 1 1 1 3 2 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\n"
      "POINTS 2\nDATA ascii\n"
      "1.5 -2 3e-1 -128 65535 -2147483648 0 0 1 7 7 0.125\n"
      "nan nan nan 127 0 2147483647 1 0 0 0 0 -1e300\n");
  REQUIRE(c.data_encoding == "ascii");
  REQUIRE(c.layout.point_step == 12 + 1 + 2 + 4 + 12 + 2 + 8);
  REQUIRE(c.layout.fields.size() == 8);  // the padding field "_" takes bytes but no entry
  REQUIRE(c.layout.fields[7].name == "d");
  REQUIRE(c.layout.fields[7].offset == 33);
  REQUIRE(c.viewpoint_pose().translation().isApprox(Eigen::Vector3f(1, 2, 3)));
  const travkit::PointCloud2View view = c.view();
  REQUIRE(view.position(0).isApprox(Eigen::Vector3f(1.5f, -2.0f, 0.3f)));
  REQUIRE(std::isnan(view.position(1).x()));
  REQUIRE(view.field("i8").read(view.point_bytes(0, 0)) == -128.0f);
  REQUIRE(view.field("u16").read(view.point_bytes(0, 0)) == 65535.0f);
  REQUIRE(load<std::int32_t>(c, 15) == -2147483647 - 1);
  REQUIRE(load<std::int32_t>(c, c.layout.point_step + 15) == 2147483647);
  REQUIRE(load<float>(c, 19 + 8) == 1.0f);  // third element of normal
  REQUIRE(load<double>(c, 33) == 0.125);
  REQUIRE(load<double>(c, c.layout.point_step + 33) == -1e300);
}

TEST_CASE("PCD ascii: malformed values throw", "[io][pcd]") {
  const PcdCloud spaced = parse(xyz_header(1, "ascii") + "  1\t2\r\n3\n\n");
  REQUIRE(spaced.view().position(0).z() == 3.0f);
  REQUIRE_THROWS_WITH(parse(xyz_header(2, "ascii") + "1 2 3\n4 5\n"),
                      Contains("ascii data truncated: expected 6 values") && Contains("found 5"));
  REQUIRE_THROWS_WITH(parse(xyz_header(1000, "ascii") + "1 2 3\n"),
                      Contains("expected 3000 values (POINTS 1000 x 3 per point) but only 6 bytes"));
  REQUIRE_THROWS_WITH(parse(xyz_header(1, "ascii") + "1 2 abc\n"),
                      Contains("point 0, field 'z': cannot read 'abc' as TYPE F SIZE 4"));
  REQUIRE_THROWS_WITH(parse(xyz_header(1, "ascii") + "1 2 3 4\n"), Contains("more values than"));
  REQUIRE_THROWS_WITH(parse(xyz_header(1, "ascii") + "1 2 1e39\n"), Contains("cannot read '1e39'"));
  REQUIRE_THROWS_WITH(parse(xyz_header(1, "ascii") + "1 2 +-5\n"), Contains("cannot read '+-5'"));
  REQUIRE_THROWS_WITH(parse(xyz_header(1, "ascii") + "1 2 +-inf\n"), Contains("cannot read '+-inf'"));
  // PCL writes packed colours of F4 rgb fields as subnormal floats: they must parse.
  const PcdCloud rgb_like = parse(xyz_header(1, "ascii") + "0 0 4.59177e-41\n");
  REQUIRE(rgb_like.view().position(0).z() > 0.0f);
  const std::string u8 =
      "FIELDS x y z u\nSIZE 4 4 4 1\nTYPE F F F U\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n";
  REQUIRE(parse(u8 + "0 0 0 255").data[12] == 255);
  REQUIRE_THROWS_WITH(parse(u8 + "0 0 0 256"), Contains("field 'u': cannot read '256' as TYPE U SIZE 1"));
  REQUIRE_THROWS_WITH(parse(u8 + "0 0 0 -1"), Contains("cannot read '-1'"));
  REQUIRE_THROWS_WITH(parse(u8 + "0 0 0 1.5"), Contains("cannot read '1.5'"));
}

TEST_CASE("PCD binary: raw copy, trailing bytes ignored, truncation reported", "[io][pcd]") {
  std::string file = xyz_header(2, "binary");
  const float xyz[6] = {1, 2, 3, 4, 5, 6};
  file.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const PcdCloud with_tail = parse(file + "tail");
  REQUIRE(with_tail.view().position(1).isApprox(Eigen::Vector3f(4, 5, 6)));
  REQUIRE_THROWS_WITH(
      parse(file.substr(0, file.size() - 4)),
      Contains("binary data truncated: expected 24 bytes (POINTS 2 x point_step 12), found 20"));
  const PcdCloud empty = parse(xyz_header(0, "binary"));
  REQUIRE(empty.view().empty());
}

TEST_CASE("PCD binary_compressed: fields stored one after another are interleaved", "[io][pcd]") {
  // x y z as F4 and a U2 ring for 3 points, stored field by field.
  const std::string header =
      "FIELDS x y z ring\nSIZE 4 4 4 2\nTYPE F F F U\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary_compressed\n";
  const float x[3] = {1, 2, 3}, y[3] = {10, 20, 30}, z[3] = {-1, -2, -3};
  const std::uint16_t ring[3] = {7, 8, 9};
  Bytes fields_first;
  for (const auto* block :
       {reinterpret_cast<const std::uint8_t*>(x), reinterpret_cast<const std::uint8_t*>(y),
        reinterpret_cast<const std::uint8_t*>(z)}) {
    fields_first.insert(fields_first.end(), block, block + 12);
  }
  fields_first.insert(fields_first.end(), reinterpret_cast<const std::uint8_t*>(ring),
                      reinterpret_cast<const std::uint8_t*>(ring) + 6);
  const std::string lzf = lzf_literals(fields_first);
  const auto file = [&](std::uint32_t compressed, std::uint32_t uncompressed, const std::string& payload) {
    std::string f = header;
    append_le(f, compressed);
    append_le(f, uncompressed);
    return f + payload;
  };
  const std::uint32_t lzf_size = static_cast<std::uint32_t>(lzf.size());
  const PcdCloud c = parse(file(lzf_size, 42, lzf));
  REQUIRE(c.layout.point_step == 14);
  const travkit::PointCloud2View view = c.view();
  for (std::size_t i = 0; i < 3; ++i) {
    REQUIRE(view.position(i).isApprox(Eigen::Vector3f(x[i], y[i], z[i])));
    REQUIRE(view.field("ring").read(view.point_bytes(0, i)) == float(ring[i]));
  }
  SECTION("malformed compressed data") {
    REQUIRE_THROWS_WITH(parse(header + "abc"), Contains("the 8-byte size header is missing (found 3 bytes)"));
    REQUIRE_THROWS_WITH(
        parse(file(lzf_size, 40, lzf)),
        Contains("declared uncompressed size 40 bytes differs from POINTS 3 x point_step 14 = 42"));
    REQUIRE_THROWS_WITH(parse(file(lzf_size, 0xffffffffu, lzf)), Contains("exceeds the limit of 1073741824"));
    REQUIRE_THROWS_WITH(
        parse(file(lzf_size + 5, 42, lzf)),
        Contains("truncated: expected " + std::to_string(lzf_size + 5) + " compressed bytes"));
    REQUIRE_THROWS_WITH(parse(file(0, 42, "")),
                        Contains("0 compressed bytes cannot expand to the declared 42"));
    const std::string short_lzf = lzf.substr(0, lzf.size() - 3);
    REQUIRE_THROWS_WITH(parse(file(lzf_size - 3, 42, short_lzf)), Contains("LZF: literal run"));
    const std::string fewer = lzf_literals(Bytes(fields_first.begin(), fields_first.end() - 2));
    REQUIRE_THROWS_WITH(parse(file(static_cast<std::uint32_t>(fewer.size()), 42, fewer)),
                        Contains("decompressed size mismatch: LZF data expands to 40 bytes, header says 42"));
    REQUIRE_THROWS_WITH(parse(file(2, 42, std::string("\x20\x05", 2))), Contains("offset before start"));
  }
}
