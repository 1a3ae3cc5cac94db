// mapping::insert_scan and mapping::mark_hits with every number from the
// input: grid geometry, InsertionParams (validate() may throw
// travkit::Error), the scan header (range_min, range_max, angles; +inf and
// NaN included), the ranges and the sensor pose. Both calls may throw
// travkit::Error for what their comments list (parameters, a bad header, a
// non-finite pose); any other NaN, inf or absurd range or pose must be
// skipped or clipped, never cast to int cells out of range. Each
// beam lands in exactly one of hit / cleared / ignored, insert_scan only
// touches cells inside the grid, and every cell keeps finite log-odds
// within the clamps.
//
// Input: the grid of grid_input.hpp, u8 flags (bit 0: no_return_clear_m,
// bit 1: clear_from_m, each a raw float; bit 2: also mark_hits, with
// depth_m a raw double after the pose; bit 3: mark_hits keeps only even
// beams), angle_min, angle_increment, range_min, range_max as raw floats,
// the pose x, y, yaw as raw doubles, then the ranges as raw floats (at most
// 256 beams).
#include <cstdint>
#include <optional>
#include <vector>

#include "fuzz_input.hpp"
#include "grid_input.hpp"
#include "travkit/mapping/scan_insertion.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using travkit_fuzz::check;
  travkit_fuzz::Input in(data, size);
  std::optional<travkit::mapping::OccupancyGrid> grid = travkit_fuzz::take_grid(in);
  const std::uint8_t flags = in.take<std::uint8_t>();
  travkit::mapping::InsertionParams params;
  if ((flags & 1u) != 0) params.no_return_clear_m = in.take<float>();
  if ((flags & 2u) != 0) params.clear_from_m = in.take<float>();
  travkit::LaserScan scan;
  scan.angle_min = in.take<float>();
  scan.angle_increment = in.take<float>();
  scan.range_min = in.take<float>();
  scan.range_max = in.take<float>();
  const travkit::Pose2 pose = travkit_fuzz::take_pose2(in);
  const bool marks = (flags & 4u) != 0;
  const double depth_m = marks ? in.take<double>() : 0.0;
  const bool even_only = (flags & 8u) != 0;
  while (in.remaining() >= sizeof(float) && scan.ranges.size() < 256) scan.ranges.push_back(in.take<float>());
  if (!scan.ranges.empty()) {
    scan.angle_max = scan.angle(scan.ranges.size() - 1);
  }
  if (!grid) return 0;

  const std::size_t w = std::size_t(grid->width()), h = std::size_t(grid->height());
  try {
    const travkit::mapping::InsertionStats stats = travkit::mapping::insert_scan(*grid, scan, pose, params);
    check(stats.beams_hit + stats.beams_cleared + stats.beams_ignored == scan.ranges.size());
    check(stats.beams_outside <= stats.beams_hit + stats.beams_cleared);
    // A segment inside a w x h box crosses at most w + h - 1 cells.
    check(stats.cells_updated <= (stats.beams_hit + stats.beams_cleared) * (w + h));
    check(grid->ignored_updates() == 0);  // rays stop at the border
    travkit_fuzz::check_cells(*grid);
  } catch (const travkit::Error&) {
    // Invalid InsertionParams, scan header or pose: documented.
  }
  if (marks) {
    try {
      const std::size_t marked = travkit::mapping::mark_hits(
          *grid, scan, pose, [even_only](std::size_t k) { return !even_only || k % 2 == 0; }, depth_m);
      check(marked <= scan.ranges.size() * (w + h));
      travkit_fuzz::check_cells(*grid);
    } catch (const travkit::Error&) {
      // A negative or non-finite depth_m: documented.
    }
  }
  return 0;
}
