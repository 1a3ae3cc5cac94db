#include "travkit/core/pointcloud2_view.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

using travkit::PointCloud2Layout;
using travkit::PointCloud2View;
using travkit::PointField;
using Catch::Contains;

namespace {

constexpr std::uint8_t kU8 = 2, kU16 = 4, kU32 = 6, kF32 = 7, kF64 = 8;

// The layout of the real VLP-16 PCD in tests/data: 32-byte points with
// x y z (F4) intensity return_type (U1) channel (U2) azimuth elevation
// distance (F4) time_stamp (U4).
PointCloud2Layout vlp16_layout(std::uint32_t width) {
  PointCloud2Layout layout;
  layout.width = width;
  layout.height = 1;
  layout.point_step = 32;
  layout.row_step = 32 * width;
  layout.fields = {{"x", 0, kF32, 1},         {"y", 4, kF32, 1},          {"z", 8, kF32, 1},
                   {"intensity", 12, kU8, 1}, {"return_type", 13, kU8, 1}, {"channel", 14, kU16, 1},
                   {"azimuth", 16, kF32, 1},  {"elevation", 20, kF32, 1},  {"distance", 24, kF32, 1},
                   {"time_stamp", 28, kU32, 1}};
  return layout;
}

template <class T>
void put(std::vector<std::uint8_t>& bytes, std::size_t at, T value, bool big_endian = false) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (big_endian) std::reverse(raw, raw + sizeof(T));
  std::memcpy(bytes.data() + at, raw, sizeof(T));
}

std::vector<std::uint8_t> vlp16_bytes(std::uint32_t width) {
  std::vector<std::uint8_t> bytes(32 * width);
  for (std::uint32_t i = 0; i < width; ++i) {
    const std::size_t base = 32 * std::size_t(i);
    put(bytes, base + 0, 1.0f + float(i));
    put(bytes, base + 4, -2.0f * float(i));
    put(bytes, base + 8, 0.5f);
    bytes[base + 12] = static_cast<std::uint8_t>(10 + i);
    put(bytes, base + 14, static_cast<std::uint16_t>(i % 16));
  }
  return bytes;
}

}  // namespace

TEST_CASE("PointCloud2View reads the VLP-16 PCD layout", "[core][pointcloud2]") {
  const auto layout = vlp16_layout(20);
  const auto bytes = vlp16_bytes(20);
  const PointCloud2View view(layout, bytes.data(), bytes.size());
  REQUIRE(view.size() == 20);
  REQUIRE_FALSE(view.is_organized());
  CHECK(view.position(3) == Eigen::Vector3f(4.0f, -6.0f, 0.5f));
  CHECK(view.at(19) == Eigen::Vector3f(20.0f, -38.0f, 0.5f));
  CHECK_THROWS_AS(view.at(20), std::out_of_range);

  const auto intensity = view.field("intensity");
  const auto channel = view.field("channel");
  CHECK(intensity.read(view.point_bytes(0, 5)) == 15.0f);
  CHECK(channel.read(view.point_bytes(0, 17)) == 1.0f);
  CHECK_THROWS_WITH(view.field("ring"), Contains("no field named 'ring'"));

  std::size_t visited = 0;
  travkit::for_each_point(view, [&](std::size_t i, float x, float y, float z) {
    REQUIRE(x == 1.0f + float(i));
    REQUIRE(y == -2.0f * float(i));
    REQUIRE(z == 0.5f);
    ++visited;
  });
  CHECK(visited == 20);
}

TEST_CASE("PointCloud2View reads unaligned, double and big-endian fields", "[core][pointcloud2]") {
  SECTION("float32 at odd offsets") {
    PointCloud2Layout layout;
    layout.width = 3;
    layout.point_step = 13;
    layout.row_step = 39;
    layout.fields = {{"x", 1, kF32, 1}, {"y", 5, kF32, 1}, {"z", 9, kF32, 1}};
    std::vector<std::uint8_t> bytes(39, 0xEE);
    for (std::size_t i = 0; i < 3; ++i) {
      put(bytes, 13 * i + 1, float(i));
      put(bytes, 13 * i + 5, float(i) + 0.25f);
      put(bytes, 13 * i + 9, -float(i));
    }
    const PointCloud2View view(layout, bytes.data(), bytes.size());
    CHECK(view.position(2) == Eigen::Vector3f(2.0f, 2.25f, -2.0f));
  }
  SECTION("float64") {
    PointCloud2Layout layout;
    layout.width = 2;
    layout.point_step = 24;
    layout.row_step = 48;
    layout.fields = {{"x", 0, kF64, 1}, {"y", 8, kF64, 1}, {"z", 16, kF64, 1}};
    std::vector<std::uint8_t> bytes(48);
    put(bytes, 24, 1.5);
    put(bytes, 32, 2.5);
    put(bytes, 40, -3.5);
    const PointCloud2View view(layout, bytes.data(), bytes.size());
    CHECK(view.is_double());
    CHECK(view.position(1) == Eigen::Vector3f(1.5f, 2.5f, -3.5f));
  }
  SECTION("big-endian buffers are byte-swapped") {
    PointCloud2Layout layout;
    layout.width = 1;
    layout.point_step = 14;
    layout.row_step = 14;
    layout.is_bigendian = true;
    layout.fields = {{"x", 0, kF32, 1}, {"y", 4, kF32, 1}, {"z", 8, kF32, 1}, {"ring", 12, kU16, 1}};
    std::vector<std::uint8_t> bytes(14);
    put(bytes, 0, 3.0f, true);
    put(bytes, 4, -1.0f, true);
    put(bytes, 8, 0.75f, true);
    put(bytes, 12, std::uint16_t{513}, true);
    const PointCloud2View view(layout, bytes.data(), bytes.size());
    CHECK(view.position(0) == Eigen::Vector3f(3.0f, -1.0f, 0.75f));
    CHECK(view.field("ring").read(view.point_bytes(0, 0)) == 513.0f);
    travkit::for_each_point(view, [](std::size_t, float x, float, float z) {
      CHECK(x == 3.0f);
      CHECK(z == 0.75f);
    });
  }
}

TEST_CASE("PointCloud2View keeps rows and columns of organized clouds with padded rows", "[core][pointcloud2]") {
  PointCloud2Layout layout;
  layout.width = 4;
  layout.height = 3;
  layout.point_step = 16;
  layout.row_step = 80;  // 16 bytes of padding per row
  layout.fields = {{"x", 0, kF32, 1}, {"y", 4, kF32, 1}, {"z", 8, kF32, 1}};
  std::vector<std::uint8_t> bytes(240);
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 4; ++c) {
      put(bytes, r * 80 + c * 16, float(r));
      put(bytes, r * 80 + c * 16 + 4, float(c));
      put(bytes, r * 80 + c * 16 + 8, 1.0f);
    }
  }
  const PointCloud2View view(layout, bytes.data(), bytes.size());
  REQUIRE(view.is_organized());
  REQUIRE(view.size() == 12);
  CHECK(view.position(2, 3) == Eigen::Vector3f(2, 3, 1));
  CHECK(view.position(9) == Eigen::Vector3f(2, 1, 1));
  std::vector<Eigen::Vector3f> seen;
  view.for_each([&](std::size_t, float x, float y, float z) { seen.emplace_back(x, y, z); });
  REQUIRE(seen.size() == 12);
  CHECK(seen[7] == Eigen::Vector3f(1, 3, 1));
}

TEST_CASE("an empty cloud with a valid layout is a valid empty view", "[core][pointcloud2]") {
  auto layout = vlp16_layout(0);
  const PointCloud2View view(layout, nullptr, 0);
  CHECK(view.empty());
  std::size_t visited = 0;
  view.for_each([&](std::size_t, float, float, float) { ++visited; });
  CHECK(visited == 0);
}

TEST_CASE("an empty cloud of width 0 and height 2^32 - 1 returns at once", "[core][pointcloud2][fuzz]") {
  // Found by fuzz_pointcloud2_view: width 0 makes any height a valid layout
  // (row_step 0 needs no byte), and for_each walked all 4 billion empty rows.
  auto layout = vlp16_layout(0);
  layout.row_step = 0;
  layout.height = 0xFFFFFFFFu;
  const std::vector<std::uint8_t> bytes(48, 0);
  const PointCloud2View view(layout, bytes.data(), bytes.size());
  CHECK(view.empty());
  std::size_t visited = 0;
  view.for_each([&](std::size_t, float, float, float) { ++visited; });
  CHECK(visited == 0);
}

TEST_CASE("PointCloud2View rejects every malformed layout before reading", "[core][pointcloud2]") {
  auto layout = vlp16_layout(10);
  auto bytes = vlp16_bytes(10);
  auto make = [&] { return PointCloud2View(layout, bytes.data(), bytes.size()); };
  REQUIRE_NOTHROW(make());

  SECTION("buffer shorter than row_step * height") {
    bytes.resize(bytes.size() - 1);
    REQUIRE_THROWS_WITH(make(), Contains("row_step * height = 320 bytes but the buffer holds 319"));
  }
  SECTION("row_step smaller than point_step * width") {
    layout.row_step = 300;
    REQUIRE_THROWS_WITH(make(), Contains("point_step * width = 320 exceeds row_step = 300"));
  }
  SECTION("field past the end of a point") {
    layout.fields[9].offset = 30;
    REQUIRE_THROWS_WITH(make(), Contains("field 'time_stamp' ends at byte 34 but point_step is 32"));
  }
  SECTION("field count past the end of a point") {
    layout.fields[6].count = 5;
    REQUIRE_THROWS_WITH(make(), Contains("field 'azimuth' ends at byte 36"));
  }
  SECTION("missing z") {
    layout.fields.erase(layout.fields.begin() + 2);
    REQUIRE_THROWS_WITH(make(), Contains("fields x, y and z are required; missing z"));
  }
  SECTION("unknown datatype") {
    layout.fields[3].datatype = 9;
    REQUIRE_THROWS_WITH(make(), Contains("field 'intensity' has datatype 9, allowed 1 (INT8) to 8 (FLOAT64)"));
  }
  SECTION("integer coordinates") {
    for (int k = 0; k < 3; ++k) layout.fields[std::size_t(k)].datatype = kU32;
    REQUIRE_THROWS_WITH(make(), Contains("x, y, z have datatype 6, allowed 7 (FLOAT32) or 8 (FLOAT64)"));
  }
  SECTION("mixed coordinate datatypes") {
    layout.fields[1].datatype = kF64;
    layout.fields[1].offset = 16;
    REQUIRE_THROWS_WITH(make(), Contains("must share one datatype"));
  }
  SECTION("zero count") {
    layout.fields[0].count = 0;
    REQUIRE_THROWS_WITH(make(), Contains("field 'x' has count 0"));
  }
  SECTION("duplicate field") {
    layout.fields.push_back({"y", 16, kF32, 1});
    REQUIRE_THROWS_WITH(make(), Contains("field 'y' appears twice"));
  }
  SECTION("null data") {
    REQUIRE_THROWS_WITH(PointCloud2View(layout, nullptr, bytes.size()), Contains("data is null"));
  }
  SECTION("sizes whose product overflows 32 bits") {
    layout.width = 0x10000000u;
    layout.row_step = 0xFFFFFFFFu;
    layout.height = 0xFFFFFFFFu;
    REQUIRE_THROWS_AS(make(), travkit::Error);
  }
  SECTION("errors derive from std::invalid_argument") {
    layout.fields.clear();
    REQUIRE_THROWS_AS(make(), std::invalid_argument);
  }
}
