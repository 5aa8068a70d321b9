# The Python package `osmag` (pybind11, docs/python.md): python/ builds the compiled core
# osmag._core into ${PROJECT_BINARY_DIR}/python/osmag/ next to the package's .py and .pyi
# files, so that `PYTHONPATH=build/python python3 -c "import osmag"` works from a build;
# tests/python runs its pytest suite in ctest (label python).
#
# Included before the tests block on purpose: it picks the interpreter (Debian's
# /usr/bin/python3 unless -DPython3_EXECUTABLE=… is given) before anything else looks for
# Python, so the module, its tests and the fixture generators all use one interpreter.

# The ASan build (tools/sanitize.sh) links instrumented archives, which a module loaded
# into an uninstrumented interpreter cannot use: no Python there.
if(OSMAG_SANITIZE)
  set(OSMAG_PYTHON OFF CACHE BOOL "Build the Python package osmag (pybind11)" FORCE)
  message(STATUS "osmag Python package: off (OSMAG_SANITIZE)")
  return()
endif()

# A pyenv (or other) python3 may come first on PATH without numpy and pytest; Debian's
# interpreter is the one python3-numpy, python3-pytest and pybind11-dev are built for.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
set(_osmag_python_missing "")
if(NOT Python3_Development.Module_FOUND)
  set(_osmag_python_missing "Python 3 headers (python3-dev)")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE _osmag_numpy_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _osmag_numpy_rc EQUAL 0)
    set(_osmag_python_missing "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
  else()
    find_package(pybind11 CONFIG QUIET)
    if(NOT pybind11_FOUND)
      set(_osmag_python_missing "pybind11 (pybind11-dev)")
    endif()
  endif()
endif()

if(_osmag_python_missing STREQUAL "")
  option(OSMAG_PYTHON "Build the Python package osmag (pybind11)" ON)
else()
  option(OSMAG_PYTHON "Build the Python package osmag (pybind11)" OFF)
  if(OSMAG_PYTHON)
    message(FATAL_ERROR "OSMAG_PYTHON is ON but ${_osmag_python_missing} was not found")
  endif()
  message(STATUS "osmag Python package: off (${_osmag_python_missing} not found; tools/setup.sh installs it)")
  return()
endif()
if(NOT OSMAG_PYTHON)
  message(STATUS "osmag Python package: off (OSMAG_PYTHON=OFF)")
  return()
endif()
message(STATUS "osmag Python package: on, for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

add_subdirectory(python)

if(OSMAG_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE _osmag_pytest_rc OUTPUT_QUIET ERROR_QUIET)
  if(_osmag_pytest_rc EQUAL 0)
    enable_testing()
    add_subdirectory(tests/python)
  else()
    message(STATUS "osmag Python tests: off (pytest for ${Python3_EXECUTABLE} not found: python3-pytest)")
  endif()
endif()
