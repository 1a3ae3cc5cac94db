# A project that uses travkit the way a user would: an installed package
# found with find_package (default), or travkit's source tree added with
# add_subdirectory when CONSUMER_TRAVKIT_SOURCE_DIR is set.
cmake_minimum_required(VERSION 3.16)
project(travkit_consumer LANGUAGES C CXX)

set(CONSUMER_TRAVKIT_SOURCE_DIR "" CACHE PATH "travkit source tree to add_subdirectory instead of find_package")
option(CONSUMER_WITH_ADAPTERS "Also build a program using travkit::pcl and travkit::octomap" OFF)

if(CONSUMER_TRAVKIT_SOURCE_DIR)
  add_subdirectory(${CONSUMER_TRAVKIT_SOURCE_DIR} travkit)
else()
  find_package(travkit 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE travkit::travkit)

# The simulator is a component of its own: only travkit::sim sees it.
if(NOT CONSUMER_TRAVKIT_SOURCE_DIR)
  find_package(travkit REQUIRED COMPONENTS sim)
endif()
add_executable(consumer_sim sim.cpp)
target_link_libraries(consumer_sim PRIVATE travkit::sim)

if(CONSUMER_WITH_ADAPTERS)
  find_package(travkit REQUIRED COMPONENTS pcl octomap)
  add_executable(consumer_adapters adapters.cpp)
  target_link_libraries(consumer_adapters PRIVATE travkit::pcl travkit::octomap)
endif()
