// pff::DepthImageFilter with intrinsics, image size and PFF parameters from
// the input and the depth pixels from the rest. Invalid intrinsics or
// parameters must throw travkit::Error; a valid filter must process the
// image (16-bit or float metres, with or without IMU levelling) with every
// pixel counted once. Sizes are capped at 96 x 96 to keep runs fast.
//
// Input: u8 width, u8 height (each mod 96, + 1), u8 flags, then fx, fy, cx,
// cy, depth_scale, range_min_m, range_max_m as raw floats (flags bit 0 set:
// cx, cy are taken as fractions of the image, so most inputs are valid),
// then the PffParams of pff_params_input.hpp, a gravity vector when flags
// bit 1 is set, and the pixels (u16, or float with flags bit 2), repeated
// to fill the image.
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_input.hpp"
#include "pff_params_input.hpp"
#include "travkit/pff/depth_image_filter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  travkit::sensors::PinholeIntrinsics k;
  k.width = in.take<std::uint8_t>() % 96 + 1;
  k.height = in.take<std::uint8_t>() % 96 + 1;
  const std::uint8_t flags = in.take<std::uint8_t>();
  k.fx = in.take<float>();
  k.fy = in.take<float>();
  k.cx = in.take<float>();
  k.cy = in.take<float>();
  if ((flags & 1u) != 0) {
    k.cx = k.cx * float(k.width) - 0.5f;
    k.cy = k.cy * float(k.height) - 0.5f;
  }
  k.depth_scale = in.take<float>();
  k.range_min_m = in.take<float>();
  k.range_max_m = in.take<float>();
  const travkit::pff::PffParams params = travkit_fuzz::take_pff_params(in);
  const bool levelled = (flags & 2u) != 0;
  Eigen::Vector3f gravity(0.0f, -9.81f, 0.0f);  // optical frame: y down, so "up" is -y
  if (levelled) gravity = Eigen::Vector3f(in.take<float>(), in.take<float>(), in.take<float>());
  const bool metres = (flags & 4u) != 0;

  const std::size_t n = std::size_t(k.width) * k.height;
  std::vector<std::uint16_t> depth16(n, 0);
  std::vector<float> depth_m(n, 0.0f);
  const std::size_t pixel_bytes = metres ? sizeof(float) : sizeof(std::uint16_t);
  const std::size_t available = in.remaining() / pixel_bytes;
  for (std::size_t i = 0; available > 0 && i < n; ++i) {
    const std::uint8_t* p = in.here() + (i % available) * pixel_bytes;
    if (metres) {
      std::memcpy(&depth_m[i], p, sizeof(float));
    } else {
      std::memcpy(&depth16[i], p, sizeof(std::uint16_t));
    }
  }

  try {
    travkit::pff::DepthImageFilter filter(params, k);
    for (int frame = 0; frame < 2; ++frame) {
      const double stamp = frame;
      const travkit::LaserScan* scan = nullptr;
      try {
        if (levelled) {
          scan = metres ? &filter.process(depth_m.data(), k.width, k.height, stamp, gravity)
                        : &filter.process(depth16.data(), k.width, k.height, stamp, gravity);
        } else {
          scan = metres ? &filter.process(depth_m.data(), k.width, k.height, stamp)
                        : &filter.process(depth16.data(), k.width, k.height, stamp);
        }
      } catch (const travkit::Error&) {
        // A zero, non-finite or forward-pointing gravity vector: documented.
        travkit_fuzz::check(levelled);
        break;
      }
      travkit_fuzz::check(filter.stats().input_points == n);
      travkit_fuzz::check_frame_stats(filter.stats());
      travkit_fuzz::check(scan->ranges.size() == filter.winners().size());
      for (const std::uint32_t w : filter.winners()) {
        travkit_fuzz::check(w < n || w == travkit::pff::BinAccumulator::kNoPoint ||
                            w == travkit::pff::BinAccumulator::kVirtualWall);
      }
    }
    // A wrong image size must be refused, not read.
    try {
      (void)filter.process(depth16.data(), k.width + 1, k.height);
      travkit_fuzz::invariant_failed();
    } catch (const travkit::Error&) {
    }
  } catch (const travkit::Error&) {
    // Invalid intrinsics or parameters: documented.
  }
  return 0;
}
