#pragma once
// Umbrella header of travkit's simulator: rays, primitives and scenes, the
// ready scenes of papers 000 and 003, range noise, and the simulated
// VLP-16, depth camera, 2D LiDAR and stepper-motor LiDAR that cast into them,
// the auto-mapping loop of paper 003 run in those scenes with its scoring,
// and a building of several floors with a walk through it.
#include "travkit/sim/building.hpp"
#include "travkit/sim/building_plan.hpp"
#include "travkit/sim/building_route.hpp"
#include "travkit/sim/depth_camera_sim.hpp"
#include "travkit/sim/exploration/exploration_scoring.hpp"
#include "travkit/sim/exploration/sim_exploration_config.hpp"
#include "travkit/sim/exploration/simulated_exploration.hpp"
#include "travkit/sim/furniture.hpp"
#include "travkit/sim/lidar2d_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/ray.hpp"
#include "travkit/sim/sales_floor_scene.hpp"
#include "travkit/sim/scene.hpp"
#include "travkit/sim/scene_info.hpp"
#include "travkit/sim/scenes.hpp"
#include "travkit/sim/slab.hpp"
#include "travkit/sim/staircase.hpp"
#include "travkit/sim/stepper_lidar_sim.hpp"
#include "travkit/sim/vlp16_sim.hpp"
