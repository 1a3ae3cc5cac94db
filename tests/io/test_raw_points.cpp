#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "travkit/io/raw_points.hpp"

using Catch::Contains;
using travkit::PointFieldType;
using travkit::io::ByteOrder;
using travkit::io::RawLayout;
using travkit::io::parse_raw_layout;

namespace {

/// Appends `value` in the given byte order.
template <class T>
void put(std::vector<std::uint8_t>& out, T value, ByteOrder order = ByteOrder::kLittleEndian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // the test host is little-endian (checked below)
  if (order == ByteOrder::kBigEndian) std::reverse(raw, raw + sizeof(T));
  out.insert(out.end(), raw, raw + sizeof(T));
}

bool host_is_little_endian() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

/// Five float32 per point, KITTI-with-ring style: x, y, z, intensity, ring.
std::vector<std::uint8_t> five_float_records(std::size_t points) {
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < points; ++i) {
    const float f = float(i);
    for (const float v : {0.5f * f, -0.25f * f, 1.0f + f, 100.0f + f, float(i % 16)}) put(bytes, v);
  }
  return bytes;
}

std::string temp_path(const char* name) { return std::string(P_tmpdir) + "/travkit_test_" + name; }

}  // namespace

TEST_CASE("raw points: layout specs", "[io][raw_points]") {
  REQUIRE(host_is_little_endian());
  const RawLayout five = parse_raw_layout("x,y,z,i,ring");
  REQUIRE(five.record_size == 20);
  REQUIRE(five.fields.size() == 5);
  REQUIRE(five.fields[4].name == "ring");
  REQUIRE(five.fields[4].offset == 16);
  REQUIRE(five.fields[4].type == PointFieldType::kFloat32);
  REQUIRE(five.byte_order == ByteOrder::kLittleEndian);

  const RawLayout padded = parse_raw_layout(" x:f4, y:f4 ,z:f4,_:4,ring:u2");
  REQUIRE(padded.record_size == 18);
  REQUIRE(padded.fields.size() == 4);  // padding gets no field
  REQUIRE(padded.fields[2].name == "z");
  REQUIRE(padded.fields[3].offset == 16);
  REQUIRE(padded.fields[3].type == PointFieldType::kUInt16);

  const RawLayout strided = parse_raw_layout("x,y,z", 32, ByteOrder::kBigEndian);
  REQUIRE(strided.record_size == 32);
  REQUIRE(strided.byte_order == ByteOrder::kBigEndian);

  const RawLayout all = parse_raw_layout("x:f8,y:float64,z:f8,a:i1,b:u1,c:i2,d:u2,e:i4,f:u4,g:f4,h:int8,k:uint32");
  const std::vector<PointFieldType> types{
      PointFieldType::kFloat64, PointFieldType::kFloat64, PointFieldType::kFloat64, PointFieldType::kInt8,
      PointFieldType::kUInt8,   PointFieldType::kInt16,   PointFieldType::kUInt16,  PointFieldType::kInt32,
      PointFieldType::kUInt32,  PointFieldType::kFloat32, PointFieldType::kInt8,    PointFieldType::kUInt32};
  const std::vector<std::uint32_t> offsets{0, 8, 16, 24, 25, 26, 28, 30, 34, 38, 42, 43};
  REQUIRE(all.fields.size() == types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    CAPTURE(i);
    REQUIRE(all.fields[i].type == types[i]);
    REQUIRE(all.fields[i].offset == offsets[i]);
  }
  REQUIRE(all.record_size == 47);
}

TEST_CASE("raw points: bad layouts throw, naming the field", "[io][raw_points]") {
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,i"), Contains("no field 'z'"));
  REQUIRE_THROWS_WITH(parse_raw_layout("i,y,z"), Contains("no field 'x'"));
  REQUIRE_THROWS_WITH(parse_raw_layout(""), Contains("empty field name"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,,y,z"), Contains("empty field name"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,"), Contains("empty field name"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,i:f2"), Contains("field 'i' has type 'f2'"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,i:"), Contains("empty type after ':'"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,_"), Contains("padding '_' needs a byte count"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,_:0"), Contains("needs a byte count >= 1"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,_:x"), Contains("needs a byte count"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,x"), Contains("field 'x' appears twice"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x:i4,y:i4,z:i4"), Contains("must all be float32 or all float64"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x:f4,y:f8,z:f4"), Contains("'y' has type code 8"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,i", 12), Contains("record_size 12 bytes is smaller than the 16"));
  REQUIRE_THROWS_WITH(parse_raw_layout("x,y,z,_:4294967295"), Contains("records over 4 GiB"));

  RawLayout layout = parse_raw_layout("x,y,z");
  layout.record_size = 0;
  REQUIRE_THROWS_WITH(travkit::io::validate_raw_layout(layout), Contains("record_size is 0 bytes"));
  layout.record_size = 10;
  REQUIRE_THROWS_WITH(travkit::io::validate_raw_layout(layout), Contains("field 'z' ends at byte 12 but the record is 10"));
  layout.record_size = 16;
  layout.fields.push_back({"ring", 10, PointFieldType::kUInt16});
  REQUIRE_THROWS_WITH(travkit::io::validate_raw_layout(layout),
                      Contains("fields 'z' (byte 8) and 'ring' (byte 10) overlap"));
  layout.fields.back() = {"", 12, PointFieldType::kUInt16};
  REQUIRE_THROWS_WITH(travkit::io::validate_raw_layout(layout), Contains("field 3 has no name"));
  layout.fields.back() = {"ring", 12, static_cast<PointFieldType>(9)};
  REQUIRE_THROWS_WITH(travkit::io::validate_raw_layout(layout), Contains("unknown type code 9"));
}

TEST_CASE("raw points: a file size that is not a multiple of the record is refused", "[io][raw_points]") {
  const std::vector<std::uint8_t> bytes = five_float_records(3);  // 60 bytes
  const RawLayout sixteen = parse_raw_layout("x,y,z,i");
  REQUIRE_THROWS_WITH(travkit::io::parse_raw_points(bytes.data(), bytes.size(), sixteen),
                      Contains("60 bytes is not a multiple of the 16-byte record (3 records and 12 bytes left over)"));
  const RawLayout twenty = parse_raw_layout("x,y,z,i,ring");
  REQUIRE_THROWS_WITH(travkit::io::parse_raw_points(bytes.data(), bytes.size() - 1, twenty),
                      Contains("59 bytes is not a multiple of the 20-byte record"));
  REQUIRE_THROWS_WITH(travkit::io::raw_points_layout(twenty, std::uint64_t(20) << 28),
                      Contains("exceed the 4294967295 bytes"));
  // No bytes is no points, not an error.
  const travkit::io::RawPointCloud empty = travkit::io::parse_raw_points(bytes.data(), 0, twenty);
  REQUIRE(empty.size() == 0);
  REQUIRE(empty.view().empty());
}

TEST_CASE("raw points: a 5-float .bin file written here reads back (x, y, z, i, ring)", "[io][raw_points]") {
  const std::size_t points = 1000;
  const std::vector<std::uint8_t> bytes = five_float_records(points);
  const std::string path = temp_path("five_float.bin");
  {
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }
  const travkit::io::RawPointCloud cloud = travkit::io::read_raw_points_file(path, parse_raw_layout("x,y,z,i,ring"));
  REQUIRE(cloud.size() == points);
  const travkit::PointCloud2View view = cloud.view();
  REQUIRE(view.size() == points);
  REQUIRE_FALSE(view.is_organized());
  const travkit::FieldAccessor intensity = view.field("i");
  const travkit::FieldAccessor ring = view.field("ring");
  for (std::size_t i = 0; i < points; ++i) {
    const Eigen::Vector3f p = view.position(i);
    REQUIRE(p.x() == 0.5f * float(i));
    REQUIRE(p.y() == -0.25f * float(i));
    REQUIRE(p.z() == 1.0f + float(i));
    REQUIRE(intensity.read(view.point_bytes(0, i)) == 100.0f + float(i));
    REQUIRE(ring.read(view.point_bytes(0, i)) == float(i % 16));
  }
  // The same file under a 16-byte layout would give 1250 wrong points; with
  // 1000 x 20 = 20000 bytes that is a multiple of 16 too, so only the stated
  // layout can tell, and a stride of 24 is refused.
  REQUIRE(travkit::io::read_raw_points_file(path, parse_raw_layout("x,y,z,i")).size() == 1250);
  REQUIRE_THROWS_WITH(travkit::io::read_raw_points_file(path, parse_raw_layout("x,y,z,i", 24)),
                      Contains(path) && Contains("20000 bytes is not a multiple of the 24-byte record"));
  std::ifstream stream(path, std::ios::binary);
  REQUIRE(travkit::io::read_raw_points(stream, parse_raw_layout("x,y,z,i,ring")).data == bytes);
  std::remove(path.c_str());
  REQUIRE_THROWS_WITH(travkit::io::read_raw_points_file(path, parse_raw_layout("x,y,z")), Contains("cannot open"));
}

TEST_CASE("raw points: every type in both byte orders", "[io][raw_points]") {
  const ByteOrder order = GENERATE(ByteOrder::kLittleEndian, ByteOrder::kBigEndian);
  const bool wide = GENERATE(false, true);
  const RawLayout layout =
      parse_raw_layout(wide ? "x:f8,y:f8,z:f8,a:i1,b:u1,c:i2,d:u2,e:i4,f:u4,g:f4,_:3"
                            : "x,y,z,a:i1,b:u1,c:i2,d:u2,e:i4,f:u4,g:f8,_:3",
                       0, order);
  std::vector<std::uint8_t> bytes;
  for (int point = 0; point < 3; ++point) {
    const double k = point + 1;
    if (wide) {
      put(bytes, 1.5 * k, order);
      put(bytes, -2.25 * k, order);
      put(bytes, 4096.0 * k, order);
    } else {
      put(bytes, float(1.5 * k), order);
      put(bytes, float(-2.25 * k), order);
      put(bytes, float(4096.0 * k), order);
    }
    put(bytes, std::int8_t(-100 * point / 2), order);
    put(bytes, std::uint8_t(200 + point), order);
    put(bytes, std::int16_t(-30000 + point), order);
    put(bytes, std::uint16_t(60000 + point), order);
    put(bytes, std::int32_t(-2000000 - point), order);
    put(bytes, std::uint32_t(4000000 + point), order);
    if (wide) {
      put(bytes, float(0.125 * k), order);
    } else {
      put(bytes, 0.125 * k, order);
    }
    bytes.insert(bytes.end(), 3, 0xAB);  // padding
  }
  REQUIRE(bytes.size() == 3 * std::size_t(layout.record_size));
  // In place: the view reads the caller's bytes, no copy.
  const travkit::PointCloud2Layout cloud = travkit::io::raw_points_layout(layout, bytes.size());
  const travkit::PointCloud2View view(cloud, bytes.data(), bytes.size());
  REQUIRE(view.point_bytes(0, 0) == bytes.data());
  REQUIRE(view.is_double() == wide);
  for (std::size_t point = 0; point < 3; ++point) {
    CAPTURE(point);
    const float k = float(point + 1);
    const std::uint8_t* p = view.point_bytes(0, point);
    REQUIRE(view.position(point) == Eigen::Vector3f(1.5f * k, -2.25f * k, 4096.0f * k));
    REQUIRE(view.field("a").read(p) == float(-100 * int(point) / 2));
    REQUIRE(view.field("b").read(p) == float(200 + point));
    REQUIRE(view.field("c").read(p) == float(-30000 + int(point)));
    REQUIRE(view.field("d").read(p) == float(60000 + point));
    REQUIRE(view.field("e").read(p) == float(-2000000 - int(point)));
    REQUIRE(view.field("f").read(p) == float(4000000 + point));
    REQUIRE(view.field("g").read(p) == 0.125f * k);
  }
}

TEST_CASE("raw points: NaN and inf coordinates are data", "[io][raw_points]") {
  std::vector<std::uint8_t> bytes;
  put(bytes, std::numeric_limits<float>::quiet_NaN());
  put(bytes, std::numeric_limits<float>::infinity());
  put(bytes, -std::numeric_limits<float>::infinity());
  const travkit::io::RawPointCloud cloud = travkit::io::parse_raw_points(bytes.data(), bytes.size(), parse_raw_layout("x,y,z"));
  const Eigen::Vector3f p = cloud.view().position(0);
  REQUIRE(std::isnan(p.x()));
  REQUIRE(p.y() == std::numeric_limits<float>::infinity());
  REQUIRE(p.z() == -std::numeric_limits<float>::infinity());
}
