# The `travkit` Python package: one extension module, travkit._travkit,
# compiled from one translation unit per block (so each compiles in tens of
# seconds and a change to one block rebuilds one file), and the pure-Python
# package around it. The build tree is importable as it is:
#   PYTHONPATH=<build>/python python3 -c "import travkit"
set(TRAVKIT_PYTHON_SOURCES
  src/module.cpp
  src/core.cpp
  src/pff.cpp
  src/pff_frames.cpp
  src/sensors.cpp
  src/mapping.cpp
  src/floors.cpp
  src/exploration.cpp
  src/localization.cpp
  src/io.cpp
  src/sim.cpp)

# NO_EXTRAS: no link-time optimisation. LTO would compile every translation
# unit a second time at link time, serially, for no gain: the hot loops are
# inside travkit's headers, inlined into each binding already.
pybind11_add_module(_travkit MODULE NO_EXTRAS ${TRAVKIT_PYTHON_SOURCES})
target_link_libraries(_travkit PRIVATE travkit::travkit travkit::sim travkit_warnings)
target_include_directories(_travkit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(_travkit PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/travkit
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Release builds drop the symbol table, as pybind11's extras would.
  target_link_options(_travkit PRIVATE $<$<CONFIG:Release,MinSizeRel>:-s>)
endif()

# The pure-Python part, copied beside the module so the build tree is a
# package (configure_file re-runs the configure step when one changes).
set(TRAVKIT_PYTHON_PACKAGE_FILES
  __init__.py __init__.pyi py.typed
  pff.pyi sensors.pyi mapping.pyi floors.pyi exploration.pyi localization.pyi io.pyi sim.pyi)
foreach(_file IN LISTS TRAVKIT_PYTHON_PACKAGE_FILES)
  configure_file(travkit/${_file} ${CMAKE_CURRENT_BINARY_DIR}/travkit/${_file} COPYONLY)
endforeach()

# Installed only on request (EXCLUDE_FROM_ALL): the .deb of the header-only
# library stays architecture-independent, and the plain `cmake --install`
# of the C++ package is unchanged. Install with
#   cmake --install <build> --component python --prefix <venv or prefix>
install(TARGETS _travkit LIBRARY DESTINATION ${TRAVKIT_PYTHON_INSTALL_DIR}/travkit
        COMPONENT python EXCLUDE_FROM_ALL)
list(TRANSFORM TRAVKIT_PYTHON_PACKAGE_FILES PREPEND travkit/ OUTPUT_VARIABLE _travkit_python_files)
install(FILES ${_travkit_python_files} DESTINATION ${TRAVKIT_PYTHON_INSTALL_DIR}/travkit
        COMPONENT python EXCLUDE_FROM_ALL)

# The reference the tests compare the bindings with: the same computations
# written as a C++ user would, printing every float exactly (hex), and the
# C++ side of the binding-overhead benchmark.
add_executable(travkit_py_reference tests/reference.cpp)
target_link_libraries(travkit_py_reference PRIVATE travkit::travkit travkit::sim travkit_warnings)

if(TRAVKIT_BUILD_TESTS)
  set(_travkit_python_env
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1"
    "MPLBACKEND=Agg"
    "TRAVKIT_PY_REFERENCE=$<TARGET_FILE:travkit_py_reference>"
    "TRAVKIT_DATA_DIR=${PROJECT_SOURCE_DIR}/tests/data")
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${_travkit_python_env}" LABELS python)
  # Every script of examples/python on the bundled data, writing into the build tree.
  file(GLOB _travkit_python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(_example IN LISTS _travkit_python_examples)
    get_filename_component(_name ${_example} NAME_WE)
    set(_out ${CMAKE_CURRENT_BINARY_DIR}/example-output/${_name})
    add_test(NAME python_example_${_name}
             COMMAND ${Python3_EXECUTABLE} ${_example} --data ${PROJECT_SOURCE_DIR}/tests/data --out ${_out})
    set_tests_properties(python_example_${_name} PROPERTIES ENVIRONMENT "${_travkit_python_env}" LABELS python)
  endforeach()
endif()
