#pragma once
// The one rule that says what a range reading means. PFF's scan and
// ScanVector, scan and cloud insertion, the likelihood field and AMCL all
// read ranges through it, so an obstacle is an obstacle in every block.
#include <cstdint>
#include <limits>

#include "travkit/core/error.hpp"

namespace travkit {

/// What one range r [m] says, given the sensor's [range_min, range_max):
///
/// | r                                   | reading    | a map does        |
/// |-------------------------------------|------------|-------------------|
/// | range_min <= r < range_max          | kHit       | obstacle at r     |
/// | r >= range_max (finite) or +inf     | kNoReturn  | may clear free space up to range_max |
/// | 0 <= r < range_min, or -inf         | kTooClose  | nothing           |
/// | NaN, or finite r < 0                | kInvalid   | nothing           |
///
/// The interval is half-open, as every interval in travkit: a reading at
/// exactly range_max is no return. That is how ROS's amcl, laser_geometry
/// and costmap_2d read it, and many drivers write range_max for "no echo".
/// +inf and -inf follow REP-117.
enum class RangeReading : std::uint8_t { kHit, kNoReturn, kTooClose, kInvalid };

/// The reading of r under the rule above. Precondition: limits accepted by
/// check_range_limits (with NaN limits every r reads as kInvalid or kNoReturn,
/// never kHit).
template <class T>
[[nodiscard]] constexpr RangeReading read_range(T r, T range_min, T range_max) noexcept {
  if (r >= range_min && r < range_max) return RangeReading::kHit;
  if (!(r == r)) return RangeReading::kInvalid;  // NaN
  if (r == std::numeric_limits<T>::infinity()) return RangeReading::kNoReturn;
  if (r == -std::numeric_limits<T>::infinity()) return RangeReading::kTooClose;
  if (r < T(0)) return RangeReading::kInvalid;
  if (r < range_min) return RangeReading::kTooClose;
  return RangeReading::kNoReturn;
}

/// True when r is an obstacle a map may mark: range_min <= r < range_max.
template <class T>
[[nodiscard]] constexpr bool is_hit(T r, T range_min, T range_max) noexcept {
  return r >= range_min && r < range_max;
}

/// Checks a sensor's range limits as a scan's header carries them.
/// \throw travkit::Error naming `who` unless range_min is finite and >= 0 and
///        range_max > range_min (range_max may be +inf: every finite r >=
///        range_min is then a hit).
template <class T>
void check_range_limits(T range_min, T range_max, const char* who) {
  if (!(range_min >= T(0) && range_min < std::numeric_limits<T>::infinity())) {
    detail::throw_error(who, ": range_min = ", range_min, " m must be finite and >= 0");
  }
  if (!(range_max > range_min)) {
    detail::throw_error(who, ": range_max = ", range_max, " m must be > range_min = ", range_min, " m");
  }
}

}  // namespace travkit
