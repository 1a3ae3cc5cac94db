#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "travkit/core/point_traits.hpp"

namespace travkit {

/// FLOAT32 x, y, z at fixed offsets in records `step` bytes apart, in the
/// host's byte order: how hot loops walk a buffer in place.
struct StridedFloatReader {
  const std::uint8_t* first;  ///< the first record
  std::size_t step;           ///< bytes from one record to the next
  std::uint32_t x_offset, y_offset, z_offset;
  static float load(const std::uint8_t* bytes) noexcept {
    float v;
    std::memcpy(&v, bytes, sizeof v);  // unaligned and alias-safe; one load
    return v;
  }
  float x(std::size_t i) const noexcept { return load(first + i * step + x_offset); }
  float y(std::size_t i) const noexcept { return load(first + i * step + y_offset); }
  float z(std::size_t i) const noexcept { return load(first + i * step + z_offset); }
};

namespace detail {
template <class P, class = void>
struct has_float_data : std::false_type {};
template <class P>
struct has_float_data<P, std::enable_if_t<std::is_same_v<decltype(std::declval<const P&>().data()), const float*>>>
    : std::true_type {};

/// Where a point type keeps float x, y, z, if it does: `&p.x` for members
/// of type float, `data()` for float Eigen vectors and arrays; null for
/// anything that needs a conversion (double members, point_traits of the
/// user's own).
template <class P>
const float* float_xyz(const P& p, int axis) noexcept {
  if constexpr (detail::has_xyz_members<P>::value) {
    if constexpr (std::is_same_v<decltype(p.x), float> && std::is_same_v<decltype(p.y), float> &&
                  std::is_same_v<decltype(p.z), float>) {
      return axis == 0 ? &p.x : axis == 1 ? &p.y : &p.z;
    } else {
      return nullptr;
    }
  } else if constexpr (has_float_data<P>::value) {
    return p.data() + axis;
  } else {
    return nullptr;
  }
}
}  // namespace detail

/// An array of points read in place: records sizeof(P) apart, at the
/// offsets of x, y and z. Null `first` when P's coordinates are not floats.
template <class P>
StridedFloatReader array_reader(const P* points) noexcept {
  if (points == nullptr) return {nullptr, sizeof(P), 0, 0, 0};
  const auto* base = reinterpret_cast<const std::uint8_t*>(points);
  const float* x = detail::float_xyz(*points, 0);
  if (x == nullptr) return {nullptr, sizeof(P), 0, 0, 0};
  const auto offset = [&](int axis) {
    return static_cast<std::uint32_t>(reinterpret_cast<const std::uint8_t*>(detail::float_xyz(*points, axis)) - base);
  };
  return {base, sizeof(P), offset(0), offset(1), offset(2)};
}

}  // namespace travkit
