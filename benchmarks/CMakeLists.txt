find_package(benchmark REQUIRED)

# travkit_add_benchmark(<name> <source>): Release flags come from the build
# type; nothing CPU-specific (-march) is added, robots run on other CPUs.
function(travkit_add_benchmark name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE travkit::travkit travkit::sim travkit_warnings benchmark::benchmark benchmark::benchmark_main)
endfunction()

travkit_add_benchmark(bench_point_access bench_point_access.cpp)
travkit_add_benchmark(bench_pff bench_pff.cpp)
travkit_add_benchmark(bench_pff_stages bench_pff_stages.cpp)
travkit_add_benchmark(bench_mapping bench_mapping.cpp)
travkit_add_benchmark(bench_floors bench_floors.cpp)
travkit_add_benchmark(bench_frontiers bench_frontiers.cpp)
travkit_add_benchmark(bench_amcl bench_amcl.cpp)
# The real-log replay reads a bundled gzip CARMEN log (zlib comes with libpng-dev).
find_package(ZLIB REQUIRED)
target_link_libraries(bench_amcl PRIVATE ZLIB::ZLIB)
target_include_directories(bench_amcl PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
target_compile_definitions(bench_amcl PRIVATE TRAVKIT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
travkit_add_benchmark(bench_localization_ekf bench_localization_ekf.cpp)
if(TARGET travkit::octomap)
  travkit_add_benchmark(bench_octomap bench_octomap.cpp)
  target_link_libraries(bench_octomap PRIVATE travkit::octomap)
endif()
# Instruction counts per point under callgrind (benchmarks/count_instructions.sh).
add_executable(pff_instructions pff_instructions.cpp)
target_link_libraries(pff_instructions PRIVATE travkit::travkit travkit::sim travkit_warnings)
