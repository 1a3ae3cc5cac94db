find_package(PNG REQUIRED)

# zlib comes with libpng-dev; the examples read gzip CARMEN logs with it.
find_package(ZLIB REQUIRED)
add_library(travkit_example_common STATIC common/png_writer.cpp common/carmen_file.cpp)
target_include_directories(travkit_example_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(travkit_example_common PUBLIC travkit::travkit PRIVATE PNG::PNG ZLIB::ZLIB travkit_warnings)

# travkit_add_example(<name> <source> [SIM]): an example program linked like a
# user's; SIM adds the simulator component and the papers' experiments
# (examples/experiments/), which only the paper reproductions use.
function(travkit_add_example name source)
  cmake_parse_arguments(PARSE_ARGV 2 _example "SIM" "" "")
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE travkit::travkit travkit_example_common travkit_warnings)
  if(_example_SIM)
    target_link_libraries(${name} PRIVATE travkit::sim)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set_property(GLOBAL APPEND PROPERTY TRAVKIT_EXAMPLES ${name})
endfunction()

travkit_add_example(render_scenes render_scenes.cpp SIM)
travkit_add_example(pff_scan pff_scan.cpp)
# pff_scan reads 16-bit PNG depth images (travkit/io/png_depth.hpp).
if(TARGET travkit::png)
  target_link_libraries(pff_scan PRIVATE travkit::png)
else()
  target_link_libraries(pff_scan PRIVATE PNG::PNG)
endif()
travkit_add_example(simulate_cloud simulate_cloud.cpp SIM)
travkit_add_example(table4 table4.cpp SIM)
travkit_add_example(sales_floor_layers sales_floor_layers.cpp SIM)
travkit_add_example(stepper_slice stepper_slice.cpp SIM)
travkit_add_example(floor_log floor_log.cpp SIM)
travkit_add_example(floor_trace_eval floor_trace_eval.cpp SIM)
travkit_add_example(building_floors building_floors.cpp SIM)
travkit_add_example(auto_mapping auto_mapping.cpp SIM)
travkit_add_example(map_from_log map_from_log.cpp)
travkit_add_example(amcl_log amcl_log.cpp)

add_subdirectory(tutorials)

include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)

# `cmake --build . --target examples` builds every example (used by scripts/demo).
get_property(_travkit_examples GLOBAL PROPERTY TRAVKIT_EXAMPLES)
add_custom_target(examples DEPENDS ${_travkit_examples})
