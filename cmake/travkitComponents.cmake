# Shared by the build tree (CMakeLists.txt) and the installed package
# (travkitConfig.cmake), so both give travkit::pcl, travkit::octomap and
# travkit::png the same usage requirements.

# travkit_find_optional(<Package> <AUTO|ON|OFF> [find_package args...])
# OFF: not looked for. AUTO: looked for quietly. ON: required.
macro(travkit_find_optional package mode)
  if("${mode}" STREQUAL "ON")
    find_package(${package} REQUIRED ${ARGN})
  elseif(NOT "${mode}" STREQUAL "OFF")
    find_package(${package} QUIET ${ARGN})
  endif()
endmacro()

function(travkit_link_pcl target)
  target_link_libraries(${target} INTERFACE travkit::travkit ${PCL_LIBRARIES})
  target_include_directories(${target} SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
endfunction()

# OctoMap exports un-namespaced targets (octomap, octomath); consumers only
# ever see travkit::octomap.
function(travkit_link_octomap target)
  if(TARGET octomap AND TARGET octomath)
    target_link_libraries(${target} INTERFACE travkit::travkit octomap octomath)
  else()
    target_link_libraries(${target} INTERFACE travkit::travkit ${OCTOMAP_LIBRARIES})
  endif()
  target_include_directories(${target} SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
endfunction()

# The PNG depth-image reader (travkit/io/png_depth.hpp) calls libpng, so a
# program that includes it must link libpng: FindPNG's PNG::PNG (which
# brings zlib).
function(travkit_link_png target)
  target_link_libraries(${target} INTERFACE travkit::travkit PNG::PNG)
endfunction()
