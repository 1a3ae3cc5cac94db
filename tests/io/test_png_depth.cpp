// PNG depth images (io/png_depth.hpp); a target of its own because the
// reader links libpng (travkit::png). The images are written here with
// libpng's writer, so every case knows its exact samples.
#include <png.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "travkit/io/png_depth.hpp"

using Catch::Contains;
using travkit::io::GrayImage;

namespace {

const std::string kDataDir = TRAVKIT_TEST_DATA_DIR;

struct PngSpec {
  std::uint32_t width = 7;
  std::uint32_t height = 5;
  int bit_depth = 16;
  int color_type = PNG_COLOR_TYPE_GRAY;
  bool interlaced = false;
  bool gamma_chunk = false;  ///< a gAMA chunk, which must not change the samples
};

void append_to_vector(png_structp png, png_bytep data, std::size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

/// Encodes prepared rows; no object with a destructor lives in this frame,
/// which libpng leaves by longjmp on an error.
bool encode_png(const PngSpec& spec, png_bytepp rows, std::vector<std::uint8_t>* out) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, append_to_vector, nullptr);
  png_set_IHDR(png, info, spec.width, spec.height, spec.bit_depth, spec.color_type,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE) {
    png_color palette[2] = {{0, 0, 0}, {255, 255, 255}};
    png_set_PLTE(png, info, palette, 2);
  }
  if (spec.gamma_chunk) png_set_gAMA(png, info, 1.0 / 2.2);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

/// A PNG of `samples` (row-major, one per channel); 16-bit samples are
/// stored most significant byte first, as PNG requires, and sub-byte
/// samples packed from the high bits.
std::vector<std::uint8_t> make_png(const PngSpec& spec, const std::vector<std::uint16_t>& samples) {
  const int channels = spec.color_type == PNG_COLOR_TYPE_RGB         ? 3
                       : spec.color_type == PNG_COLOR_TYPE_RGB_ALPHA ? 4
                       : spec.color_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                                      : 1;
  const std::size_t per_row = std::size_t(spec.width) * std::size_t(channels);
  const std::size_t row_bytes = (per_row * std::size_t(spec.bit_depth) + 7) / 8;
  std::vector<png_byte> raster(row_bytes * spec.height, 0);
  for (std::size_t r = 0; r < spec.height; ++r) {
    for (std::size_t k = 0; k < per_row; ++k) {
      const std::uint16_t v = samples[r * per_row + k];
      png_byte* row = raster.data() + r * row_bytes;
      if (spec.bit_depth == 16) {
        row[2 * k] = static_cast<png_byte>(v >> 8);
        row[2 * k + 1] = static_cast<png_byte>(v & 0xff);
      } else {
        const std::size_t bit = k * std::size_t(spec.bit_depth);
        const int shift = 8 - spec.bit_depth - int(bit % 8);
        row[bit / 8] = static_cast<png_byte>(row[bit / 8] | (v << shift));
      }
    }
  }
  std::vector<png_bytep> rows(spec.height);
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = raster.data() + r * row_bytes;
  std::vector<std::uint8_t> file;
  REQUIRE(encode_png(spec, rows.data(), &file));
  return file;
}

std::vector<std::uint16_t> test_samples(const PngSpec& spec, std::size_t channels = 1) {
  const std::uint32_t maxval = (1u << spec.bit_depth) - 1;
  std::vector<std::uint16_t> samples;
  for (std::size_t i = 0; i < std::size_t(spec.width) * spec.height * channels; ++i) {
    samples.push_back(static_cast<std::uint16_t>((258u + i * 1237u) % (maxval + 1)));
  }
  return samples;
}

GrayImage parse(const std::vector<std::uint8_t>& file) {
  return travkit::io::parse_png_depth(file.data(), file.size());
}

/// The PNG CRC-32 (ISO 3309, reflected polynomial 0xEDB88320) of `bytes`.
std::uint32_t png_crc(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const std::uint8_t b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void put_chunk(std::vector<std::uint8_t>& file, const std::vector<std::uint8_t>& type_and_data) {
  put_be32(file, static_cast<std::uint32_t>(type_and_data.size() - 4));
  file.insert(file.end(), type_and_data.begin(), type_and_data.end());
  put_be32(file, png_crc(type_and_data));
}

/// A signature and an IHDR chunk with valid CRCs, then (with_idat) the
/// start of a 2-byte IDAT chunk, where libpng's header read stops.
std::vector<std::uint8_t> header_only_png(std::uint32_t width, std::uint32_t height, std::uint8_t bit_depth,
                                          bool with_idat = true) {
  std::vector<std::uint8_t> file{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr{'I', 'H', 'D', 'R'};
  put_be32(ihdr, width);
  put_be32(ihdr, height);
  ihdr.insert(ihdr.end(), {bit_depth, 0, 0, 0, 0});
  put_chunk(file, ihdr);
  if (with_idat) put_chunk(file, {'I', 'D', 'A', 'T', 0x78, 0x9c});
  return file;
}

}  // namespace

TEST_CASE("PNG depth: 16-bit grey round trip, samples big-endian and never gamma-corrected", "[io][png]") {
  PngSpec spec;
  spec.interlaced = GENERATE(false, true);
  spec.gamma_chunk = GENERATE(false, true);
  const std::vector<std::uint16_t> samples = test_samples(spec);
  const GrayImage image = parse(make_png(spec, samples));
  REQUIRE(image.width == 7);
  REQUIRE(image.height == 5);
  REQUIRE(image.maxval == 65535);
  REQUIRE(image.pixels == samples);
  REQUIRE(image.at(0, 0) == 0x0102);  // stored 01 02: 258, not the byte-swapped 513
}

TEST_CASE("PNG depth: 8-bit and sub-byte grey keep their values", "[io][png]") {
  PngSpec spec;
  spec.bit_depth = GENERATE(1, 2, 4, 8);
  spec.width = 13;  // rows that do not end on a byte boundary below 8 bits
  spec.interlaced = GENERATE(false, true);
  const std::vector<std::uint16_t> samples = test_samples(spec);
  const GrayImage image = parse(make_png(spec, samples));
  REQUIRE(image.maxval == (1u << spec.bit_depth) - 1);
  REQUIRE(image.pixels == samples);
}

TEST_CASE("PNG depth: colour, palette and grey-with-alpha images are refused", "[io][png]") {
  PngSpec spec;
  spec.bit_depth = 8;
  spec.color_type = PNG_COLOR_TYPE_RGB;
  REQUIRE_THROWS_WITH(parse(make_png(spec, test_samples(spec, 3))),
                      Contains("colour type 2 (RGB colour) is not a depth image"));
  spec.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  REQUIRE_THROWS_WITH(parse(make_png(spec, test_samples(spec, 4))), Contains("colour type 6 (RGBA colour)"));
  spec.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
  REQUIRE_THROWS_WITH(parse(make_png(spec, test_samples(spec, 2))), Contains("colour type 4 (grey with alpha)"));
  spec.color_type = PNG_COLOR_TYPE_PALETTE;
  spec.bit_depth = 1;
  REQUIRE_THROWS_WITH(parse(make_png(spec, test_samples(spec))), Contains("colour type 3 (palette)"));
}

TEST_CASE("PNG depth: malformed files throw, never read out of bounds", "[io][png]") {
  PngSpec spec;
  spec.width = 31;
  spec.height = 9;
  const std::vector<std::uint8_t> file = make_png(spec, test_samples(spec));
  REQUIRE_NOTHROW(parse(file));
  // Every truncation: an exact-size copy, so a sanitizer build catches any over-read.
  for (std::size_t size = 0; size < file.size(); ++size) {
    CAPTURE(size);
    const std::vector<std::uint8_t> cut(file.begin(), file.begin() + std::ptrdiff_t(size));
    REQUIRE_THROWS_AS(parse(cut), travkit::Error);
  }
  REQUIRE_THROWS_WITH(parse(std::vector<std::uint8_t>(file.begin(), file.begin() + 7)), Contains("wrong signature"));
  REQUIRE_THROWS_WITH(parse(std::vector<std::uint8_t>(file.begin(), file.end() - 30)), Contains("truncated"));
  REQUIRE_THROWS_WITH(parse({'P', '5', ' ', '1', ' ', '1', ' ', '2', '5', '5', '\n', 0}), Contains("wrong signature"));

  std::vector<std::uint8_t> bad_crc = file;
  bad_crc[29] ^= 1;  // the first byte of IHDR's CRC
  REQUIRE_THROWS_WITH(parse(bad_crc), Contains("PNG header: ") && Contains("CRC error"));
  std::vector<std::uint8_t> bad_data = file;
  bad_data[bad_data.size() - 20] ^= 0x55;  // inside the deflate stream or its checksum
  REQUIRE_THROWS_AS(parse(bad_data), travkit::Error);

  // Only the signature of a valid file: nothing past `size` is read.
  REQUIRE_THROWS_WITH(travkit::io::parse_png_depth(header_only_png(1, 1, 16).data(), 8),
                      Contains("PNG header: ") && Contains("truncated"));
  REQUIRE_THROWS_WITH(parse(header_only_png(20000, 20000, 16)),
                      Contains("20000 x 20000 pixels exceed the limit of 268435456"));
  REQUIRE_THROWS_WITH(parse(header_only_png(8000, 8000, 16)),
                      Contains("(128000000 bytes) cannot come from a file of 47 bytes"));
  REQUIRE_THROWS_WITH(parse(header_only_png(0, 5, 16)), Contains("PNG header: Invalid IHDR data") && Contains("Image width is zero"));
  REQUIRE_THROWS_WITH(parse(header_only_png(5, 5, 12)), Contains("PNG header: Invalid IHDR data") && Contains("Invalid bit depth"));
  REQUIRE_THROWS_WITH(parse(header_only_png(5, 5, 16, false)), Contains("PNG header: ") && Contains("truncated"));
  REQUIRE_THROWS_WITH(parse(header_only_png(5, 5, 16)), Contains("PNG data: "));
}

TEST_CASE("PNG depth: streams, files and metres", "[io][png]") {
  PngSpec spec;
  const std::vector<std::uint16_t> samples = test_samples(spec);
  const std::vector<std::uint8_t> file = make_png(spec, samples);
  std::istringstream stream(std::string(file.begin(), file.end()));
  REQUIRE(travkit::io::read_png_depth(stream).pixels == samples);
  REQUIRE_THROWS_WITH(travkit::io::read_png_depth_file("/nonexistent/depth.png"), Contains("cannot open"));
  REQUIRE_THROWS_WITH(travkit::io::read_png_depth_file(kDataDir + "/kinect_grabber_depth_mm.pgm"),
                      Contains("kinect_grabber_depth_mm.pgm': PNG: wrong signature"));

  const std::vector<float> mm = travkit::io::depth_image_metres(parse(file), 0.001f);
  REQUIRE(mm.size() == samples.size());
  for (std::size_t i = 0; i < mm.size(); ++i) REQUIRE(mm[i] == float(samples[i]) * 0.001f);
  GrayImage tum;
  tum.width = 3;
  tum.height = 1;
  tum.maxval = 65535;
  tum.pixels = {0, 5000, 65535};
  REQUIRE(travkit::io::depth_image_metres(tum, 1.0f / 5000.0f) == std::vector<float>{0.0f, 5000.0f * (1.0f / 5000.0f), 65535.0f * (1.0f / 5000.0f)});
  for (const float bad : {0.0f, -0.001f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    REQUIRE_THROWS_WITH(travkit::io::depth_image_metres(tum, bad), Contains("must be finite and > 0"));
  }
  tum.pixels.pop_back();
  REQUIRE_THROWS_WITH(travkit::io::depth_image_metres(tum, 0.001f), Contains("2 pixels for a 3 x 1 image"));
}

TEST_CASE("PNG depth: the Kinect v2 stairs frame", "[io][png][data]") {
  const GrayImage depth = travkit::io::read_png_depth_file(kDataDir + "/kinect2_stairs_frontal_depth.png");
  REQUIRE(depth.width == 512);
  REQUIRE(depth.height == 424);
  REQUIRE(depth.maxval == 65535);
  // Expected figures from an independent decode: python3 with zlib alone
  // (concatenate the IDAT chunks, inflate, undo the per-row filters 0-4 by
  // hand, read each sample as a big-endian uint16).
  std::size_t non_zero = 0;
  std::uint64_t sum = 0;
  std::uint16_t min_non_zero = 65535, max = 0;
  for (const std::uint16_t v : depth.pixels) {
    sum += v;
    if (v == 0) continue;
    ++non_zero;
    min_non_zero = std::min(min_non_zero, v);
    max = std::max(max, v);
  }
  REQUIRE(non_zero == 192325);  // of 217,088 pixels: 88.6 %
  REQUIRE(sum == 231128500);
  REQUIRE(min_non_zero == 502);  // [mm]: 0.50 m to 4.5 m, the Kinect v2's range
  REQUIRE(max == 4500);
  REQUIRE(depth.at(0, 0) == 0);
  REQUIRE(depth.at(0, 4) == 0);
  REQUIRE(depth.at(0, 5) == 2329);  // the first pixel with a return
  REQUIRE(depth.at(100, 100) == 3448);
  REQUIRE(depth.at(200, 50) == 989);
  REQUIRE(depth.at(212, 256) == 917);
  REQUIRE(depth.at(300, 400) == 842);
  REQUIRE(depth.at(423, 511) == 606);
  const std::vector<float> metres = travkit::io::depth_image_metres(depth, 0.001f);
  REQUIRE(metres[212 * 512 + 256] == Approx(0.917f));
}
