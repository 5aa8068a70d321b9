# The Python package's pytest suite as one ctest test (label python), run by the interpreter
# the module was built for, on the package in the build tree. pytest exits 5 when it
# collects no test, which ctest counts as a failure like any other non-zero exit: an empty
# or broken collection never passes. Tests that need the real maps skip themselves (and
# pytest's summary says so) when OSMAG_REAL_DATA_DIR has none.
set(OSMAG_PYTEST_ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OSMAG_REAL_DATA=${OSMAG_REAL_DATA_DIR};OSMAG_DATA_DIR=${PROJECT_SOURCE_DIR}/data;OSMAG_FIXTURE_DIR=${PROJECT_SOURCE_DIR}/tests/fixtures;OSMAG_CLI=$<TARGET_FILE:osmag_cli>;PYTHONDONTWRITEBYTECODE=1")
add_test(NAME python.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q -rs -m "not real" ${CMAKE_CURRENT_SOURCE_DIR})
# The tests on the real maps: exit 77 (skipped) when the maps are absent (conftest.py).
add_test(NAME python.pytest_real
  COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q -rs -m real ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest python.pytest_real PROPERTIES
  LABELS python
  ENVIRONMENT "${OSMAG_PYTEST_ENVIRONMENT}"
  TIMEOUT 600)
set_tests_properties(python.pytest_real PROPERTIES SKIP_RETURN_CODE 77)
