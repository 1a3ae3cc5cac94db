# A consumer whose project() enables C++ only, as most do, asking for the
# PCL adapter: travkit's package config must cope with Debian's PCL/VTK
# packaging, which needs the C language (see README, "PCL and C").
cmake_minimum_required(VERSION 3.16)
project(travkit_consumer_cxx_only LANGUAGES CXX)

find_package(travkit 0.1 REQUIRED COMPONENTS pcl)
add_executable(consumer_cxx_only pcl_only.cpp)
target_link_libraries(consumer_cxx_only PRIVATE travkit::pcl)
