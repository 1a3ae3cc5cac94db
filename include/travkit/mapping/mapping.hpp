#pragma once
// Umbrella header of travkit's 2D mapping: the log-odds occupancy grid,
// ROS map_server map files and laser scan insertion.
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
