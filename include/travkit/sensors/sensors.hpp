#pragma once
// Umbrella header of travkit's sensor models: spherical conventions, the
// Velodyne VLP-16, pinhole depth cameras, planar LiDARs, paper 004's
// stepper-motor LiDAR, and IMU tilt correction.
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sensors/lidar2d.hpp"
#include "travkit/sensors/spherical.hpp"
#include "travkit/sensors/stepper_lidar.hpp"
#include "travkit/sensors/tilt.hpp"
#include "travkit/sensors/vlp16.hpp"
