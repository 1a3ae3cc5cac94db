#pragma once
#include <cmath>
#include <limits>

#include "travkit/core/angles.hpp"

namespace travkit {
namespace pff {

/// Largest difference between fast_atan2 and the exact atan2 over all finite
/// float inputs [rad], measured by tests/pff/test_fast_atan2.cpp with margin.
inline constexpr float kFastAtan2MaxError = 4e-6f;

/// atan2(y, x) in float with one division and no library call, within
/// kFastAtan2MaxError of std::atan2. Returns a value in [-pi, pi];
/// atan2(+-0, +-0) is +-0 or +-pi as std::atan2 gives. NaN input gives an
/// unspecified angle (callers drop such points by their coordinates). The
/// polynomial is a least-maximum-error fit of atan(t) / t in t^2 over
/// t in [0, 1], derived for travkit.
inline float fast_atan2(float y, float x) noexcept {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const bool x_dominates = ax >= ay;  // ties (diagonals, origin) need no reflection
  const float big = x_dominates ? ax : ay;
  const float small = x_dominates ? ay : ax;
  // big == 0 only at the origin, where small == 0 too: dividing by the
  // smallest normal float then gives 0.
  constexpr float kTiny = std::numeric_limits<float>::min();
  const float t = small / (big > kTiny ? big : kTiny);
  const float s = t * t;
  float a = -0.011719121597707272f;
  a = a * s + 0.052647314965724945f;
  a = a * s - 0.11642645299434662f;
  a = a * s + 0.19354036450386047f;
  a = a * s - 0.33262282609939575f;
  a = a * s + 0.9999772310256958f;
  a *= t;                                  // atan(small / big), in [0, pi/4]
  if (!x_dominates) a = kPi<float> / 2 - a;  // reflect about the diagonal
  if (std::signbit(x)) a = kPi<float> - a;   // left half-plane (and -0)
  return std::copysign(a, y);                // lower half-plane
}

}  // namespace pff
}  // namespace travkit
