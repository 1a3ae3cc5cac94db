# API reference: `cmake --build <dir> --target docs` renders the comments of
# include/travkit with Doxygen into <dir>/docs/html. The target exists only
# when Doxygen is found, is not part of `all`, and fails when Doxygen warns
# (every warning is also written to <dir>/docs/doxygen-warnings.log).
# scripts/check-docs builds it and checks that the log is empty.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "travkit: Doxygen not found, no 'docs' target")
  return()
endif()

set(DOXYGEN_PROJECT_NAME travkit)
set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
set(DOXYGEN_PROJECT_BRIEF "${PROJECT_DESCRIPTION}")
set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/docs)
set(DOXYGEN_FILE_PATTERNS *.hpp)
set(DOXYGEN_RECURSIVE YES)
# Show includes as users write them: <travkit/core/angles.hpp>.
set(DOXYGEN_FULL_PATH_NAMES YES)
# The simulator component's headers have their own root, sim/include.
set(DOXYGEN_STRIP_FROM_PATH ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)
set(DOXYGEN_STRIP_FROM_INC_PATH ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)
# The headers document with /// comments; their first sentence is the brief.
set(DOXYGEN_JAVADOC_AUTOBRIEF YES)
# Policy: every public entity is listed, documented or not, and an
# undocumented one is not a warning (self-explanatory members and
# parameters stay uncommented). Wrong documentation is a warning: a \param
# that names no parameter, an unknown command, a broken reference, bad
# markup.
set(DOXYGEN_EXTRACT_ALL YES)
set(DOXYGEN_EXTRACT_STATIC YES)
set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
set(DOXYGEN_WARN_NO_PARAMDOC NO)
# A function may document only its non-obvious parameters (the headers do).
set(DOXYGEN_WARN_IF_INCOMPLETE_DOC NO)
set(DOXYGEN_WARN_IF_DOC_ERROR YES)
set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
set(DOXYGEN_WARN_LOGFILE ${CMAKE_CURRENT_BINARY_DIR}/docs/doxygen-warnings.log)
# Implementation details are not API.
set(DOXYGEN_EXCLUDE_SYMBOLS detail)
set(DOXYGEN_GENERATE_HTML YES)
set(DOXYGEN_GENERATE_LATEX NO)
set(DOXYGEN_GENERATE_TREEVIEW YES)
set(DOXYGEN_QUIET YES)
# The library is C++17; preprocess so that macros in signatures resolve.
set(DOXYGEN_ENABLE_PREPROCESSING YES)
set(DOXYGEN_SEARCH_INCLUDES YES)
set(DOXYGEN_INCLUDE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)

doxygen_add_docs(docs ${CMAKE_CURRENT_SOURCE_DIR}/include/travkit ${CMAKE_CURRENT_SOURCE_DIR}/sim/include/travkit
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "travkit: API reference into ${DOXYGEN_OUTPUT_DIRECTORY}/html")
