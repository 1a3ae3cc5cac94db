// pff::FloorCalibrator (clouds and depth images) and pff::FloorTracker on
// points from the input: parameters that fail validate() must throw
// travkit::Error; a found floor must be a unit normal with a finite positive
// height whose PffParams pass validate(), with its counts consistent.
//
// Input: u8 flags, then max_tilt_deg, min_height_m, max_height_m,
// inlier_distance_m as raw floats, u16 iterations (mod 64 + 1), u16
// max_samples (mod 1024 + 16), a gravity vector (3 floats) when flags bit 0
// is set, then x y z floats to the end (as a 32 x N depth image of u16 when
// flags bit 1 is set, first two frames of the tracker otherwise).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "fuzz_input.hpp"
#include "travkit/pff/floor_calibration.hpp"

namespace {

void check_plane(const travkit::pff::FloorPlane& f) {
  if (!f.found) return;
  travkit_fuzz::check(f.normal.allFinite() && std::abs(f.normal.norm() - 1.0f) < 1e-3f);
  travkit_fuzz::check(std::isfinite(f.height_m) && f.height_m > 0.0f);
  travkit_fuzz::check(f.inliers <= f.candidates && f.inlier_share >= 0.0f && f.inlier_share <= 1.0f);
  travkit_fuzz::check(std::isfinite(f.rms_m) && f.rms_m >= 0.0f);
  travkit_fuzz::check(std::isfinite(f.roll_deg) && std::isfinite(f.pitch_deg) && std::isfinite(f.tilt_deg));
  // The levelled pose is a valid PFF mounting.
  travkit::pff::with_floor({}, f, Eigen::Vector3f::UnitX()).validate();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const auto flags = in.take<std::uint8_t>();
  travkit::pff::FloorCalibrationParams p;
  p.max_tilt_deg = in.take<float>();
  p.min_height_m = in.take<float>();
  p.max_height_m = in.take<float>();
  p.inlier_distance_m = in.take<float>();
  p.iterations = in.take<std::uint16_t>() % 64u + 1u;
  p.max_samples = in.take<std::uint16_t>() % 1024u + 16u;
  std::optional<Eigen::Vector3f> gravity;
  if ((flags & 1u) != 0) gravity = Eigen::Vector3f(in.take<float>(), in.take<float>(), in.take<float>());
  try {
    travkit::pff::FloorCalibrator calibrator(p);
    if ((flags & 2u) != 0) {
      travkit::sensors::PinholeIntrinsics k;
      k.width = 32;
      const std::size_t pixels = in.remaining() / sizeof(std::uint16_t);
      k.height = static_cast<std::uint32_t>(std::max<std::size_t>(1, std::min<std::size_t>(pixels / 32, 64)));
      k.cx = 15.5f;
      k.cy = float(k.height - 1) / 2.0f;
      k.fx = k.fy = 30.0f;
      std::vector<std::uint16_t> depth(std::size_t(k.width) * k.height, 0);
      for (std::size_t i = 0; i < depth.size() && i < pixels; ++i) std::memcpy(&depth[i], in.here() + 2 * i, 2);
      check_plane(calibrator.fit_depth(depth.data(), k.width, k.height, k, gravity));
      return 0;
    }
    std::vector<Eigen::Vector3f> cloud;
    while (in.remaining() >= 3 * sizeof(float)) cloud.emplace_back(in.take<float>(), in.take<float>(), in.take<float>());
    check_plane(calibrator.fit(cloud, gravity));
    travkit::pff::FloorTrackerParams t;
    t.calibration = p;
    travkit::pff::FloorTracker tracker(t);
    for (int frame = 0; frame < 3; ++frame) check_plane(tracker.update(cloud));
  } catch (const travkit::Error&) {
    // Invalid parameters or gravity: refused with a message, as documented.
  }
  return 0;
}
