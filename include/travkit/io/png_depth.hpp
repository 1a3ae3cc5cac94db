#pragma once
// Greyscale PNG depth images (the format of most RGB-D datasets) read with
// libpng's classic API into a GrayImage, samples exactly as stored: no
// gamma, no scaling to 8 bits. 16-bit PNG samples are big-endian.
//
// Needs libpng: link travkit::png (find_package(travkit COMPONENTS png)).
// The umbrella io.hpp does not include this header.
//
// libpng reports errors by longjmp, which would skip the destructors of any
// C++ object in the frames it crosses. So the only frames it can cross are
// the two small setjmp functions below and libpng's callbacks, none of
// which owns an object with a destructor; travkit::Error is thrown only
// after they have returned.
#include <png.h>

#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <istream>
#include <string>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/io/depth_metres.hpp"
#include "travkit/io/detail/bytes.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/io/pnm.hpp"

namespace travkit::io {

/// Deflate expands a byte into at most 1032 bytes (zlib's documented
/// ceiling), so a PNG of N bytes cannot hold more than 1032 * N bytes of
/// samples; a header that claims more belongs to a truncated file, and is
/// refused before the sample buffer is allocated.
inline constexpr std::uint64_t kMaxDeflateExpansion = 1032;

namespace detail {

/// What libpng's callbacks share with the reader: plain data only.
struct PngSource {
  const std::uint8_t* bytes = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char message[160] = {};  ///< libpng's error message
  char warning[160] = {};  ///< libpng's last warning, which often says why the error came
};

inline void png_read_memory(png_structp png, png_bytep out, std::size_t length) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (length > source->size - source->pos) png_error(png, "the file ends inside a chunk (truncated)");
  std::memcpy(out, source->bytes + source->pos, length);
  source->pos += length;
}

[[noreturn]] inline void png_on_error(png_structp png, png_const_charp message) {
  auto* source = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(source->message, sizeof(source->message), "%s", message);
  png_longjmp(png, 1);
}

// A warning alone (a bad ancillary chunk, which libpng skips) is no
// failure, and a header never prints: it is kept for the error message.
inline void png_on_warning(png_structp png, png_const_charp message) {
  auto* source = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(source->warning, sizeof(source->warning), "%s", message);
}

/// The read and info structs, destroyed however the read ends.
struct PngReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngReadStructs() = default;
  PngReadStructs(const PngReadStructs&) = delete;
  PngReadStructs& operator=(const PngReadStructs&) = delete;
  ~PngReadStructs() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

struct PngHeader {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
  std::size_t row_bytes = 0;
};

/// Reads the chunks up to the first IDAT and sets the transforms: one byte
/// per sample below 8 bits (values kept), passes of interlaced images merged.
/// False when libpng failed; its message is in the PngSource.
inline bool png_read_header(png_structp png, png_infop info, PngHeader& header) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, &header.width, &header.height, &header.bit_depth, &header.color_type, nullptr, nullptr,
               nullptr);
  png_set_packing(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  header.row_bytes = png_get_rowbytes(png, info);
  return true;
}

/// Decodes every row into `rows` and reads the chunks up to IEND.
inline bool png_read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);  // checks the chunks after the samples; keeps none
  return true;
}

[[noreturn]] inline void throw_png_error(const char* stage, const PngSource& source) {
  if (source.warning[0] == '\0') travkit::detail::throw_error(stage, source.message);
  travkit::detail::throw_error(stage, source.message, " (after libpng's warning: ", source.warning, ")");
}

inline const char* png_color_type_name(int color_type) noexcept {
  switch (color_type) {
    case PNG_COLOR_TYPE_RGB: return "RGB colour";
    case PNG_COLOR_TYPE_RGB_ALPHA: return "RGBA colour";
    case PNG_COLOR_TYPE_PALETTE: return "palette";
    case PNG_COLOR_TYPE_GRAY_ALPHA: return "grey with alpha";
    default: return "unknown";
  }
}

}  // namespace detail

/// Parses a greyscale PNG held in memory: bit depth 16 (maxval 65535), 8
/// (255) or 1, 2, 4 (2^depth - 1), interlaced or not. Samples are the
/// stored integers; depth_image_metres() turns them into metres.
/// \throw travkit::Error for a missing PNG signature, a colour, palette or
///        grey-with-alpha image, width * height over kMaxPnmPixels, more
///        sample bytes than the file can hold (kMaxDeflateExpansion),
///        truncated or corrupt data, or any error libpng reports (its
///        message is included).
[[nodiscard]] inline GrayImage parse_png_depth(const std::uint8_t* bytes, std::size_t size) {
  using travkit::detail::throw_error;
  constexpr std::size_t kSignatureBytes = 8;
  if (size < kSignatureBytes || png_sig_cmp(bytes, 0, kSignatureBytes) != 0) {
    throw_error("PNG: wrong signature: not a PNG file (", size, " bytes)");
  }
  detail::PngSource source;
  source.bytes = bytes;
  source.size = size;
  detail::PngReadStructs structs;
  structs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, detail::png_on_error, detail::png_on_warning);
  if (structs.png == nullptr) throw_error("PNG: libpng could not create a read struct (version ", PNG_LIBPNG_VER_STRING, ")");
  structs.info = png_create_info_struct(structs.png);
  if (structs.info == nullptr) throw_error("PNG: libpng could not create an info struct");
  png_set_read_fn(structs.png, &source, detail::png_read_memory);

  detail::PngHeader header;
  if (!detail::png_read_header(structs.png, structs.info, header)) detail::throw_png_error("PNG header: ", source);
  if (header.color_type != PNG_COLOR_TYPE_GRAY) {
    throw_error("PNG: colour type ", header.color_type, " (", detail::png_color_type_name(header.color_type),
                ") is not a depth image; only greyscale PNGs without alpha are read");
  }
  const auto pixels = detail::checked_mul(header.width, header.height, kMaxPnmPixels);
  if (!pixels) {
    throw_error("PNG header: ", header.width, " x ", header.height, " pixels exceed the limit of ", kMaxPnmPixels);
  }
  const std::size_t bytes_per_sample = header.bit_depth == 16 ? 2 : 1;
  if (header.row_bytes != std::size_t(header.width) * bytes_per_sample) {
    throw_error("PNG: libpng gives rows of ", header.row_bytes, " bytes for ", header.width, " samples of ",
                header.bit_depth, " bits");
  }
  const std::uint64_t sample_bytes = *pixels * bytes_per_sample;
  if (sample_bytes / kMaxDeflateExpansion > size) {
    throw_error("PNG: ", header.width, " x ", header.height, " samples of ", header.bit_depth, " bits (", sample_bytes,
                " bytes) cannot come from a file of ", size, " bytes: it is truncated");
  }

  std::vector<png_byte> raster(static_cast<std::size_t>(sample_bytes));
  std::vector<png_bytep> rows(header.height);
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = raster.data() + r * header.row_bytes;
  if (!detail::png_read_rows(structs.png, rows.data())) detail::throw_png_error("PNG data: ", source);

  GrayImage image;
  image.width = header.width;
  image.height = header.height;
  image.maxval = (std::uint32_t(1) << header.bit_depth) - 1;
  image.pixels.resize(static_cast<std::size_t>(*pixels));
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const unsigned value = bytes_per_sample == 1 ? raster[i] : (unsigned(raster[2 * i]) << 8) | raster[2 * i + 1];
    image.pixels[i] = static_cast<std::uint16_t>(value);
  }
  return image;
}

/// Reads a PNG from the rest of `in` (open it in binary mode).
/// \throw travkit::Error as parse_png_depth, or when the stream cannot be read.
[[nodiscard]] inline GrayImage read_png_depth(std::istream& in) {
  const std::vector<std::uint8_t> bytes = detail::read_stream(in, "PNG");
  return parse_png_depth(bytes.data(), bytes.size());
}

/// \throw travkit::Error as parse_png_depth, the message led by the path,
///        or naming the path it cannot open.
[[nodiscard]] inline GrayImage read_png_depth_file(const std::string& path) {
  const std::vector<std::uint8_t> bytes = detail::read_file(path, "PNG");
  try {
    return parse_png_depth(bytes.data(), bytes.size());
  } catch (const Error& error) {
    travkit::detail::throw_error("'", path, "': ", error.what());
  }
}

}  // namespace travkit::io
