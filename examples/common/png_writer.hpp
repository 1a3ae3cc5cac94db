#pragma once
// Writes travkit::viz pictures as PNG files through libpng. Kept out of the
// library so travkit itself needs no image library.
#include <string>

#include "travkit/viz/image.hpp"

namespace travkit_examples {

/// Writes `image` to `path` as an 8-bit RGB PNG.
/// \throw std::runtime_error when the file cannot be written.
void write_png(const std::string& path, const travkit::viz::RgbImage& image);

}  // namespace travkit_examples
