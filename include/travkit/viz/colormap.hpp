#pragma once
#include <algorithm>
#include <array>
#include <cmath>

#include "travkit/viz/image.hpp"

namespace travkit::viz {

/// Maps value in [lo, hi] to a perceptually ordered blue-green-yellow-red
/// ramp, so heights read at a glance (low = blue, high = red). Values outside
/// are clamped; NaN gives grey.
inline Rgb height_color(float value, float lo, float hi) noexcept {
  if (!std::isfinite(value) || !(hi > lo)) return colors::kUnknownGrey;
  const float t = std::clamp((value - lo) / (hi - lo), 0.0f, 1.0f);
  // Control points of the ramp; linear interpolation between neighbours.
  static constexpr std::array<std::array<float, 3>, 5> kStops = {{
      {48, 18, 160}, {30, 140, 220}, {60, 190, 80}, {245, 210, 40}, {200, 30, 30}}};
  const float scaled = t * float(kStops.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(scaled), kStops.size() - 2);
  const float f = scaled - float(k);
  auto channel = [&](std::size_t c) {
    return static_cast<std::uint8_t>(std::lround(kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c])));
  };
  return {channel(0), channel(1), channel(2)};
}

}  // namespace travkit::viz
