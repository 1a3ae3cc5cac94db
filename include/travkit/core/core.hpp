#pragma once
// Umbrella header of travkit's core: errors, angles, poses, points, clouds, scans,
// seeded random draws.
#include "travkit/core/angles.hpp"
#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/point_traits.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/core/seeded_random.hpp"
#include "travkit/core/strided_reader.hpp"
