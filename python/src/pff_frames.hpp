// SPDX-License-Identifier: BSD-3-Clause
// The per-frame PFF calls of the bindings, compiled in a translation unit
// of their own (pff_frames.cpp) that includes no pybind11. GCC's inlining
// limits are per translation unit, so this keeps the code generated for the
// filter's hot loops the same as in a C++ program, whatever the binding
// file around it grows into. Each function is the C++ call a user would
// write, nothing more.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "cloud_views.hpp"

namespace travkit {
struct LaserScan;
class PointCloud2View;
namespace pff {
class Filter;
class DepthImageFilter;
}  // namespace pff
}  // namespace travkit

namespace travkit_python {

using Gravity = std::optional<Eigen::Vector3f>;

const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const PackedXyz<float>& c, double stamp, const Gravity& g);
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const PackedXyz<double>& c, double stamp, const Gravity& g);
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const StridedXyz<float>& c, double stamp, const Gravity& g);
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const StridedXyz<double>& c, double stamp, const Gravity& g);
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const travkit::PointCloud2View& c, double stamp,
                                        const Gravity& g);
const travkit::LaserScan& process_depth(travkit::pff::DepthImageFilter& f, const std::uint16_t* depth, std::size_t width,
                                        std::size_t height, double stamp, const Gravity& g);
const travkit::LaserScan& process_depth(travkit::pff::DepthImageFilter& f, const float* depth_m, std::size_t width,
                                        std::size_t height, double stamp, const Gravity& g);

}  // namespace travkit_python
