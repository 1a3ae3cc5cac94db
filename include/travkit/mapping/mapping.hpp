#pragma once
// Umbrella header of travkit's 2D mapping: the log-odds occupancy grid,
// ROS map_server map files, laser scan and 3D cloud insertion, the
// multi-layer map, the traversable area, paper 004's stepper-scanner
// pipeline (integer grid, slice map) and the per-floor maps of a building
// with the links between floors (paper 001 Sec. V-E) and their files.
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/floor_link.hpp"
#include "travkit/mapping/floor_map_files.hpp"
#include "travkit/mapping/floor_map_set.hpp"
#include "travkit/mapping/floor_map_set_params.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/multi_layer_map.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/point_quantiser.hpp"
#include "travkit/mapping/pose_history.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/stepper_slice_map.hpp"
#include "travkit/mapping/traversable_area.hpp"
