#pragma once
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace travkit::sensors {

/// Two spherical conventions meet in travkit, and mixing them up silently
/// mirrors a cloud, so each has its own pair of functions:
///
/// - polar (physics, paper 004's Eq. 1): theta is measured from +z
///   (0 straight up, pi/2 on the horizon, pi straight down), phi is the
///   azimuth counter-clockwise from +x;
/// - elevation (ROS / LiDAR drivers): elevation is measured up from the
///   x-y plane (+pi/2 straight up), azimuth counter-clockwise from +x.
///
/// All angles in [rad], ranges in [m]. T is float or double.
template <class T>
struct PolarCoordinates {
  T r;             ///< [m] distance from the origin
  T theta_from_z;  ///< [rad] in [0, pi]
  T phi;           ///< [rad] azimuth in [-pi, pi]
};

template <class T>
struct ElevationCoordinates {
  T r;          ///< [m] distance from the origin
  T elevation;  ///< [rad] in [-pi/2, pi/2], positive above the x-y plane
  T azimuth;    ///< [rad] in [-pi, pi]
};

namespace detail {
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

template <class T>
constexpr void check_scalar() noexcept {
  static_assert(std::is_floating_point_v<T>, "travkit::sensors: spherical helpers need float or double");
}
}  // namespace detail

/// Paper 004, Eq. 1: x = r sin(theta) cos(phi), y = r sin(theta) sin(phi),
/// z = r cos(theta).
template <class T>
[[nodiscard]] detail::Vector3<T> to_cartesian_polar(T r, T theta_from_z, T phi) noexcept {
  detail::check_scalar<T>();
  const T s = std::sin(theta_from_z);
  return {r * s * std::cos(phi), r * s * std::sin(phi), r * std::cos(theta_from_z)};
}

/// Inverse of to_cartesian_polar. theta uses atan2(rho, z) rather than
/// acos(z / r) so it keeps full precision next to the poles.
/// On the z axis phi is undefined and returned as 0; the zero vector gives
/// {0, 0, 0}. Any non-finite component gives NaN in all three fields.
template <class T>
[[nodiscard]] PolarCoordinates<T> from_cartesian_polar(const detail::Vector3<T>& p) noexcept {
  detail::check_scalar<T>();
  if (!p.allFinite()) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan};
  }
  const T rho = std::hypot(p.x(), p.y());
  return {p.norm(), std::atan2(rho, p.z()), std::atan2(p.y(), p.x())};
}

/// The ROS / LiDAR convention: x = r cos(el) cos(az), y = r cos(el) sin(az),
/// z = r sin(el). Equal to to_cartesian_polar(r, pi/2 - el, az).
template <class T>
[[nodiscard]] detail::Vector3<T> to_cartesian_elevation(T r, T elevation_from_horizontal, T azimuth) noexcept {
  detail::check_scalar<T>();
  const T c = std::cos(elevation_from_horizontal);
  return {r * c * std::cos(azimuth), r * c * std::sin(azimuth), r * std::sin(elevation_from_horizontal)};
}

/// Inverse of to_cartesian_elevation, with the same edge cases as
/// from_cartesian_polar: azimuth 0 on the z axis, {0, 0, 0} for the zero
/// vector, all NaN for non-finite input.
template <class T>
[[nodiscard]] ElevationCoordinates<T> from_cartesian_elevation(const detail::Vector3<T>& p) noexcept {
  detail::check_scalar<T>();
  if (!p.allFinite()) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan};
  }
  const T rho = std::hypot(p.x(), p.y());
  return {p.norm(), std::atan2(p.z(), rho), std::atan2(p.y(), p.x())};
}

}  // namespace travkit::sensors
