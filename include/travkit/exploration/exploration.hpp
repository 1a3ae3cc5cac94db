#pragma once
// Umbrella header of travkit's exploration (paper 003 Sec. 4.2): cell
// classification, the median filter, frontier cells and regions, the valid
// area, full and incremental detection, passability, path distances, goal
// choice, the grid planner, and frontiers per floor of a
// mapping::FloorMapSet. The auto-mapping loop in the simulator and its
// scoring are in the sim component (travkit/sim/exploration/).
#include "travkit/exploration/classified_grid.hpp"
#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/distance_field.hpp"
#include "travkit/exploration/floor_frontiers.hpp"
#include "travkit/exploration/frontier_cells.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/frontier_regions.hpp"
#include "travkit/exploration/goal_selection.hpp"
#include "travkit/exploration/grid_planner.hpp"
#include "travkit/exploration/median_filter.hpp"
#include "travkit/exploration/passability.hpp"
#include "travkit/exploration/scan_window.hpp"
#include "travkit/exploration/valid_area.hpp"
