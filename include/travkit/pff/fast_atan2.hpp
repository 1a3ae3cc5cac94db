#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "travkit/core/angles.hpp"

namespace travkit {
namespace detail {

/// atan(t) for t in [0, 1]: a least-maximum-error fit of atan(t) / t in t^2,
/// derived for travkit (error below 2e-6 rad in float).
inline float atan_unit(float t) noexcept {
  const float s = t * t;
  float a = -0.011719121597707272f;
  a = a * s + 0.052647314965724945f;
  a = a * s - 0.11642645299434662f;
  a = a * s + 0.19354036450386047f;
  a = a * s - 0.33262282609939575f;
  a = a * s + 0.9999772310256958f;
  return a * t;
}

/// `condition ? a : b` on the bits of two floats: a mask, never a branch.
inline float select_bits(bool condition, float a, float b) noexcept {
  std::uint32_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint32_t mask = 0u - static_cast<std::uint32_t>(condition);
  const std::uint32_t r = (ua & mask) | (ub & ~mask);
  float out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

}  // namespace detail

namespace pff {

/// Largest difference between fast_atan2 and the exact atan2 over all finite
/// float inputs [rad], measured by tests/pff/test_fast_atan2.cpp with margin.
inline constexpr float kFastAtan2MaxError = 4e-6f;

/// atan2(y, x) in float with one division and no library call, within
/// kFastAtan2MaxError of std::atan2. Returns a value in [-pi, pi];
/// atan2(+-0, +-0) is +-0 or +-pi as std::atan2 gives. NaN input gives an
/// unspecified angle (callers drop such points by their coordinates).
///
/// Written for vectorised loops: min/max and selects on the floats' bits,
/// never a branch (a float ternary stays a branch where the compiler cannot
/// prove its operands trap-free, and a branch keeps a loop from vectorising).
inline float fast_atan2(float y, float x) noexcept {
  using detail::select_bits;
  const float ax = std::fabs(x), ay = std::fabs(y);
  // big == 0 only at the origin, where small == 0 too: dividing by the
  // smallest normal float then gives 0.
  constexpr float kTiny = std::numeric_limits<float>::min();
  const float big = std::max(std::max(ax, ay), kTiny), small = std::min(ax, ay);
  float a = detail::atan_unit(small / big);                    // in [0, pi/4]
  a = select_bits(std::isgreater(ay, ax), kPi<float> / 2 - a, a);  // reflect about the diagonal
  a = select_bits(std::signbit(x), kPi<float> - a, a);          // left half-plane (and -0)
  return std::copysign(a, y);                                   // lower half-plane
}

}  // namespace pff
}  // namespace travkit
