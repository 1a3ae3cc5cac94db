#pragma once
// Message stamps <-> seconds, for ROS 1 (ros::Time: sec, nsec) and ROS 2
// (builtin_interfaces/Time: sec, nanosec) alike. Which member a type has is
// found at compile time, so no ROS header is needed here.
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "travkit/core/error.hpp"

namespace travkit::ros {

namespace detail {
template <class T, class = void>
struct has_nanosec : std::false_type {};
template <class T>
struct has_nanosec<T, std::void_t<decltype(std::declval<T&>().nanosec)>> : std::true_type {};
template <class T, class = void>
struct has_nsec : std::false_type {};
template <class T>
struct has_nsec<T, std::void_t<decltype(std::declval<T&>().nsec)>> : std::true_type {};

// The nanosecond member of either generation, by reference.
template <class Stamp>
constexpr auto& nanoseconds_of(Stamp& stamp) noexcept {
  static_assert(has_nanosec<Stamp>::value || has_nsec<Stamp>::value,
                "a ROS stamp needs `sec` and `nsec` (ROS 1 ros::Time) or `sec` and `nanosec` "
                "(ROS 2 builtin_interfaces::msg::Time)");
  if constexpr (has_nanosec<Stamp>::value) {
    return stamp.nanosec;
  } else {
    return stamp.nsec;
  }
}
}  // namespace detail

inline constexpr std::uint32_t kNanosecondsPerSecond = 1000000000u;

/// A stamp as seconds since its epoch [s]. Exact to the nanosecond for
/// stamps up to about 10^7 s of a double's 53 bits; Unix-epoch stamps
/// (1.7e9 s) keep about 0.2 us, far below any sensor's jitter.
template <class Stamp>
[[nodiscard]] double stamp_to_seconds(const Stamp& stamp) noexcept {
  return double(stamp.sec) + double(detail::nanoseconds_of(stamp)) * 1e-9;
}

/// Writes `seconds` [s] into a stamp, nanoseconds rounded to nearest.
/// \throw travkit::Error when `seconds` is not finite or does not fit the
///        stamp's `sec` member (ROS 1: unsigned 32 bits, so no negative time;
///        ROS 2: signed 32 bits).
template <class Stamp>
void seconds_to_stamp(double seconds, Stamp& stamp) {
  using Sec = std::remove_reference_t<decltype(stamp.sec)>;
  using Nanosec = std::remove_reference_t<decltype(detail::nanoseconds_of(stamp))>;
  if (!std::isfinite(seconds)) travkit::detail::throw_error("seconds_to_stamp: time ", seconds, " s is not finite");
  double whole = std::floor(seconds);
  auto nanoseconds = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  if (nanoseconds >= std::int64_t(kNanosecondsPerSecond)) {  // 0.9999999999 rounds up to the next second
    whole += 1.0;
    nanoseconds -= kNanosecondsPerSecond;
  }
  constexpr double lowest = double(std::numeric_limits<Sec>::lowest());
  constexpr double highest = double(std::numeric_limits<Sec>::max());
  if (!(whole >= lowest && whole <= highest)) {
    travkit::detail::throw_error("seconds_to_stamp: time ", seconds, " s does not fit the stamp's sec member [",
                                 lowest, ", ", highest, "]");
  }
  stamp.sec = static_cast<Sec>(whole);
  detail::nanoseconds_of(stamp) = static_cast<Nanosec>(nanoseconds);
}

/// The same, returning a new stamp of type Stamp.
template <class Stamp>
[[nodiscard]] Stamp seconds_to_stamp(double seconds) {
  Stamp stamp{};
  seconds_to_stamp(seconds, stamp);
  return stamp;
}

}  // namespace travkit::ros
