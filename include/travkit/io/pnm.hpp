#pragma once
// Greyscale netpbm images (PGM): P5 binary and P2 ascii, 8-bit (maxval
// <= 255) and 16-bit (maxval <= 65535) samples, as depth cameras and ROS
// map_server maps store them. 16-bit P5 samples are big-endian by the
// netpbm rule; some recorders dump little-endian memory behind a P5
// header instead, which the reader takes only when told (ByteOrder).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/io/byte_order.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/detail/parse.hpp"

namespace travkit::io {

/// Caps width * height so a corrupt header cannot make the reader allocate
/// more than 512 MiB of samples.
inline constexpr std::uint64_t kMaxPnmPixels = std::uint64_t(1) << 28;

/// A greyscale image with up to 16-bit samples.
struct GrayImage {
  std::uint32_t width = 0;            ///< [px] columns
  std::uint32_t height = 0;           ///< [px] rows
  std::uint32_t maxval = 255;         ///< largest sample value, 1 to 65535
  std::vector<std::uint16_t> pixels;  ///< row-major, top row first, each <= maxval

  /// Precondition: row < height, col < width.
  [[nodiscard]] std::uint16_t at(std::uint32_t row, std::uint32_t col) const noexcept {
    return pixels[std::size_t(row) * width + col];
  }
};

namespace detail {

/// The next header number after at least one whitespace byte or comment.
inline std::uint32_t pnm_header_number(const std::uint8_t* bytes, std::size_t size, std::size_t& pos,
                                       const char* what) {
  using travkit::detail::throw_error;
  const std::size_t before = pos;
  while (pos < size && (is_space(char(bytes[pos])) || bytes[pos] == '#')) {
    if (bytes[pos] != '#') {
      ++pos;
      continue;
    }
    while (pos < size && bytes[pos] != '\n' && bytes[pos] != '\r') ++pos;
  }
  if (pos == size) throw_error("PNM header: ends before the ", what);
  if (pos == before) throw_error("PNM header: expected whitespace before the ", what, " at byte ", pos);
  const std::size_t start = pos;
  while (pos < size && bytes[pos] >= '0' && bytes[pos] <= '9') ++pos;
  const std::string_view digits(reinterpret_cast<const char*>(bytes) + start, pos - start);
  if (digits.empty()) throw_error("PNM header: expected the ", what, " (a decimal number) at byte ", start);
  const auto value = parse_number<std::uint32_t>(digits);
  if (!value) throw_error("PNM header: ", what, " ", digits, " is too large");
  return *value;
}

inline void check_pnm_sample(const GrayImage& image, std::size_t index, std::uint32_t value) {
  if (value > image.maxval) {
    travkit::detail::throw_error("PNM: pixel (row ", index / image.width, ", col ", index % image.width,
                                 ") = ", value, " exceeds maxval ", image.maxval);
  }
}

inline void decode_pgm_binary(const std::uint8_t* raster, std::size_t size, GrayImage& image,
                              ByteOrder order) {
  const std::size_t bytes_per_sample = image.maxval < 256 ? 1 : 2;
  const std::size_t expected = image.pixels.size() * bytes_per_sample;
  if (size < expected) {
    travkit::detail::throw_error("PNM P5 raster truncated: expected ", expected, " bytes (", image.width,
                                 " x ", image.height, " x ", bytes_per_sample, "), found ", size);
  }
  // Netpbm stores 16-bit samples most significant byte first; kLittleEndian
  // reads the swapped files some recorders write.
  const std::size_t high = order == ByteOrder::kBigEndian ? 0 : 1;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const std::uint32_t value = bytes_per_sample == 1
                                    ? raster[i]
                                    : (std::uint32_t(raster[2 * i + high]) << 8) | raster[2 * i + 1 - high];
    check_pnm_sample(image, i, value);
    image.pixels[i] = static_cast<std::uint16_t>(value);
  }
}

inline void decode_pgm_ascii(const std::uint8_t* raster, std::size_t size, GrayImage& image) {
  WordScanner scanner(raster, size);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const std::string_view word = scanner.next();
    if (word.empty()) {
      travkit::detail::throw_error("PNM P2 raster truncated: expected ", image.pixels.size(), " samples (",
                                   image.width, " x ", image.height, "), found ", i);
    }
    const auto value = parse_number<std::uint16_t>(word);
    if (!value) {
      travkit::detail::throw_error("PNM P2 raster: sample ", i, " '", word, "' is not a number in 0..65535");
    }
    check_pnm_sample(image, i, *value);
    image.pixels[i] = *value;
  }
}

}  // namespace detail

/// Parses a P5 or P2 image held in memory. Bytes after the raster are ignored.
/// \param order byte order of 16-bit P5 samples (maxval > 255): big-endian
///        is the standard; 8-bit and P2 images do not depend on it.
/// \throw travkit::Error for another magic (P1, P3, P4, P6, P7 included), a
///        zero width or height, maxval 0 or > 65535, width * height over
///        kMaxPnmPixels, a truncated raster, or a sample above maxval.
[[nodiscard]] inline GrayImage parse_pnm(const std::uint8_t* bytes, std::size_t size,
                                         ByteOrder order = ByteOrder::kBigEndian) {
  using travkit::detail::throw_error;
  if (size < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5')) {
    const bool other_pnm = size >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '7';
    if (other_pnm) {
      throw_error("PNM: magic P", char(bytes[1]),
                  " is not supported; only greyscale P2 (ascii) and P5 (binary) are read");
    }
    throw_error("PNM: wrong magic: not a PGM file (the first two bytes must be P2 or P5)");
  }
  const bool binary = bytes[1] == '5';
  std::size_t pos = 2;
  GrayImage image;
  image.width = detail::pnm_header_number(bytes, size, pos, "width");
  image.height = detail::pnm_header_number(bytes, size, pos, "height");
  image.maxval = detail::pnm_header_number(bytes, size, pos, "maxval");
  if (image.width == 0 || image.height == 0) {
    throw_error("PNM header: image size ", image.width, " x ", image.height, " has a zero side");
  }
  if (image.maxval == 0 || image.maxval > 65535) {
    throw_error("PNM header: maxval ", image.maxval, " must be in 1..65535");
  }
  const auto pixels = detail::checked_mul(image.width, image.height, kMaxPnmPixels);
  if (!pixels) {
    throw_error("PNM header: ", image.width, " x ", image.height, " pixels exceed the limit of ",
                kMaxPnmPixels);
  }
  // Exactly one whitespace byte separates maxval from a binary raster.
  if (pos < size && !detail::is_space(char(bytes[pos]))) {
    throw_error("PNM header: expected whitespace after maxval at byte ", pos);
  }
  if (pos < size) ++pos;
  const std::size_t raster_size = size - pos;
  // Each sample takes at least one byte, which bounds the allocation by the input size.
  if (*pixels > raster_size) {
    throw_error("PNM ", binary ? "P5" : "P2", " raster truncated: ", image.width, " x ", image.height,
                " samples need more than the ", raster_size, " bytes present");
  }
  image.pixels.resize(static_cast<std::size_t>(*pixels));
  if (binary) {
    detail::decode_pgm_binary(bytes + pos, raster_size, image, order);
  } else {
    detail::decode_pgm_ascii(bytes + pos, raster_size, image);
  }
  return image;
}

/// \throw travkit::Error as parse_pnm, or when the stream cannot be read.
[[nodiscard]] inline GrayImage read_pnm(std::istream& in, ByteOrder order = ByteOrder::kBigEndian) {
  const std::vector<std::uint8_t> bytes = detail::read_stream(in, "PNM");
  return parse_pnm(bytes.data(), bytes.size(), order);
}

/// \throw travkit::Error as parse_pnm, or naming the path it cannot open.
[[nodiscard]] inline GrayImage read_pnm_file(const std::string& path, ByteOrder order = ByteOrder::kBigEndian) {
  const std::vector<std::uint8_t> bytes = detail::read_file(path, "PNM");
  return parse_pnm(bytes.data(), bytes.size(), order);
}

/// How write_pgm stores samples.
enum class PgmEncoding { kBinary, kAscii };

/// Writes a P5 (binary, 16-bit samples big-endian when maxval > 255) or P2
/// (ascii, lines of at most 70 characters as netpbm asks) image.
/// \throw travkit::Error when the size is zero, maxval is outside 1..65535,
///        the pixel count is not width * height, a sample exceeds maxval, or
///        the stream fails.
inline void write_pgm(std::ostream& out, const GrayImage& image,
                      PgmEncoding encoding = PgmEncoding::kBinary) {
  using travkit::detail::throw_error;
  if (image.width == 0 || image.height == 0) {
    throw_error("write_pgm: image size ", image.width, " x ", image.height, " has a zero side");
  }
  if (image.maxval == 0 || image.maxval > 65535) {
    throw_error("write_pgm: maxval ", image.maxval, " must be in 1..65535");
  }
  if (image.pixels.size() != std::uint64_t(image.width) * image.height) {
    throw_error("write_pgm: ", image.pixels.size(), " pixels for a ", image.width, " x ", image.height,
                " image");
  }
  for (std::size_t i = 0; i < image.pixels.size(); ++i) detail::check_pnm_sample(image, i, image.pixels[i]);
  const bool ascii = encoding == PgmEncoding::kAscii;
  out << (ascii ? "P2\n" : "P5\n") << image.width << ' ' << image.height << '\n' << image.maxval << '\n';
  if (ascii) {
    constexpr std::size_t kSamplesPerLine = 11;  // 11 * "65535 " = 66 characters
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const bool line_end = (i + 1) % image.width == 0 || (i + 1) % kSamplesPerLine == 0;
      out << image.pixels[i] << (line_end ? '\n' : ' ');
    }
  } else {
    const std::size_t bytes_per_sample = image.maxval < 256 ? 1 : 2;
    std::vector<std::uint8_t> raster(image.pixels.size() * bytes_per_sample);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const std::uint16_t v = image.pixels[i];
      if (bytes_per_sample == 1) {
        raster[i] = static_cast<std::uint8_t>(v);
      } else {
        raster[2 * i] = static_cast<std::uint8_t>(v >> 8);
        raster[2 * i + 1] = static_cast<std::uint8_t>(v & 0xffu);
      }
    }
    out.write(reinterpret_cast<const char*>(raster.data()), static_cast<std::streamsize>(raster.size()));
  }
  detail::check_written(out, "write_pgm");
}

/// \throw travkit::Error as write_pgm, or naming the path it cannot create.
inline void write_pgm_file(const std::string& path, const GrayImage& image,
                           PgmEncoding encoding = PgmEncoding::kBinary) {
  std::ofstream file(path, std::ios::binary);
  if (!file) travkit::detail::throw_error("write_pgm: cannot create '", path, "'");
  write_pgm(file, image, encoding);
}

}  // namespace travkit::io
