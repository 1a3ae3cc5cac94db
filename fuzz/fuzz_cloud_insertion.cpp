// mapping::CloudBandInserter with every number from the input: grid
// geometry, CloudBandParams (validate() may throw travkit::Error), a 6-DOF
// pose (roll, pitch, yaw or a raw 3 x 4 matrix; insert() throws
// travkit::Error for a non-finite one, as documented) and the points, NaN,
// inf, 1e38 and denormals included, over two frames into one grid (the
// per-cell stamps carry over). Every point lands in exactly one of
// in-band / ignored, each frame marks each cell at most once, insertion
// never touches a cell outside the grid and every cell keeps finite
// log-odds within the clamps.
//
// Input: the grid of grid_input.hpp, u8 flags (bit 0: z_min_m, z_max_m,
// range_max_m as raw floats follow; bit 1: clear_free_space off; bit 2: the
// pose is a raw 3 x 4 matrix of doubles, row by row, else x, y, z, roll,
// pitch, yaw as raw doubles; bit 3: a second pose for the second frame
// follows the first, else the first is used again), then x, y, z floats per
// point (at most 512 points).
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fuzz_input.hpp"
#include "pose_input.hpp"
#include "grid_input.hpp"
#include "travkit/mapping/cloud_insertion.hpp"

namespace {

using travkit_fuzz::take_pose3;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using travkit_fuzz::check;
  travkit_fuzz::Input in(data, size);
  std::optional<travkit::mapping::OccupancyGrid> grid = travkit_fuzz::take_grid(in);
  const std::uint8_t flags = in.take<std::uint8_t>();
  travkit::mapping::CloudBandParams params;
  if ((flags & 1u) != 0) {
    params.z_min_m = in.take<float>();
    params.z_max_m = in.take<float>();
    params.range_max_m = in.take<float>();
  }
  params.clear_free_space = (flags & 2u) == 0;
  const bool raw = (flags & 4u) != 0;
  const travkit::Pose3d first = take_pose3(in, raw);
  const travkit::Pose3d second = (flags & 8u) != 0 ? take_pose3(in, raw) : first;
  std::vector<Eigen::Vector3f> cloud;
  while (in.remaining() >= 3 * sizeof(float) && cloud.size() < 512) {
    const float x = in.take<float>(), y = in.take<float>();
    cloud.emplace_back(x, y, in.take<float>());
  }
  if (!grid) return 0;

  std::optional<travkit::mapping::CloudBandInserter> inserter;
  try {
    inserter.emplace(params);
  } catch (const travkit::Error&) {
    return 0;  // invalid CloudBandParams: documented
  }
  const std::size_t cells = std::size_t(grid->width()) * std::size_t(grid->height());
  for (const travkit::Pose3d* pose : {&first, &second}) {
    try {
      const travkit::mapping::CloudInsertionStats stats = inserter->insert(*grid, cloud, *pose);
      check(stats.points_in_band + stats.points_ignored == cloud.size());
      check(stats.obstacle_cells <= stats.points_in_band && stats.obstacle_cells <= cells);
      check(stats.free_cells + stats.obstacle_cells <= cells);
      if (!params.clear_free_space) check(stats.free_cells == 0);
      check(grid->ignored_updates() == 0);
      travkit_fuzz::check_cells(*grid);
    } catch (const travkit::Error&) {
      // A pose with a non-finite entry: documented.
    }
  }
  return 0;
}
