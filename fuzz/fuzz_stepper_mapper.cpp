// The stepper-motor LiDAR pipeline of paper 004 with every number from the
// input: StepperLidarParams (validate() may throw travkit::Error),
// SliceParams and the quantiser's scale (travkit::Error when invalid), the
// grid geometry, the scanner's 6-DOF pose (build() throws travkit::Error
// for a non-finite one, as documented) and the readings, with steps in or
// out of the sweep and ranges NaN, inf, negative, denormal or huge.
// Checked: plan_scan agrees with the params; a reading is a finite point
// when it is valid and all NaN otherwise; the mapper's tabulated points are
// bit-identical to StepperLidar::to_cartesian (documented); PointQuantiser
// counts every point once (kept, duplicate or rejected) in both rounding
// modes; the slice insertion counts every point once and leaves every cell
// finite within the clamps, touching none outside the grid.
//
// Input: u16 mask of StepperLidarParams fields read in declaration order
// (floats raw, u32 for the integers; unmasked fields keep a 200 x 100
// scanner), u8 flags (bit 0: height_m, thickness_m, range_max_m as raw
// floats and scale as a raw double follow; bit 1: quantise off; bit 2:
// clear_free_space off; bit 3: the pose is a raw 3 x 4 matrix of doubles,
// else x, y, z, roll, pitch, yaw as raw doubles), the grid of
// grid_input.hpp, the pose, then readings of u16 azimuth step, u16
// elevation step and a raw float range (at most 1024).
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fuzz_input.hpp"
#include "pose_input.hpp"
#include "grid_input.hpp"
#include "travkit/mapping/point_quantiser.hpp"
#include "travkit/mapping/stepper_slice_map.hpp"
#include "travkit/sensors/stepper_lidar.hpp"

namespace {

using travkit::mapping::PointQuantiser;
using travkit::sensors::StepperLidar;
using travkit::sensors::StepperLidarParams;
using travkit::sensors::StepperReading;
using travkit_fuzz::check;

StepperLidarParams take_lidar_params(travkit_fuzz::Input& in) {
  StepperLidarParams p;
  p.azimuth_steps = 200;  // 0.9 deg columns over 180 deg
  p.elevation_steps = 100;
  const auto mask = in.take<std::uint16_t>();
  const auto has = [mask](int bit) { return ((mask >> bit) & 1u) != 0; };
  if (has(0)) p.full_step_deg = in.take<float>();
  if (has(1)) p.microstepping = in.take<std::uint32_t>();
  if (has(2)) p.azimuth_steps = in.take<std::uint32_t>();
  if (has(3)) p.elevation_steps = in.take<std::uint32_t>();
  float* floats[] = {&p.azimuth_span_deg, &p.elevation_span_deg, &p.azimuth_start_deg, &p.elevation_start_deg,
                     &p.range_min_m,      &p.range_max_m,        &p.reading_time_s,    &p.step_settle_s};
  int bit = 4;
  for (float* f : floats) {
    if (has(bit++)) *f = in.take<float>();
  }
  return p;
}

using travkit_fuzz::take_pose3;

bool valid(const StepperLidarParams& p, const StepperReading& r) {
  return r.azimuth_step < p.azimuth_steps && r.elevation_step < p.elevation_steps && r.range_m >= p.range_min_m &&
         r.range_m <= p.range_max_m;
}

void check_quantiser(const std::vector<Eigen::Vector3f>& points, double scale, PointQuantiser::Rounding rounding) {
  std::optional<PointQuantiser> quantiser;
  try {
    quantiser.emplace(scale, rounding);
  } catch (const travkit::Error&) {
    return;  // scale out of range: documented
  }
  quantiser->quantise(points);
  check(quantiser->cells().size() + quantiser->duplicates() + quantiser->rejected() == points.size());
  for (std::size_t k = 0; k < quantiser->cells().size(); ++k) check(quantiser->position(k).allFinite());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const StepperLidarParams lidar_params = take_lidar_params(in);
  const std::uint8_t flags = in.take<std::uint8_t>();
  travkit::mapping::SliceParams slice;
  if ((flags & 1u) != 0) {
    slice.height_m = in.take<float>();
    slice.thickness_m = in.take<float>();
    slice.range_max_m = in.take<float>();
    slice.scale = in.take<double>();
  }
  slice.quantise = (flags & 2u) == 0;
  slice.clear_free_space = (flags & 4u) == 0;
  std::optional<travkit::mapping::OccupancyGrid> grid = travkit_fuzz::take_grid(in);
  const travkit::Pose3d pose = take_pose3(in, (flags & 8u) != 0);
  std::vector<StepperReading> readings;
  while (in.remaining() >= 8 && readings.size() < 1024) {
    StepperReading r;
    r.azimuth_step = in.take<std::uint16_t>();
    r.elevation_step = in.take<std::uint16_t>();
    r.range_m = in.take<float>();
    readings.push_back(r);
  }

  std::optional<StepperLidar> lidar;
  try {
    lidar.emplace(lidar_params);
  } catch (const travkit::Error&) {
    return 0;  // invalid scanner: documented
  }
  const travkit::sensors::ScanPlan plan = travkit::sensors::plan_scan(lidar_params);
  check(plan.readings == std::uint64_t(lidar_params.azimuth_steps) * lidar_params.elevation_steps);
  check(std::isfinite(plan.scan_time_s) && plan.scan_time_s > 0.0);

  std::size_t n_valid = 0;
  for (const StepperReading& r : readings) {
    const Eigen::Vector3f p = lidar->to_cartesian(r);
    if (valid(lidar_params, r)) {
      ++n_valid;
      check(p.allFinite());
    } else {
      check(p.array().isNaN().all());
    }
  }

  std::optional<travkit::mapping::StepperSliceMapper> mapper;
  try {
    mapper.emplace(*lidar, slice);
  } catch (const travkit::Error&) {
    return 0;  // invalid SliceParams or scale: documented
  }
  check(mapper->to_points(readings.data(), readings.size()) == n_valid);
  std::size_t k = 0;
  for (const StepperReading& r : readings) {
    if (valid(lidar_params, r)) check(mapper->converted()[k++] == lidar->to_cartesian(r));
  }
  check_quantiser(mapper->converted(), slice.scale, PointQuantiser::Rounding::kFloor);
  check_quantiser(mapper->converted(), slice.scale, PointQuantiser::Rounding::kTruncate);

  if (!grid) return 0;
  try {
    const travkit::mapping::SliceMapStats stats = mapper->build(readings, pose, *grid);
    check(stats.readings == readings.size() && stats.valid_readings == n_valid);
    check(stats.points <= stats.valid_readings && stats.duplicates <= stats.valid_readings);
    check(stats.points == mapper->points().size());
    check(stats.insertion.points_in_band + stats.insertion.points_ignored == stats.points);
    check(grid->ignored_updates() == 0);
    travkit_fuzz::check_cells(*grid);
  } catch (const travkit::Error&) {
    // A pose with a non-finite entry: documented.
  }
  return 0;
}
