#pragma once
#include <array>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace travkit {

/// Reads the coordinates of one point type. Specialise it for a type that has
/// neither `x, y, z` members nor an Eigen or std::array layout:
///
///     template <> struct travkit::point_traits<MyPoint> {
///       static float x(const MyPoint& p) { return p.pos[0]; }  // [m]
///       static float y(const MyPoint& p) { return p.pos[1]; }
///       static float z(const MyPoint& p) { return p.pos[2]; }
///     };
///
/// The primary template is declared but never defined, so an unsupported
/// type fails at compile time at the call site (see `is_point_v`).
template <class Point, class Enable = void>
struct point_traits;

namespace detail {
template <class P, class = void>
struct has_xyz_members : std::false_type {};
template <class P>
struct has_xyz_members<P, std::void_t<decltype(std::declval<const P&>().x),
                                      decltype(std::declval<const P&>().y),
                                      decltype(std::declval<const P&>().z)>>
    : std::is_arithmetic<std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const P&>().x)>>> {};
}  // namespace detail

/// Any struct with arithmetic `x, y, z` members: user structs, every PCL point
/// type (PointXYZ, PointXYZI, Velodyne PointXYZIR, ...) without registration.
template <class P>
struct point_traits<P, std::enable_if_t<detail::has_xyz_members<P>::value>> {
  static float x(const P& p) noexcept { return static_cast<float>(p.x); }
  static float y(const P& p) noexcept { return static_cast<float>(p.y); }
  static float z(const P& p) noexcept { return static_cast<float>(p.z); }
};

/// Eigen column vectors of size 3 (x, y, z) or 4 (homogeneous x, y, z, w).
template <class Scalar, int Rows, int Options, int MaxRows>
struct point_traits<Eigen::Matrix<Scalar, Rows, 1, Options, MaxRows, 1>,
                    std::enable_if_t<Rows == 3 || Rows == 4>> {
  using Vector = Eigen::Matrix<Scalar, Rows, 1, Options, MaxRows, 1>;
  static float x(const Vector& p) noexcept { return static_cast<float>(p[0]); }
  static float y(const Vector& p) noexcept { return static_cast<float>(p[1]); }
  static float z(const Vector& p) noexcept { return static_cast<float>(p[2]); }
};

template <class Scalar>
struct point_traits<std::array<Scalar, 3>, std::enable_if_t<std::is_arithmetic_v<Scalar>>> {
  static float x(const std::array<Scalar, 3>& p) noexcept { return static_cast<float>(p[0]); }
  static float y(const std::array<Scalar, 3>& p) noexcept { return static_cast<float>(p[1]); }
  static float z(const std::array<Scalar, 3>& p) noexcept { return static_cast<float>(p[2]); }
};

namespace detail {
template <class P, class = void>
struct is_point : std::false_type {};
template <class P>
struct is_point<P, std::void_t<decltype(point_traits<P>::x(std::declval<const P&>()))>>
    : std::true_type {};
}  // namespace detail

/// True when `point_traits<P>` is defined for P.
template <class P>
inline constexpr bool is_point_v = detail::is_point<std::remove_cv_t<P>>::value;

template <class P>
float point_x(const P& p) noexcept {
  static_assert(is_point_v<P>,
                "travkit: this point type has no x, y, z members; specialise travkit::point_traits<P>");
  return point_traits<P>::x(p);
}
template <class P>
float point_y(const P& p) noexcept {
  static_assert(is_point_v<P>,
                "travkit: this point type has no x, y, z members; specialise travkit::point_traits<P>");
  return point_traits<P>::y(p);
}
template <class P>
float point_z(const P& p) noexcept {
  static_assert(is_point_v<P>,
                "travkit: this point type has no x, y, z members; specialise travkit::point_traits<P>");
  return point_traits<P>::z(p);
}

/// The point's position as an Eigen vector [m].
template <class P>
Eigen::Vector3f point_position(const P& p) noexcept {
  return {point_x(p), point_y(p), point_z(p)};
}

}  // namespace travkit
