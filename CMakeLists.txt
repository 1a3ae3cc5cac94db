cmake_minimum_required(VERSION 3.16)

# The version lives in include/travkit/version.hpp only; read it from there.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/travkit/version.hpp" _travkit_version_lines
     REGEX "^#define TRAVKIT_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_line IN LISTS _travkit_version_lines)
  string(REGEX REPLACE "^#define TRAVKIT_VERSION_([A-Z]+) ([0-9]+)$" "\\1;\\2" _pair "${_line}")
  list(GET _pair 0 _part)
  list(GET _pair 1 _number)
  set(_travkit_version_${_part} ${_number})
endforeach()

# C is enabled because PCL's CMake config (through VTK::mpi) needs it.
project(travkit
  VERSION ${_travkit_version_MAJOR}.${_travkit_version_MINOR}.${_travkit_version_PATCH}
  DESCRIPTION "Header-only building blocks for 2.5D indoor mapping on low-cost robots"
  LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(TRAVKIT_IS_TOP_LEVEL ON)
else()
  set(TRAVKIT_IS_TOP_LEVEL OFF)
endif()

option(TRAVKIT_BUILD_TESTS "Build travkit's tests" ${TRAVKIT_IS_TOP_LEVEL})
option(TRAVKIT_BUILD_BENCHMARKS "Build travkit's benchmarks" ${TRAVKIT_IS_TOP_LEVEL})
option(TRAVKIT_BUILD_EXAMPLES "Build travkit's examples" ${TRAVKIT_IS_TOP_LEVEL})
option(TRAVKIT_BUILD_SOAK "Build travkit's long-run (soak) programs" ${TRAVKIT_IS_TOP_LEVEL})
option(TRAVKIT_INSTALL "Generate travkit's install rules" ${TRAVKIT_IS_TOP_LEVEL})
option(TRAVKIT_WERROR "Treat warnings as errors in travkit's own tests, benchmarks and examples" OFF)
set(TRAVKIT_WITH_PCL AUTO CACHE STRING "Build the travkit::pcl adapter target: AUTO, ON or OFF")
set(TRAVKIT_WITH_OCTOMAP AUTO CACHE STRING "Build the travkit::octomap adapter target: AUTO, ON or OFF")
set(TRAVKIT_WITH_PNG AUTO CACHE STRING "Build the travkit::png target (PNG depth images, libpng): AUTO, ON or OFF")
set_property(CACHE TRAVKIT_WITH_PCL PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE TRAVKIT_WITH_OCTOMAP PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE TRAVKIT_WITH_PNG PROPERTY STRINGS AUTO ON OFF)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(travkit INTERFACE)
add_library(travkit::travkit ALIAS travkit)
target_include_directories(travkit INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(travkit INTERFACE cxx_std_17)
target_link_libraries(travkit INTERFACE Eigen3::Eigen)

# The simulator with ground truth (scenes, simulated sensors, the auto-mapping
# loop) is a component of its own: travkit::travkit never puts its headers on
# a user's include path, and find_package(travkit COMPONENTS sim) adds them.
add_library(travkit_sim INTERFACE)
add_library(travkit::sim ALIAS travkit_sim)
set_target_properties(travkit_sim PROPERTIES EXPORT_NAME sim)
target_include_directories(travkit_sim INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/travkit-sim>)
target_link_libraries(travkit_sim INTERFACE travkit)

# Optional adapters: each is looked for only when not switched OFF, and the
# same functions build the targets here and in the installed package config.
include(cmake/travkitComponents.cmake)
travkit_find_optional(PCL "${TRAVKIT_WITH_PCL}" COMPONENTS common io)
if(PCL_FOUND)
  add_library(travkit_pcl INTERFACE)
  add_library(travkit::pcl ALIAS travkit_pcl)
  travkit_link_pcl(travkit_pcl)
endif()
travkit_find_optional(octomap "${TRAVKIT_WITH_OCTOMAP}")
if(octomap_FOUND)
  add_library(travkit_octomap INTERFACE)
  add_library(travkit::octomap ALIAS travkit_octomap)
  travkit_link_octomap(travkit_octomap)
endif()
travkit_find_optional(PNG "${TRAVKIT_WITH_PNG}")
if(PNG_FOUND)
  add_library(travkit_png INTERFACE)
  add_library(travkit::png ALIAS travkit_png)
  travkit_link_png(travkit_png)
endif()

# The Python package `travkit` (pybind11 + numpy): on by default when
# travkit is the top-level project and pybind11 and Python's development
# files are found (Debian: pybind11-dev, python3-dev); the C++ library never
# needs them. Pass -DPython3_EXECUTABLE=/usr/bin/python3 to pick the
# interpreter whose numpy the tests use.
include(cmake/travkitPython.cmake)

# ROS 1 (Debian's roscpp): the ROS 1 message tests and, behind
# TRAVKIT_BUILD_ROS, the nodes of ros/travkit_ros; never part of the install.
include(cmake/travkitRos.cmake)

if(TRAVKIT_BUILD_TESTS OR TRAVKIT_BUILD_BENCHMARKS OR TRAVKIT_BUILD_EXAMPLES OR TRAVKIT_BUILD_SOAK
   OR TRAVKIT_BUILD_PYTHON OR TRAVKIT_BUILD_ROS)
  include(cmake/travkitWarnings.cmake)
endif()

if(TRAVKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRAVKIT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(TRAVKIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TRAVKIT_BUILD_SOAK)
  add_subdirectory(soak)
endif()
if(TRAVKIT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(TRAVKIT_BUILD_ROS)
  add_subdirectory(ros/travkit_ros)
endif()

# The API reference (target `docs`, when Doxygen is found); only at the top
# level, where the name cannot clash with a parent project's own `docs`.
if(TRAVKIT_IS_TOP_LEVEL)
  include(cmake/travkitDocs.cmake)
endif()

if(TRAVKIT_INSTALL)
  include(CMakePackageConfigHelpers)
  # Header-only with INTERFACE targets only: the CMake package is
  # arch-independent, so it goes to share/cmake (find_package looks there),
  # never to a multiarch lib/<triplet>/cmake that GNUInstallDirs picks for
  # the prefix /usr on Debian.
  set(TRAVKIT_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/travkit)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS travkit EXPORT travkitTargets)
  install(EXPORT travkitTargets NAMESPACE travkit:: DESTINATION ${TRAVKIT_CMAKE_DIR})
  # The simulator in its own include root and export set, read by the
  # package config only when the sim component is asked for.
  install(DIRECTORY sim/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/travkit-sim)
  install(TARGETS travkit_sim EXPORT travkitSimTargets)
  install(EXPORT travkitSimTargets NAMESPACE travkit:: DESTINATION ${TRAVKIT_CMAKE_DIR})
  configure_package_config_file(cmake/travkitConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/travkitConfig.cmake
    INSTALL_DESTINATION ${TRAVKIT_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/travkitConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/travkitConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/travkitConfigVersion.cmake
    cmake/travkitComponents.cmake
    DESTINATION ${TRAVKIT_CMAKE_DIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/travkit)
  # pkg-config file (share/pkgconfig/travkit.pc) and CPack (cpack -G DEB).
  include(cmake/travkitPackaging.cmake)
endif()
