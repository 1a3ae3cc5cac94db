#include "png_writer.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include <png.h>

namespace travkit_examples {

void write_png(const std::string& path, const travkit::viz::RgbImage& image) {
  if (image.width() <= 0 || image.height() <= 0) throw std::runtime_error("write_png: empty image for " + path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw std::runtime_error("write_png: cannot open " + path);

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png == nullptr ? nullptr : png_create_info_struct(png);
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("write_png: libpng could not start");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height()));
  const auto stride = static_cast<std::size_t>(image.width()) * 3;
  // libpng only reads the rows; its API takes non-const pointers.
  auto* first = const_cast<png_bytep>(image.bytes().data());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = first + r * stride;

  // libpng reports errors by longjmp back here.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("write_png: libpng failed writing " + path);
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()), static_cast<png_uint_32>(image.height()), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

}  // namespace travkit_examples
