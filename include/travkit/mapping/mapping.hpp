#pragma once
// Umbrella header of travkit's 2D mapping: the log-odds occupancy grid,
// ROS map_server map files, laser scan insertion, the multi-layer map and
// the traversable area.
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/multi_layer_map.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/traversable_area.hpp"
