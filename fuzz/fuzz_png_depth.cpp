// The PNG depth reader from memory (io::parse_png_depth, libpng underneath):
// any bytes must either give a consistent greyscale image or throw
// travkit::Error; libpng's longjmp must never skip a destructor (ASan's
// leak check would see the buffers) nor escape as a crash.
//
// Input: a PNG file. Built with -lpng (scripts/fuzz).
#include <cstdint>
#include <vector>

#include "fuzz_input.hpp"
#include "travkit/io/png_depth.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An exact-size copy, so ASan catches a read one byte past the file.
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    const travkit::io::GrayImage image = travkit::io::parse_png_depth(bytes.data(), bytes.size());
    travkit_fuzz::check(image.width > 0 && image.height > 0);
    travkit_fuzz::check(image.pixels.size() == std::uint64_t(image.width) * image.height);
    travkit_fuzz::check(image.maxval == 1 || image.maxval == 3 || image.maxval == 15 || image.maxval == 255 ||
                        image.maxval == 65535);
    for (const std::uint16_t v : image.pixels) travkit_fuzz::check(v <= image.maxval);
    const std::vector<float> metres = travkit::io::depth_image_metres(image, 0.001f);
    travkit_fuzz::check(metres.size() == image.pixels.size());
  } catch (const travkit::Error&) {
    // Not a greyscale PNG, or a malformed one: documented.
  }
  return 0;
}
