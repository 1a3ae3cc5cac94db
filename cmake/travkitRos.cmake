# ROS 1 as Debian 12 ships it (roscpp and the message packages, found with
# pkg-config): the ROS 1 message tests and the nodes in ros/travkit_ros.
# The adapters in include/travkit/ros need none of it; they are tested over
# ROS 2-shaped structs whether or not ROS is installed.
#   PkgConfig::TRAVKIT_ROS1_MSGS  roscpp, sensor_msgs and nav_msgs, when all are found
#   TRAVKIT_BUILD_ROS             build the nodes (ros/travkit_ros) and their roscore test;
#                                 default ON when roscpp, sensor_msgs and std_msgs are found and
#                                 travkit is the top-level project
# Not when cross-compiling: pkg-config would hand the host's x86 libraries
# to the target's linker.
find_package(PkgConfig QUIET)
set(_travkit_ros_default OFF)
if(PkgConfig_FOUND AND NOT CMAKE_CROSSCOMPILING)
  pkg_check_modules(TRAVKIT_ROS1_MSGS QUIET IMPORTED_TARGET roscpp sensor_msgs nav_msgs)
  pkg_check_modules(TRAVKIT_ROS1_NODE QUIET roscpp sensor_msgs std_msgs)
  if(TRAVKIT_ROS1_NODE_FOUND AND TRAVKIT_IS_TOP_LEVEL)
    set(_travkit_ros_default ON)
  endif()
endif()
option(TRAVKIT_BUILD_ROS "Build the ROS 1 nodes in ros/travkit_ros (needs roscpp and sensor_msgs)"
       ${_travkit_ros_default})
if(TRAVKIT_BUILD_ROS AND NOT TRAVKIT_ROS1_NODE_FOUND)
  message(FATAL_ERROR "TRAVKIT_BUILD_ROS is ON but pkg-config finds no roscpp, sensor_msgs and std_msgs "
                      "(Debian: apt-get install libroscpp-dev libsensor-msgs-dev libstd-msgs-dev)")
endif()
