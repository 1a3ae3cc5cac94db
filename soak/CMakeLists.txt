# Long runs of the blocks a robot keeps running for days (docs/reliability.md).
# Each program checks its own figures and exits non-zero on a failed check:
# `scripts/soak` runs them at full length; ctest runs each with --quick.
function(travkit_add_soak name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE travkit::travkit travkit::sim travkit_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  if(TRAVKIT_BUILD_TESTS)
    add_test(NAME ${name}_quick COMMAND ${name} --quick)
    set_tests_properties(${name}_quick PROPERTIES LABELS soak)
  endif()
  set_property(GLOBAL APPEND PROPERTY TRAVKIT_SOAKS ${name})
endfunction()

travkit_add_soak(soak_pff soak_pff.cpp)
travkit_add_soak(soak_floors soak_floors.cpp)
travkit_add_soak(soak_amcl soak_amcl.cpp)

# `cmake --build . --target soak` builds them all (used by scripts/soak).
get_property(_travkit_soaks GLOBAL PROPERTY TRAVKIT_SOAKS)
add_custom_target(soak DEPENDS ${_travkit_soaks})
