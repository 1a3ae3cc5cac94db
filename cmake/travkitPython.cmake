# Decides TRAVKIT_BUILD_PYTHON. Python and pybind11 are looked for only when
# the option could be on, so a C++-only configure never depends on them; an
# explicit -DTRAVKIT_BUILD_PYTHON=ON without them is an error, not a silent
# skip.
set(_travkit_python_default OFF)
if(TRAVKIT_IS_TOP_LEVEL AND NOT DEFINED TRAVKIT_BUILD_PYTHON AND NOT CMAKE_CROSSCOMPILING)
  find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(_travkit_python_default ON)
  endif()
endif()
option(TRAVKIT_BUILD_PYTHON "Build the travkit Python package (needs pybind11 and Python 3 development files)"
       ${_travkit_python_default})

if(TRAVKIT_BUILD_PYTHON)
  find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  # Where `cmake --install <build> --component python --prefix <prefix>`
  # puts the package, relative to the prefix: the layout of a virtual
  # environment (python3 -m venv) and of a plain prefix on PYTHONPATH.
  # Debian's /usr/local wants lib/python3.X/dist-packages instead.
  set(TRAVKIT_PYTHON_INSTALL_DIR
      "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
      CACHE STRING "Install directory of the travkit Python package, relative to the install prefix")
  message(STATUS "travkit: Python package for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
endif()
