#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "travkit/io/pcd.hpp"
#include "travkit/io/pcd_write.hpp"

using Catch::Contains;
using travkit::PointCloud2Layout;
using travkit::io::PcdCloud;

namespace {

const std::string kDataDir = TRAVKIT_TEST_DATA_DIR;

PcdCloud write_and_read(const PointCloud2Layout& layout, const std::vector<std::uint8_t>& data,
                        const std::array<float, 7>& viewpoint = travkit::io::kIdentityViewpoint) {
  std::stringstream file;
  travkit::io::write_pcd_binary(file, layout, data.data(), data.size(), viewpoint);
  return travkit::io::read_pcd(file);
}

void require_same_fields(const PointCloud2Layout& a, const PointCloud2Layout& b) {
  REQUIRE(a.fields.size() == b.fields.size());
  for (std::size_t i = 0; i < a.fields.size(); ++i) {
    REQUIRE(a.fields[i].name == b.fields[i].name);
    REQUIRE(a.fields[i].offset == b.fields[i].offset);
    REQUIRE(a.fields[i].datatype == b.fields[i].datatype);
    REQUIRE(a.fields[i].count == b.fields[i].count);
  }
}

}  // namespace

TEST_CASE("PCD write: real clouds round-trip byte for byte", "[io][pcd][data]") {
  const char* file = GENERATE("vlp16_indoor_room.pcd", "kinect_grabber_frame.pcd");
  CAPTURE(file);
  const PcdCloud original = travkit::io::read_pcd_file(kDataDir + "/" + file);
  const PcdCloud copy = write_and_read(original.layout, original.data, original.viewpoint);
  REQUIRE(copy.data_encoding == "binary");
  REQUIRE(copy.layout.width == original.layout.width);
  REQUIRE(copy.layout.height == original.layout.height);
  REQUIRE(copy.layout.point_step == original.layout.point_step);
  require_same_fields(copy.layout, original.layout);
  REQUIRE(copy.data == original.data);  // NaNs included: the bytes are compared, not the values
  REQUIRE(copy.viewpoint == original.viewpoint);
}

TEST_CASE("PCD write: padding, row gaps and big-endian input are packed little-endian", "[io][pcd]") {
  // Two rows of one point each: x y z big-endian F4, 4 bytes of padding, a
  // big-endian U2 ring, then 6 bytes between rows.
  PointCloud2Layout layout;
  layout.width = 1;
  layout.height = 2;
  layout.is_bigendian = true;
  layout.point_step = 18;
  layout.row_step = 24;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"ring", 16, 4, 1}};
  std::vector<std::uint8_t> data(48, 0xee);
  const auto put_be_float = [&data](std::size_t at, float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    for (std::size_t b = 0; b < 4; ++b) data[at + b] = static_cast<std::uint8_t>(bits >> (24 - 8 * b));
  };
  for (std::size_t row = 0; row < 2; ++row) {
    for (std::size_t k = 0; k < 3; ++k) put_be_float(row * 24 + 4 * k, float(10 * row + k));
    data[row * 24 + 16] = 0x01;
    data[row * 24 + 17] = static_cast<std::uint8_t>(row);  // ring 256 + row
  }
  const PcdCloud copy = write_and_read(layout, data);
  REQUIRE(copy.layout.point_step == 14);
  REQUIRE(copy.layout.fields[3].offset == 12);
  REQUIRE_FALSE(copy.layout.is_bigendian);
  const travkit::PointCloud2View view = copy.view();
  REQUIRE(view.position(0, 0).isApprox(Eigen::Vector3f(0, 1, 2)));
  REQUIRE(view.position(1, 0).isApprox(Eigen::Vector3f(10, 11, 12)));
  REQUIRE(view.field("ring").read(view.point_bytes(1, 0)) == 257.0f);
}

TEST_CASE("PCD write: xyz clouds of any travkit cloud type", "[io][pcd]") {
  const std::vector<Eigen::Vector3f> points{{0.1f, -2.5f, 3.0f}, {1e-3f, 4e3f, -0.0f}, {7, 8, 9}};
  std::stringstream file;
  travkit::io::write_pcd_binary_xyz(file, points);
  REQUIRE(file.str().find("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n") !=
          std::string::npos);
  const PcdCloud cloud = travkit::io::read_pcd(file);
  const travkit::PointCloud2View view = cloud.view();
  REQUIRE(view.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) REQUIRE(view.position(i) == points[i]);
}

TEST_CASE("PCD write: the viewpoint survives exactly", "[io][pcd]") {
  const std::array<float, 7> viewpoint{0.1f, -2.0f, 1.0f / 3.0f, 0.5f, 0.5f, -0.5f, 0.5f};
  PointCloud2Layout layout;
  layout.width = 0;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  layout.point_step = 12;
  REQUIRE(write_and_read(layout, {}, viewpoint).viewpoint == viewpoint);
}

TEST_CASE("PCD write: layouts that cannot be written throw", "[io][pcd]") {
  PointCloud2Layout layout;
  layout.width = 2;
  layout.point_step = 12;
  layout.row_step = 24;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  std::vector<std::uint8_t> data(24);
  std::ostringstream out;
  const auto write = [&](const PointCloud2Layout& l) {
    travkit::io::write_pcd_binary(out, l, data.data(), data.size());
  };
  REQUIRE_NOTHROW(write(layout));
  PointCloud2Layout bad = layout;
  bad.fields.clear();
  REQUIRE_THROWS_WITH(write(bad), Contains("no fields"));
  bad = layout;
  bad.fields[1].name = "y 2";
  REQUIRE_THROWS_WITH(write(bad), Contains("field name 'y 2' is empty or contains whitespace"));
  bad = layout;
  bad.fields[1].datatype = 9;
  REQUIRE_THROWS_WITH(write(bad), Contains("field 'y' has datatype 9"));
  bad = layout;
  bad.fields[2].count = 2;
  REQUIRE_THROWS_WITH(write(bad), Contains("field 'z' ends past point_step 12"));
  bad = layout;
  bad.fields[2].name = "x";
  REQUIRE_THROWS_WITH(write(bad), Contains("field 'x' appears twice"));
  bad = layout;
  bad.row_step = 20;
  REQUIRE_THROWS_WITH(write(bad), Contains("point_step * width exceeds row_step"));
  bad = layout;
  bad.width = 100000000;  // with HEIGHT 0 no data is needed, but the row is over the reader's cap
  bad.row_step = 1200000000;
  bad.height = 0;
  REQUIRE_THROWS_WITH(write(bad), Contains("the packed points would exceed 1073741824 bytes"));
  bad = layout;
  bad.height = 2;
  REQUIRE_THROWS_WITH(write(bad), Contains("row_step * height = 48 bytes but the buffer holds 24"));
}
