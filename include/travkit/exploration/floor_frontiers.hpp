#pragma once
// Exploration of a building floor by floor: the frontier detector run on
// one floor's grid of a mapping::FloorMapSet, and that floor's known ways
// to other floors, so a planner can tell "this floor is done, go upstairs".
#include <cstddef>
#include <map>
#include <optional>
#include <type_traits>
#include <vector>

#include "travkit/core/grid.hpp"
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/valid_area.hpp"
#include "travkit/mapping/floor_map_set.hpp"

namespace travkit::exploration {

/// What is left to explore on one floor.
struct FloorFrontiers {
  int floor = 0;
  bool frontiers_remain = false;  ///< the detector kept at least one frontier region
  FrontierSet frontiers;          ///< the detector's result on this floor's grid
  std::vector<mapping::FloorLinkEnd> link_ends;  ///< the floor's ends of links, its ways to other floors
};

/// Each floor's valid area (paper 003 Sec. 4.2.2's polygon, drawn once per
/// floor, since floors differ in shape): frontiers outside it do not count,
/// so a floor is explored when none is left inside its polygon.
using FloorValidAreas = std::map<int, ValidArea>;

/// Runs `detector` (full detection: floors differ, so nothing carries over
/// from its previous call) on floor `floor`'s grid, classified by the
/// grid's own thresholds; nullopt when the set has no such floor. A floor
/// known only as a transition's start (fed mid-stream) has an empty grid
/// and so no frontier: nothing was seen there yet, not "done". With an
/// entry in `areas` for the floor, the detector searches inside it and gets
/// its own area back afterwards; without one, it keeps its own (none: the
/// whole grid).
template <class Grid>
[[nodiscard]] std::optional<FloorFrontiers> floor_frontiers(const mapping::BasicFloorMapSet<Grid>& set, int floor,
                                                            FrontierDetector& detector,
                                                            const FloorValidAreas& areas = {}) {
  const auto* map = set.find_floor(floor);
  if (!map) return std::nullopt;
  ClassifiedGrid classified;
  if constexpr (std::is_same_v<Grid, mapping::OccupancyGrid>) {
    classify(map->grid, classified);
  } else {
    const GridThresholds own = travkit::grid_thresholds(map->grid);
    classify(map->grid, ClassificationParams{own.free, own.occupied}, classified);
  }
  FloorFrontiers out;
  out.floor = floor;
  const auto area = areas.find(floor);
  if (area == areas.end()) {
    out.frontiers = detector.detect(classified);
  } else {
    std::optional<ValidArea> own = detector.valid_area();
    detector.set_valid_area(area->second);
    out.frontiers = detector.detect(classified);
    detector.set_valid_area(std::move(own));
  }
  out.frontiers_remain = !out.frontiers.empty();
  out.link_ends = set.link_ends(floor);
  return out;
}

/// floor_frontiers of the current floor; nullopt between floors or while
/// no floor is known.
template <class Grid>
[[nodiscard]] std::optional<FloorFrontiers> current_floor_frontiers(const mapping::BasicFloorMapSet<Grid>& set,
                                                                    FrontierDetector& detector,
                                                                    const FloorValidAreas& areas = {}) {
  const std::optional<int> floor = set.current_floor();
  if (!floor) return std::nullopt;
  return floor_frontiers(set, *floor, detector, areas);
}

/// floor_frontiers of every floor of the set, in floor id order.
template <class Grid>
[[nodiscard]] std::vector<FloorFrontiers> all_floor_frontiers(const mapping::BasicFloorMapSet<Grid>& set,
                                                              FrontierDetector& detector,
                                                              const FloorValidAreas& areas = {}) {
  std::vector<FloorFrontiers> out;
  for (const auto& entry : set.floors()) out.push_back(*floor_frontiers(set, entry.first, detector, areas));
  return out;
}

}  // namespace travkit::exploration
