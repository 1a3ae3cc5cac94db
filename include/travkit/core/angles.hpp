#pragma once
#include <cmath>

namespace travkit {

/// pi as a constant of the requested floating type (M_PI is not standard C++).
template <class T = double>
inline constexpr T kPi = T(3.141592653589793238462643383279502884L);

template <class T>
constexpr T deg_to_rad(T degrees) noexcept {
  return degrees * (kPi<T> / T(180));
}

template <class T>
constexpr T rad_to_deg(T radians) noexcept {
  return radians * (T(180) / kPi<T>);
}

/// Wraps an angle into [-pi, pi). The half-open interval matters to angle
/// bins: +pi and -pi are the same direction and must land in one bin.
/// Non-finite input is returned unchanged (NaN stays NaN).
template <class T>
T wrap_to_pi(T radians) noexcept {
  if (!std::isfinite(radians)) return radians;
  if (radians >= -kPi<T> && radians < kPi<T>) return radians;
  T wrapped = std::fmod(radians + kPi<T>, T(2) * kPi<T>);
  if (wrapped < T(0)) wrapped += T(2) * kPi<T>;
  // fmod can round a value just below 2*pi up to exactly 2*pi after the add.
  if (wrapped >= T(2) * kPi<T>) wrapped -= T(2) * kPi<T>;
  return wrapped - kPi<T>;
}

/// Wraps an angle into [0, 2*pi).
template <class T>
T wrap_to_two_pi(T radians) noexcept {
  if (!std::isfinite(radians)) return radians;
  T wrapped = std::fmod(radians, T(2) * kPi<T>);
  if (wrapped < T(0)) wrapped += T(2) * kPi<T>;
  if (wrapped >= T(2) * kPi<T>) wrapped = T(0);
  return wrapped;
}

/// Smallest signed difference a - b, in [-pi, pi).
template <class T>
T angle_difference(T a, T b) noexcept {
  return wrap_to_pi(a - b);
}

}  // namespace travkit
