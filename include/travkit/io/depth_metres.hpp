#pragma once
// Integer depth images (PGM, PNG) to metres: RGB-D datasets store depth as
// an integer count of a fixed unit (millimetres for most cameras, 1/5000 m
// for the TUM RGB-D benchmark), which only the caller knows.
#include <cmath>
#include <cstddef>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/io/pnm.hpp"

namespace travkit::io {

/// The depth of every pixel in metres, row-major like `image.pixels`:
/// sample * depth_scale. A sample of 0 stays 0 m, "no return", which is how
/// pff::DepthImageFilter reads it.
/// \param depth_scale [m per unit] 0.001 for millimetres, 1.0 / 5000 for TUM RGB-D
/// \throw travkit::Error when depth_scale is not finite and > 0, or the
///        image holds other than width * height pixels.
[[nodiscard]] inline std::vector<float> depth_image_metres(const GrayImage& image, float depth_scale) {
  using travkit::detail::throw_error;
  if (!(depth_scale > 0.0f && std::isfinite(depth_scale))) {
    throw_error("depth_image_metres: depth_scale = ", depth_scale, " m per unit must be finite and > 0");
  }
  if (image.pixels.size() != std::size_t(image.width) * image.height) {
    throw_error("depth_image_metres: ", image.pixels.size(), " pixels for a ", image.width, " x ", image.height,
                " image");
  }
  std::vector<float> metres(image.pixels.size());
  for (std::size_t i = 0; i < metres.size(); ++i) metres[i] = float(image.pixels[i]) * depth_scale;
  return metres;
}

}  // namespace travkit::io
