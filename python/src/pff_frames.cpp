// SPDX-License-Identifier: BSD-3-Clause
// See pff_frames.hpp: the filter calls, instantiated here for every cloud
// layout the bindings read.
#include "pff_frames.hpp"

#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/filter.hpp"

namespace travkit_python {

namespace {
template <class Cloud>
const travkit::LaserScan& run(travkit::pff::Filter& f, const Cloud& cloud, double stamp, const Gravity& g) {
  return g ? f.process(cloud, stamp, *g) : f.process(cloud, stamp);
}
template <class Depth>
const travkit::LaserScan& run_depth(travkit::pff::DepthImageFilter& f, const Depth* depth, std::size_t width,
                                    std::size_t height, double stamp, const Gravity& g) {
  return g ? f.process(depth, width, height, stamp, *g) : f.process(depth, width, height, stamp);
}
}  // namespace

const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const PackedXyz<float>& c, double stamp, const Gravity& g) {
  return run(f, c, stamp, g);
}
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const PackedXyz<double>& c, double stamp, const Gravity& g) {
  return run(f, c, stamp, g);
}
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const StridedXyz<float>& c, double stamp, const Gravity& g) {
  return run(f, c, stamp, g);
}
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const StridedXyz<double>& c, double stamp, const Gravity& g) {
  return run(f, c, stamp, g);
}
const travkit::LaserScan& process_frame(travkit::pff::Filter& f, const travkit::PointCloud2View& c, double stamp,
                                        const Gravity& g) {
  return run(f, c, stamp, g);
}
const travkit::LaserScan& process_depth(travkit::pff::DepthImageFilter& f, const std::uint16_t* depth, std::size_t width,
                                        std::size_t height, double stamp, const Gravity& g) {
  return run_depth(f, depth, width, height, stamp, g);
}
const travkit::LaserScan& process_depth(travkit::pff::DepthImageFilter& f, const float* depth_m, std::size_t width,
                                        std::size_t height, double stamp, const Gravity& g) {
  return run_depth(f, depth_m, width, height, stamp, g);
}

}  // namespace travkit_python
