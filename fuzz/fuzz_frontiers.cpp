// Frontier detection over arbitrary small grids (up to 64 x 64) and valid
// areas: a nav_msgs-style grid classified with thresholds from the input,
// a median filter size and region limits (travkit::Error when invalid), a
// polygon (travkit::Error when not simple), full detection, then a series
// of cell edits each followed by an incremental update(), which must give
// exactly what a fresh full detect() of the edited map gives (documented
// in frontier_detector.hpp). Goal selection runs on the result.
//
// Input: u8 width, u8 height (each mod 64, + 1), u8 median size, u8
// min_region_cells, u8 flags, f32 free / occupied thresholds when flags
// bit 0, u8 vertex count (mod 9) and per vertex two i8 cell coordinates
// (raw f64 pairs when flags bit 1), width * height i8 cells, then edits:
// u8 i, u8 j, u8 w, u8 h, i8 value (a rectangle set to one value).
#include <cstdint>
#include <optional>
#include <vector>

#include "fuzz_input.hpp"
#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/goal_selection.hpp"

namespace {

using namespace travkit::exploration;

bool same(const FrontierSet& a, const FrontierSet& b) {
  if (a.cells != b.cells || a.regions.size() != b.regions.size()) return false;
  if (a.frontier_cells != b.frontier_cells || a.dropped_regions != b.dropped_regions ||
      a.outside_area_cells != b.outside_area_cells) {
    return false;
  }
  for (std::size_t r = 0; r < a.regions.size(); ++r) {
    const FrontierRegion &x = a.regions[r], &y = b.regions[r];
    if (x.first != y.first || x.cell_count != y.cell_count || x.goal_cell != y.goal_cell) return false;
  }
  return true;
}

void check_set(const ClassifiedGrid& map, const ClassifiedGrid& filtered, const FrontierSet& set) {
  using travkit_fuzz::check;
  std::size_t cells = 0;
  for (const FrontierRegion& r : set.regions) {
    check(r.first == cells && r.cell_count >= 1);
    cells += r.cell_count;
    check(filtered.contains(r.goal_cell.x(), r.goal_cell.y()));
    check(is_frontier_cell(filtered, r.goal_cell.x(), r.goal_cell.y()));
  }
  check(cells == set.cells.size());
  for (const std::uint32_t c : set.cells) check(c < map.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const int width = in.take<std::uint8_t>() % 64 + 1;
  const int height = in.take<std::uint8_t>() % 64 + 1;
  FrontierParams params;
  params.median_size = in.take<std::uint8_t>() % 17;  // even sizes and 0, 16 are invalid
  params.region_size.min_region_cells = in.take<std::uint8_t>() % 8;
  const std::uint8_t flags = in.take<std::uint8_t>();
  ClassificationParams thresholds;
  if ((flags & 1u) != 0) {
    thresholds.free_threshold = in.take<float>();
    thresholds.occupied_threshold = in.take<float>();
  }
  const double resolution = 0.25;
  const travkit::Pose2 origin{-1.0, -2.0, (flags & 4u) != 0 ? 0.5 : 0.0};
  std::vector<Eigen::Vector2d> polygon(in.take<std::uint8_t>() % 9);
  for (Eigen::Vector2d& v : polygon) {
    if ((flags & 2u) != 0) {
      v = Eigen::Vector2d(in.take<double>(), in.take<double>());
    } else {
      v = Eigen::Vector2d(in.take<std::int8_t>() * resolution, in.take<std::int8_t>() * resolution);
    }
  }
  std::vector<std::int8_t> cells(std::size_t(width) * std::size_t(height));
  for (std::int8_t& c : cells) c = in.take<std::int8_t>();
  const RosGridView ros{width, height, resolution, origin, cells.data()};

  std::optional<FrontierDetector> detector, reference;
  try {
    detector.emplace(params);
    reference.emplace(params);
  } catch (const travkit::Error&) {
    return 0;  // invalid median size or region limits: documented
  }
  std::optional<ValidArea> area;
  if (!polygon.empty()) {
    try {
      area.emplace(polygon);
    } catch (const travkit::Error&) {
      // Fewer than 3 vertices, not finite, zero area or self-intersecting: documented.
    }
  }
  detector->set_valid_area(area);
  reference->set_valid_area(area);
  ClassifiedGrid map;
  try {
    classify(ros, thresholds, map);
  } catch (const travkit::Error&) {
    return 0;  // invalid thresholds: documented
  }
  check_set(map, detector->filtered(), detector->detect(map));
  travkit_fuzz::check(same(detector->frontiers(), reference->detect(map)));

  GoalSelector selector;
  for (int edit = 0; edit < 8 && in.remaining() > 0; ++edit) {
    const int i0 = in.take<std::uint8_t>() % (width + 2) - 1, j0 = in.take<std::uint8_t>() % (height + 2) - 1;
    const int w = in.take<std::uint8_t>() % 8, h = in.take<std::uint8_t>() % 8;
    const std::int8_t value = in.take<std::int8_t>();
    const CellWindow changed{i0, j0, i0 + w, j0 + h};
    const CellWindow inside = changed.clipped(width, height);
    for (int j = inside.j_begin; j < inside.j_end; ++j) {
      for (int i = inside.i_begin; i < inside.i_end; ++i) cells[std::size_t(j) * std::size_t(width) + std::size_t(i)] = value;
    }
    classify_window(ros, thresholds, changed, map);
    const FrontierSet& incremental = detector->update(map, changed);
    check_set(map, detector->filtered(), incremental);
    travkit_fuzz::check(same(incremental, reference->detect(map)));
    const Eigen::Vector2d robot = map.cell_center(i0 < 0 ? 0 : i0 % width, j0 < 0 ? 0 : j0 % height);
    try {
      const GoalChoice choice = selector.choose(map, incremental, robot, 0.01 * (value & 63));
      if (choice.goal) travkit_fuzz::check(choice.goal->region < incremental.regions.size());
    } catch (const travkit::Error&) {
      travkit_fuzz::invariant_failed();  // the radius is finite and >= 0
    }
  }
  return 0;
}
