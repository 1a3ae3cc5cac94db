#pragma once
// PffParams read from a fuzzer's input for the PFF targets: a 16-bit mask
// says which fields come from the input (raw float bits, so NaN and inf
// appear), the others keep their defaults, so a seed of zeros is the
// default configuration and single bit flips reach each field.
#include <cstdint>

#include "fuzz_input.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"

namespace travkit_fuzz {

inline travkit::pff::PffParams take_pff_params(Input& in) {
  travkit::pff::PffParams p;
  const auto mask = in.take<std::uint16_t>();
  const auto has = [mask](int bit) { return ((mask >> bit) & 1u) != 0; };
  if (has(0)) p.robot_height_m = in.take<float>();
  if (has(1)) {
    const float x = in.take<float>(), y = in.take<float>(), z = in.take<float>();
    const float roll = in.take<float>(), pitch = in.take<float>(), yaw = in.take<float>();
    p.T_base_sensor = travkit::make_pose<double>(x, y, z, roll, pitch, yaw);
  }
  if (has(2)) {  // a raw matrix: the orthonormality check must catch it
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) p.T_base_sensor.matrix()(r, c) = double(in.take<float>());
  }
  if (has(3)) p.floor_tolerance_m = in.take<float>();
  if (has(4)) p.min_obstacle_height_m = in.take<float>();
  if (has(5)) p.hole_depth_m = in.take<float>();
  if (has(6)) p.fov_deg = in.take<float>();
  if (has(7)) p.resolution_deg = in.take<float>();
  if (has(8)) p.range_min_m = in.take<float>();
  if (has(9)) p.range_max_m = in.take<float>();
  if (has(10)) p.detect_holes = in.take_bool();
  if (has(11)) p.min_hole_points = in.take<std::uint32_t>();
  if (has(12)) {
    p.wall_policy = in.take_bool() ? travkit::pff::StairWallPolicy::kAtFloorCrossing
                                   : travkit::pff::StairWallPolicy::kFixedDistance;
  }
  if (has(13)) p.fixed_wall_distance_m = in.take<float>();
  if (has(14)) p.no_return = static_cast<travkit::pff::NoReturn>(in.take<std::uint8_t>() % 3);
  return p;
}

/// Every point of a frame lands in exactly one statistic.
inline void check_frame_stats(const travkit::pff::FrameStats& s) {
  check(s.dropped_invalid + s.dropped_range + s.dropped_height + s.dropped_fov + s.floor_points +
            s.obstacle_points + s.hole_points ==
        s.input_points);
}

}  // namespace travkit_fuzz
