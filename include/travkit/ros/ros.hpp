#pragma once
// Message adapters for ROS 1 and ROS 2, with no ROS include of their own:
// each template reads the members a message type has (docs/ros.md).
#include "travkit/ros/cloud_to_scan.hpp"
#include "travkit/ros/depth_image.hpp"
#include "travkit/ros/depth_to_scan.hpp"
#include "travkit/ros/floors.hpp"
#include "travkit/ros/laser_scan.hpp"
#include "travkit/ros/occupancy_grid.hpp"
#include "travkit/ros/pointcloud2.hpp"
#include "travkit/ros/stamp.hpp"
