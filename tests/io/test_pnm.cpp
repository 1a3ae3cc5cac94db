#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "travkit/io/pcd.hpp"
#include "travkit/io/pnm.hpp"

using Catch::Contains;
using travkit::io::GrayImage;

namespace {

const std::string kDataDir = TRAVKIT_TEST_DATA_DIR;

GrayImage parse(const std::string& bytes) {
  return travkit::io::parse_pnm(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::string written(const GrayImage& image, travkit::io::PgmEncoding encoding) {
  std::ostringstream out;
  travkit::io::write_pgm(out, image, encoding);
  return out.str();
}

}  // namespace

TEST_CASE("PNM: P2 ascii with comments", "[io][pnm]") {
  const GrayImage image = parse("P2\n# made by hand\n3 2 # width height\n# maxval next\n9\n0 1 2\n3 4\n9\n");
  REQUIRE(image.width == 3);
  REQUIRE(image.height == 2);
  REQUIRE(image.maxval == 9);
  REQUIRE(image.pixels == std::vector<std::uint16_t>{0, 1, 2, 3, 4, 9});
  REQUIRE(image.at(1, 0) == 3);  // row-major, top row first
}

TEST_CASE("PNM: P5 binary, 8-bit and 16-bit big-endian", "[io][pnm]") {
  const GrayImage gray8 = parse(std::string("P5 2 2 255\n") + std::string("\x00\x7f\x80\xff", 4));
  REQUIRE(gray8.pixels == std::vector<std::uint16_t>{0, 127, 128, 255});
  const GrayImage gray16 = parse(std::string("P5\n2 1\n65535\n") + std::string("\x01\x02\xff\x00", 4));
  REQUIRE(gray16.pixels == std::vector<std::uint16_t>{0x0102, 0xff00});
  REQUIRE(parse(std::string("P5 1 1 300\n") + std::string("\x01\x2c", 2)).pixels[0] == 300);
}

TEST_CASE("PNM: little-endian 16-bit P5 only when asked", "[io][pnm]") {
  using travkit::io::ByteOrder;
  const std::string file = std::string("P5\n2 1\n65535\n") + std::string("\x01\x02\xff\x00", 4);
  const auto bytes = reinterpret_cast<const std::uint8_t*>(file.data());
  REQUIRE(travkit::io::parse_pnm(bytes, file.size()).pixels == std::vector<std::uint16_t>{0x0102, 0xff00});
  REQUIRE(travkit::io::parse_pnm(bytes, file.size(), ByteOrder::kLittleEndian).pixels ==
          std::vector<std::uint16_t>{0x0201, 0x00ff});
  // maxval is checked against the value as the chosen order reads it.
  const std::string small = std::string("P5 1 1 1000\n") + std::string("\x03\x01", 2);  // LE 259, BE 769
  const auto small_bytes = reinterpret_cast<const std::uint8_t*>(small.data());
  REQUIRE(travkit::io::parse_pnm(small_bytes, small.size(), ByteOrder::kLittleEndian).pixels[0] == 259);
  REQUIRE(travkit::io::parse_pnm(small_bytes, small.size()).pixels[0] == 769);
  const std::string over = std::string("P5 1 1 1000\n") + std::string("\x01\x04", 2);  // LE 1025, BE 260
  REQUIRE_THROWS_WITH(travkit::io::parse_pnm(reinterpret_cast<const std::uint8_t*>(over.data()), over.size(),
                                             ByteOrder::kLittleEndian),
                      Contains("= 1025 exceeds maxval 1000"));
  // 8-bit and ascii images have no byte order.
  const std::string gray8 = std::string("P5 2 1 255\n") + std::string("\x01\x02", 2);
  REQUIRE(travkit::io::parse_pnm(reinterpret_cast<const std::uint8_t*>(gray8.data()), gray8.size(),
                                 ByteOrder::kLittleEndian)
              .pixels == std::vector<std::uint16_t>{1, 2});
  std::istringstream ascii("P2 2 1 65535\n258 65280\n");
  REQUIRE(travkit::io::read_pnm(ascii, ByteOrder::kLittleEndian).pixels == std::vector<std::uint16_t>{258, 65280});
}

TEST_CASE("PNM: write then read gives the same image", "[io][pnm]") {
  const auto encoding = GENERATE(travkit::io::PgmEncoding::kBinary, travkit::io::PgmEncoding::kAscii);
  const std::uint32_t maxval = GENERATE(1u, 255u, 256u, 65535u);
  GrayImage image;
  image.width = 13;  // more than one ascii line per row
  image.height = 3;
  image.maxval = maxval;
  for (std::uint32_t i = 0; i < 39; ++i) {
    image.pixels.push_back(static_cast<std::uint16_t>(i * 1237u % (maxval + 1)));
  }
  const std::string file = written(image, encoding);
  const GrayImage copy = parse(file);
  REQUIRE(copy.width == image.width);
  REQUIRE(copy.height == image.height);
  REQUIRE(copy.maxval == image.maxval);
  REQUIRE(copy.pixels == image.pixels);
  if (encoding == travkit::io::PgmEncoding::kAscii) {
    std::istringstream lines(file);
    for (std::string line; std::getline(lines, line);) REQUIRE(line.size() <= 70);
  }
}

TEST_CASE("PNM: malformed images throw", "[io][pnm]") {
  REQUIRE_THROWS_WITH(parse("GIF89a"), Contains("wrong magic"));
  REQUIRE_THROWS_WITH(parse(""), Contains("wrong magic"));
  REQUIRE_THROWS_WITH(parse("P6 1 1 255\nabc"), Contains("magic P6 is not supported"));
  REQUIRE_THROWS_WITH(parse("P53 2 255\n"), Contains("expected whitespace before the width"));
  REQUIRE_THROWS_WITH(parse("P5 2"), Contains("ends before the height"));
  REQUIRE_THROWS_WITH(parse("P5 2 x 255\n"), Contains("expected the height (a decimal number)"));
  REQUIRE_THROWS_WITH(parse("P5 0 2 255\n"), Contains("image size 0 x 2 has a zero side"));
  REQUIRE_THROWS_WITH(parse("P2 2 0 255\n"), Contains("has a zero side"));
  REQUIRE_THROWS_WITH(parse("P5 1 1 0\n\x00"), Contains("maxval 0 must be in 1..65535"));
  REQUIRE_THROWS_WITH(parse("P5 1 1 65536\n\x00\x00"), Contains("maxval 65536 must be in 1..65535"));
  REQUIRE_THROWS_WITH(parse("P5 99999999999 1 255\n"), Contains("width 99999999999 is too large"));
  REQUIRE_THROWS_WITH(parse("P5 4294967295 4294967295 255\n"), Contains("pixels exceed the limit"));
  REQUIRE_THROWS_WITH(parse("P5 2 2 255#\n\x01\x02\x03\x04"), Contains("expected whitespace after maxval"));
  REQUIRE_THROWS_WITH(parse("P5 3 3 255\nabc"),
                      Contains("P5 raster truncated") && Contains("3 bytes present"));
  REQUIRE_THROWS_WITH(parse("P5 2 2 65535\nabcdef"),
                      Contains("P5 raster truncated: expected 8 bytes (2 x 2 x 2), found 6"));
  REQUIRE_THROWS_WITH(parse("P2 2 2 9\n1 2 3        "),
                      Contains("P2 raster truncated: expected 4 samples") && Contains("found 3"));
  REQUIRE_THROWS_WITH(parse("P2 2 1 9\n1 x"), Contains("sample 1 'x' is not a number"));
  REQUIRE_THROWS_WITH(parse("P2 2 1 9\n1 10"), Contains("pixel (row 0, col 1) = 10 exceeds maxval 9"));
  REQUIRE_THROWS_WITH(parse("P5 1 1 100\n\xff"), Contains("= 255 exceeds maxval 100"));
}

TEST_CASE("PNM: write_pgm rejects inconsistent images", "[io][pnm]") {
  GrayImage image;
  image.width = 2;
  image.height = 1;
  image.maxval = 10;
  image.pixels = {1, 2};
  REQUIRE_NOTHROW(written(image, travkit::io::PgmEncoding::kBinary));
  GrayImage bad = image;
  bad.width = 0;
  REQUIRE_THROWS_WITH(written(bad, travkit::io::PgmEncoding::kBinary), Contains("has a zero side"));
  bad = image;
  bad.maxval = 70000;
  REQUIRE_THROWS_WITH(written(bad, travkit::io::PgmEncoding::kBinary), Contains("maxval 70000"));
  bad = image;
  bad.pixels.push_back(3);
  REQUIRE_THROWS_WITH(written(bad, travkit::io::PgmEncoding::kAscii), Contains("3 pixels for a 2 x 1 image"));
  bad = image;
  bad.pixels[1] = 11;
  REQUIRE_THROWS_WITH(written(bad, travkit::io::PgmEncoding::kAscii), Contains("= 11 exceeds maxval 10"));
}

TEST_CASE("PNM: Kinect depth image back-projects onto the Kinect cloud", "[io][pnm][data]") {
  const GrayImage depth = travkit::io::read_pnm_file(kDataDir + "/kinect_grabber_depth_mm.pgm");
  REQUIRE(depth.width == 640);
  REQUIRE(depth.height == 480);
  REQUIRE(depth.maxval == 65535);
  const travkit::io::PcdCloud cloud = travkit::io::read_pcd_file(kDataDir + "/kinect_grabber_frame.pcd");
  const travkit::PointCloud2View view = cloud.view();
  // Pinhole model of the grabber: fx = fy = 525, cx = 320, cy = 240, depth in mm.
  const float fx = 525.0f, fy = 525.0f, cx = 320.0f, cy = 240.0f;
  std::size_t with_depth = 0, matches = 0, cloud_valid = 0;
  for (std::uint32_t row = 0; row < depth.height; ++row) {
    for (std::uint32_t col = 0; col < depth.width; ++col) {
      const Eigen::Vector3f p = view.position(row, col);
      if (std::isfinite(p.z())) ++cloud_valid;
      if (depth.at(row, col) == 0) continue;  // no return
      ++with_depth;
      const float z = 0.001f * float(depth.at(row, col));
      const float x = (float(col) - cx) * z / fx;
      const float y = (float(row) - cy) * z / fy;
      if ((Eigen::Vector3f(x, y, z) - p).norm() < 0.003f) ++matches;
    }
  }
  REQUIRE(with_depth > 250000);
  REQUIRE(cloud_valid == with_depth);  // the cloud is NaN exactly where the image is 0
  REQUIRE(matches > with_depth * 99 / 100);

  // Read with the wrong byte order, every sample comes back swapped.
  const GrayImage swapped = travkit::io::read_pnm_file(kDataDir + "/kinect_grabber_depth_mm.pgm",
                                                       travkit::io::ByteOrder::kLittleEndian);
  REQUIRE(swapped.pixels.size() == depth.pixels.size());
  for (std::size_t i = 0; i < depth.pixels.size(); i += 97) {
    const std::uint16_t v = depth.pixels[i];
    REQUIRE(swapped.pixels[i] == static_cast<std::uint16_t>((v >> 8) | (v << 8)));
  }
}
