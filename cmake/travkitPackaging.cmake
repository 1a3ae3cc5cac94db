# Install rules that are not CMake's own: the pkg-config file, and the CPack
# settings of the Debian package travkit-dev. Included from CMakeLists.txt
# when TRAVKIT_INSTALL is on; TRAVKIT_DATA_DIR is set there.

# pkg-config: travkit is header-only, so the file is arch-independent and
# goes to share/pkgconfig, beside share/cmake/travkit. It is written at
# install time, from cmake/travkit.pc.in, so that its prefix is the prefix of
# that install (cmake --install --prefix, or /usr inside cpack's staging
# tree) rather than CMAKE_INSTALL_PREFIX of the configure step.
set(TRAVKIT_PKGCONFIG_DIR ${CMAKE_INSTALL_DATADIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(_travkit_pc_includedir "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  # Relative to ${prefix}, so that pkg-config --define-prefix relocates it.
  set(_travkit_pc_includedir "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
install(CODE "
  set(PROJECT_DESCRIPTION [==[${PROJECT_DESCRIPTION}]==])
  set(PROJECT_VERSION [==[${PROJECT_VERSION}]==])
  set(TRAVKIT_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(TRAVKIT_PC_INCLUDEDIR [==[${_travkit_pc_includedir}]==])
  configure_file([==[${CMAKE_CURRENT_SOURCE_DIR}/cmake/travkit.pc.in]==]
                 [==[${CMAKE_CURRENT_BINARY_DIR}/travkit.pc]==] @ONLY)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/travkit.pc DESTINATION ${TRAVKIT_PKGCONFIG_DIR})

# CPack, only when travkit is the top-level project (a parent project's
# packages are its own business). `cpack -G DEB` in the build directory
# writes travkit-dev_<version>_all.deb, installing under /usr.
if(NOT TRAVKIT_IS_TOP_LEVEL)
  return()
endif()

set(TRAVKIT_PACKAGE_MAINTAINER "travkit developers <dev@travkit.invalid>"
  CACHE STRING "Maintainer field of the Debian package (Name <email>)")

set(CPACK_PACKAGE_NAME travkit-dev)
set(CPACK_PACKAGE_VENDOR "the travkit authors")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "${TRAVKIT_PACKAGE_MAINTAINER}")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)

set(CPACK_DEBIAN_PACKAGE_NAME travkit-dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # travkit-dev_0.1.0_all.deb
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TRAVKIT_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3)")
# The optional adapters travkit::pcl and travkit::octomap.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libpcl-dev, liboctomap-dev")
# The extended description; CPack puts CPACK_PACKAGE_DESCRIPTION_SUMMARY
# before it as the synopsis line, and indents and wraps it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "travkit turns the clouds of a 3D LiDAR or depth camera into laser scans and
traversability maps that a robot of a given height can trust (the Point-cloud
Fast Filter), with sensor geometry, occupancy and multi-layer maps, floor
detection, frontier exploration and pose blocks, and a simulator with ground
truth. Header-only C++17; depends on Eigen only. This package holds the
headers, the CMake package (find_package(travkit)) and a pkg-config file.")

# `make package_source`: the sources without build trees and outputs.
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_PACKAGE_FILE_NAME travkit-${PROJECT_VERSION})
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build/" "/demo-output/" "/\\\\.cache/")

include(CPack)
