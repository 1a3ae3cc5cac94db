# travkit_ros: ROS 1 nodes over travkit's header-only library. Builds three ways:
#   - inside travkit's build (TRAVKIT_BUILD_ROS, add_subdirectory from the top level),
#   - alone with plain CMake:  cmake -S ros/travkit_ros -B build/ros  (finds an
#     installed travkit, or this repository's sources two levels up),
#   - in a catkin workspace (catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3).
# Never part of travkit's header-only install.
cmake_minimum_required(VERSION 3.16)
project(travkit_ros LANGUAGES CXX)

if(NOT TARGET travkit::travkit)
  find_package(travkit QUIET)
  if(NOT travkit_FOUND)
    # This repository's own headers; travkit is not the top level here, so
    # its tests, examples and ROS nodes stay off. The real path, since a
    # catkin workspace usually links the package into its src/.
    get_filename_component(_travkit_ros_dir "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
    get_filename_component(_travkit_root "${_travkit_ros_dir}/../.." ABSOLUTE)
    if(NOT EXISTS "${_travkit_root}/include/travkit/version.hpp")
      message(FATAL_ERROR "travkit_ros: travkit not found: install it (cmake --install) and set "
                          "CMAKE_PREFIX_PATH, or build from inside travkit's repository")
    endif()
    add_subdirectory(${_travkit_root} ${CMAKE_CURRENT_BINARY_DIR}/travkit EXCLUDE_FROM_ALL)
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(TRAVKIT_ROS_ROSCPP REQUIRED IMPORTED_TARGET roscpp sensor_msgs std_msgs)

if(CATKIN_DEVEL_PREFIX)  # set by catkin_make / catkin build
  find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs std_msgs)
  catkin_package(CATKIN_DEPENDS roscpp sensor_msgs std_msgs)
endif()

# tf2_ros (Debian: libtf2-ros-dev) for pff_node's ~target_frame. Optional:
# without it pff_node builds and refuses ~target_frame at start-up.
option(TRAVKIT_ROS_USE_TF2 "Give pff_node ~target_frame through tf2_ros when pkg-config finds it" ON)
set(TRAVKIT_ROS_HAVE_TF2 0)
if(TRAVKIT_ROS_USE_TF2)
  pkg_check_modules(TRAVKIT_ROS_TF2 QUIET IMPORTED_TARGET tf2_ros)
  if(TRAVKIT_ROS_TF2_FOUND)
    set(TRAVKIT_ROS_HAVE_TF2 1)
  else()
    message(STATUS "travkit_ros: tf2_ros not found (Debian: libtf2-ros-dev): pff_node without ~target_frame")
  endif()
endif()

foreach(_node IN ITEMS pff_node depth_pff_node floor_node)
  add_executable(${_node} src/${_node}.cpp)
  target_link_libraries(${_node} PRIVATE travkit::travkit PkgConfig::TRAVKIT_ROS_ROSCPP)
  if(TARGET travkit_warnings)
    target_link_libraries(${_node} PRIVATE travkit_warnings)
  endif()
  if(CATKIN_DEVEL_PREFIX)
    install(TARGETS ${_node} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
endforeach()
target_compile_definitions(pff_node PRIVATE TRAVKIT_ROS_HAVE_TF2=${TRAVKIT_ROS_HAVE_TF2})
if(TRAVKIT_ROS_HAVE_TF2)
  target_link_libraries(pff_node PRIVATE PkgConfig::TRAVKIT_ROS_TF2)
endif()
if(CATKIN_DEVEL_PREFIX)
  install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()

# The test against a real roscore (label ros): bags built from the bundled
# data and played with rosbag into the nodes (pff_node also with
# ~target_frame when it has tf2_ros), compared with the library's own result
# (scan_reference, floor_reference, elevator_reference) bit for bit. Skipped (exit 77) when
# roscore, rospy or rosbag is missing.
option(TRAVKIT_ROS_BUILD_TESTS "Build and register the nodes' test against a real roscore" ON)
if(TRAVKIT_ROS_BUILD_TESTS)
  enable_testing()
  foreach(_reference IN ITEMS scan floor elevator)
    add_executable(travkit_ros_${_reference}_reference test/${_reference}_reference.cpp)
    target_link_libraries(travkit_ros_${_reference}_reference PRIVATE travkit::travkit)
    if(TARGET travkit_warnings)
      target_link_libraries(travkit_ros_${_reference}_reference PRIVATE travkit_warnings)
    endif()
  endforeach()
  add_test(NAME ros_nodes_against_roscore
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/roscore_test.sh $<TARGET_FILE_DIR:pff_node>
                   $<TARGET_FILE:travkit_ros_scan_reference> ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/data
                   $<TARGET_FILE:travkit_ros_floor_reference> $<TARGET_FILE:travkit_ros_elevator_reference>)
  set_tests_properties(ros_nodes_against_roscore PROPERTIES LABELS ros SKIP_RETURN_CODE 77 TIMEOUT 240
                       ENVIRONMENT TRAVKIT_ROS_TF2=${TRAVKIT_ROS_HAVE_TF2})
endif()
