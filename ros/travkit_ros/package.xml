<?xml version="1.0"?>
<package format="2">
  <name>travkit_ros</name>
  <version>0.1.0</version>
  <description>
    ROS 1 nodes over travkit's Point-cloud Fast Filter: pff_node (PointCloud2 to LaserScan,
    in place of pointcloud_to_laserscan) and depth_pff_node (depth Image + CameraInfo to LaserScan,
    in place of depthimage_to_laserscan), and floor_node (FluidPressure to the current floor, its
    height and floor-change events, by travkit's barometric floor estimator). See docs/ros.md.
  </description>
  <maintainer email="travkit@example.invalid">travkit</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <!-- optional: pff_node's ~target_frame; the nodes build without it -->
  <depend>tf2_ros</depend>
</package>
