#pragma once
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/point_traits.hpp"

namespace travkit {

/// A non-owning view of `size` contiguous points (a driver's buffer, a
/// C array, part of a vector). Like std::span, which C++17 lacks.
template <class P>
struct PointSpan {
  const P* data = nullptr;
  std::size_t size = 0;

  PointSpan() = default;
  PointSpan(const P* points, std::size_t count) noexcept : data(points), size(count) {}
  template <class Alloc>
  PointSpan(const std::vector<P, Alloc>& points) noexcept  // NOLINT: implicit on purpose
      : data(points.data()), size(points.size()) {}

  const P* begin() const noexcept { return data; }
  const P* end() const noexcept { return data + size; }
};

/// Tells a block how to walk one cloud type: `size(cloud)` and
/// `position(cloud, i)` -> Eigen::Vector3f [m]. Clouds that own contiguous
/// points (std::vector<P>, PointSpan<P>) also give `points(cloud)` so hot
/// loops run over a raw pointer. Like point_traits, the primary template is
/// declared only; adapters/pcl.hpp adds pcl::PointCloud<P>, and
/// PointCloud2View has its own specialisation.
template <class Cloud, class Enable = void>
struct cloud_traits;

template <class P, class Alloc>
struct cloud_traits<std::vector<P, Alloc>, std::enable_if_t<is_point_v<P>>> {
  using point_type = P;
  static std::size_t size(const std::vector<P, Alloc>& c) noexcept { return c.size(); }
  static const P* points(const std::vector<P, Alloc>& c) noexcept { return c.data(); }
  static Eigen::Vector3f position(const std::vector<P, Alloc>& c, std::size_t i) noexcept {
    return point_position(c[i]);
  }
};

template <class P>
struct cloud_traits<PointSpan<P>, std::enable_if_t<is_point_v<P>>> {
  using point_type = P;
  static std::size_t size(const PointSpan<P>& c) noexcept { return c.size; }
  static const P* points(const PointSpan<P>& c) noexcept { return c.data; }
  static Eigen::Vector3f position(const PointSpan<P>& c, std::size_t i) noexcept {
    return point_position(c.data[i]);
  }
};

namespace detail {
template <class C, class = void>
struct is_cloud : std::false_type {};
template <class C>
struct is_cloud<C, std::void_t<decltype(cloud_traits<C>::size(std::declval<const C&>()))>>
    : std::true_type {};

template <class C, class = void>
struct is_contiguous_cloud : std::false_type {};
template <class C>
struct is_contiguous_cloud<C, std::void_t<decltype(cloud_traits<C>::points(std::declval<const C&>()))>>
    : std::true_type {};

template <class C, class = void>
struct has_for_each : std::false_type {};
template <class C>
struct has_for_each<C, std::void_t<decltype(cloud_traits<C>::for_each(
                           std::declval<const C&>(), std::declval<void (*)(std::size_t, float, float, float)>()))>>
    : std::true_type {};
}  // namespace detail

template <class C>
inline constexpr bool is_cloud_v = detail::is_cloud<std::remove_cv_t<C>>::value;

template <class C>
std::size_t cloud_size(const C& cloud) noexcept {
  static_assert(is_cloud_v<C>,
                "travkit: not a cloud type; use std::vector<P>, PointSpan<P>, PointCloud2View, "
                "or include travkit/adapters/pcl.hpp for pcl::PointCloud<P>");
  return cloud_traits<C>::size(cloud);
}

template <class C>
Eigen::Vector3f cloud_position(const C& cloud, std::size_t i) noexcept {
  static_assert(is_cloud_v<C>, "travkit: not a cloud type");
  return cloud_traits<C>::position(cloud, i);
}

/// Calls `visit(index, x, y, z)` for every point of the cloud, in order.
/// This is the one loop hot paths use: contiguous clouds run over a raw
/// pointer, byte views dispatch on their layout once per cloud, never per
/// point, so the visitor inlines and the loop can vectorise.
template <class C, class Visitor>
void for_each_point(const C& cloud, Visitor&& visit) {
  static_assert(is_cloud_v<C>, "travkit: not a cloud type");
  using traits = cloud_traits<C>;
  if constexpr (detail::is_contiguous_cloud<C>::value) {
    const auto* points = traits::points(cloud);
    const std::size_t n = traits::size(cloud);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = points[i];
      visit(i, point_x(p), point_y(p), point_z(p));
    }
  } else if constexpr (detail::has_for_each<C>::value) {
    traits::for_each(cloud, visit);
  } else {
    const std::size_t n = traits::size(cloud);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f p = traits::position(cloud, i);
      visit(i, p.x(), p.y(), p.z());
    }
  }
}

}  // namespace travkit
