// SPDX-License-Identifier: BSD-3-Clause
// numpy cloud layouts as travkit cloud types, without pybind11, so the
// translation unit that runs frames (pff_frames.cpp) compiles as a C++
// user's code would.
#pragma once
#include <cstddef>
#include <cstring>

#include <Eigen/Core>

#include "travkit/core/cloud_traits.hpp"

namespace travkit_python {

// ------------------------------------------------------------------ clouds

/// x, y, z of `count` points read in place from a numpy buffer: point i
/// starts at base + i * point_stride [bytes], its coordinates at the three
/// offsets. One type covers (N, >= 3) arrays in any order (C, Fortran,
/// sliced, negative strides) and structured arrays with x, y, z fields.
/// Reads go through memcpy, so unaligned records (packed structured
/// dtypes) are fine.
template <class Scalar>
struct StridedXyz {
  const char* base = nullptr;
  std::size_t count = 0;
  std::ptrdiff_t point_stride = 0;
  std::ptrdiff_t x_offset = 0, y_offset = 0, z_offset = 0;

  [[nodiscard]] Scalar load(std::size_t i, std::ptrdiff_t offset) const noexcept {
    Scalar value;
    std::memcpy(&value, base + std::ptrdiff_t(i) * point_stride + offset, sizeof(Scalar));
    return value;
  }
};

/// The layout of a C-contiguous (N, 3) array: a constant stride the
/// compiler sees, so the copy loop is that of a std::vector of points.
template <class Scalar>
struct PackedXyz {
  const Scalar* data = nullptr;
  std::size_t count = 0;
};

}  // namespace travkit_python

namespace travkit {

template <class Scalar>
struct cloud_traits<travkit_python::StridedXyz<Scalar>> {
  using Cloud = travkit_python::StridedXyz<Scalar>;
  static std::size_t size(const Cloud& c) noexcept { return c.count; }
  static Eigen::Vector3f position(const Cloud& c, std::size_t i) noexcept {
    return {float(c.load(i, c.x_offset)), float(c.load(i, c.y_offset)), float(c.load(i, c.z_offset))};
  }
  template <class Visitor>
  static void for_each(const Cloud& c, Visitor&& visit) {
    for (std::size_t i = 0; i < c.count; ++i) {
      visit(i, float(c.load(i, c.x_offset)), float(c.load(i, c.y_offset)), float(c.load(i, c.z_offset)));
    }
  }
};

template <class Scalar>
struct cloud_traits<travkit_python::PackedXyz<Scalar>> {
  using Cloud = travkit_python::PackedXyz<Scalar>;
  static std::size_t size(const Cloud& c) noexcept { return c.count; }
  static Eigen::Vector3f position(const Cloud& c, std::size_t i) noexcept {
    const Scalar* p = c.data + 3 * i;
    return {float(p[0]), float(p[1]), float(p[2])};
  }
  template <class Visitor>
  static void for_each(const Cloud& c, Visitor&& visit) {
    const Scalar* p = c.data;
    for (std::size_t i = 0; i < c.count; ++i, p += 3) visit(i, float(p[0]), float(p[1]), float(p[2]));
  }
};

}  // namespace travkit

