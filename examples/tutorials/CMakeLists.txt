# Numbered tutorials (issue 13): short programs a user copies, each built and
# run on the bundled data by ctest (tests tutorial_*).
#
# A tutorial links what a user's program links, travkit::travkit, plus our
# private warning flags: no example helpers, no simulator.
set(_data ${PROJECT_SOURCE_DIR}/tests/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR})

# travkit_add_tutorial(<file stem> <arguments...>): the program
# tutorial_<stem> from <stem>.cpp, and a test of the same name that runs it
# with the arguments; it passes when the program exits with 0.
function(travkit_add_tutorial stem)
  add_executable(tutorial_${stem} ${stem}.cpp)
  target_link_libraries(tutorial_${stem} PRIVATE travkit::travkit travkit_warnings)
  set_property(GLOBAL APPEND PROPERTY TRAVKIT_EXAMPLES tutorial_${stem})
  add_test(NAME tutorial_${stem} COMMAND tutorial_${stem} ${ARGN})
endfunction()

travkit_add_tutorial(01_pff_from_pcd ${_data}/vlp16_indoor_room.pcd)
travkit_add_tutorial(02_pff_from_pointcloud2 ${_data}/vlp16_indoor_room.pcd)
travkit_add_tutorial(03_grid_from_scans ${_data}/mit-csail.clf ${_out}/csail_map.yaml)
travkit_add_tutorial(04_frontiers_on_map_file ${_data}/willow-2010-02-18-0.10.yaml)
travkit_add_tutorial(05_floors_from_pressure_csv ${_data}/baro/falcon911_phone_elevator_ssw_a_1_11.csv)
travkit_add_tutorial(06_amcl_on_log ${_data}/mit-csail.clf ${_out}/csail_map.yaml)

# Tutorial 6 localises on the map tutorial 3 writes.
set_tests_properties(tutorial_03_grid_from_scans PROPERTIES FIXTURES_SETUP tutorial_csail_map)
set_tests_properties(tutorial_06_amcl_on_log PROPERTIES FIXTURES_REQUIRED tutorial_csail_map)
