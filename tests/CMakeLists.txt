find_package(Catch2 REQUIRED)
include(Catch)

# Shared Catch2 main and test support (fixture and real-map paths, skips, the CLI runner).
add_library(osmag_test_support STATIC main.cpp support/support.cpp)
target_link_libraries(osmag_test_support PUBLIC Catch2::Catch2 nlohmann_json::nlohmann_json osmag_warnings)
target_include_directories(osmag_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Only support.cpp uses these: changing one (e.g. -DOSMAG_REAL_DATA_DIR=…) rebuilds one file.
target_compile_definitions(osmag_test_support PRIVATE
  OSMAG_REAL_DATA_DIR="${OSMAG_REAL_DATA_DIR}"
  OSMAG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  OSMAG_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  OSMAG_CLI="$<TARGET_FILE:osmag_cli>"
  OSMAG_BINARY_DIR="${PROJECT_BINARY_DIR}")

# What a module's test program links besides its module: the maps built in code (library
# osmag_mapgen, tools/generator) for the property and adversarial tests.
set(OSMAG_TEST_EXTRA_model osmag_mapgen)
set(OSMAG_TEST_EXTRA_validation osmag_mapgen)
set(OSMAG_TEST_EXTRA_planning osmag_mapgen)
# The suggestion tests check edited maps with the validator (a test-only dependency).
set(OSMAG_TEST_EXTRA_passages osmag_validation)
# The cli program runs build/bin/osmag on maps of every kind, including the planning tests'
# building (tests/planning/building_map.cpp) and generated maps.
set(OSMAG_TEST_EXTRA_cli osmag osmag_mapgen)
# The generation tests validate and plan on the maps they generate (test-only) and
# rasterise generated campuses.
set(OSMAG_TEST_EXTRA_generation osmag_validation osmag_planning osmag_mapgen)
# The alignment and linking tests use the generated campus (and plan on it: test-only).
set(OSMAG_TEST_EXTRA_merge osmag_mapgen osmag_planning osmag_validation)
# The costs tests compare threads on the generated campus.
set(OSMAG_TEST_EXTRA_costs osmag_mapgen)
# The interop tests read the generated campus.
set(OSMAG_TEST_EXTRA_interop osmag_mapgen)
set(OSMAG_TEST_SOURCES_cli
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/building_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/planning_support.cpp)

# One test program per module: tests/<module>/*.cpp → osmag-test-<module>. A module's tests
# link only that module (and what it depends on), so each module builds and tests on its
# own; every test that runs build/bin/osmag is in tests/cli. A test case that skips (its
# real map or tool is absent, support.hpp) exits with 77: ctest reports it as skipped.
foreach(module core io model geojson render geometry validation passages costs planning generation merge interop cli)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT test_sources)
    continue()
  endif()
  add_executable(osmag-test-${module} ${test_sources} ${OSMAG_TEST_SOURCES_${module}})
  target_link_libraries(osmag-test-${module} PRIVATE osmag_test_support ${OSMAG_TEST_EXTRA_${module}})
  if(module STREQUAL "cli")
    add_dependencies(osmag-test-cli osmag_cli)
    target_compile_definitions(osmag-test-cli PRIVATE OSMAG_PROJECT_VERSION="${PROJECT_VERSION}")
  elseif(TARGET osmag_${module})
    target_link_libraries(osmag-test-${module} PRIVATE osmag_${module})
  else()
    target_link_libraries(osmag-test-${module} PRIVATE osmag)
  endif()
  catch_discover_tests(osmag-test-${module} TEST_PREFIX "${module}."
    PROPERTIES LABELS ${module} SKIP_RETURN_CODE 77
    EXTRA_ARGS --warn NoAssertions)
endforeach()
# Nav2's occupancy grids sit beside the real maps (tests/generation, GRID_OR_SKIP).
if(TARGET osmag-test-generation)
  target_compile_definitions(osmag-test-generation PRIVATE OSMAG_GRID_DATA_DIR="${OSMAG_REAL_DATA_DIR}/../grids")
endif()

# The Python generators of tests/fixtures give exactly the committed fixtures.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME fixtures.generators_reproduce
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/check_generators.py
          ${CMAKE_CURRENT_BINARY_DIR}/fixture-generators)
set_tests_properties(fixtures.generators_reproduce PROPERTIES LABELS fixtures)

# Every test name reaches its binary intact (a ';' in a name made ctest run nothing and pass).
add_test(NAME meta.test_names_run_under_ctest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.py ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(meta.test_names_run_under_ctest PROPERTIES LABELS meta)

# The exported package works from an install prefix.
add_test(NAME package.find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-test -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS package)
