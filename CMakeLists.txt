cmake_minimum_required(VERSION 3.18)
project(osmag VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact-geometry engine for osmAG area-graph maps")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(OSMAG_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(OSMAG_BUILD_TESTS "Build the test suite" ON)
option(OSMAG_BUILD_BENCHMARKS "Build osmag-bench" ON)
option(OSMAG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OSMAG_BUILD_FUZZERS "Build the libFuzzer harnesses in tools/fuzz (needs clang)" OFF)
option(OSMAG_MIMALLOC "Link the osmag tool with mimalloc (Debian's libmimalloc-dev); off under sanitizers" ON)
# The real maps the tests and benchmarks use when they are there (tests that need them are
# reported by ctest as skipped when they are not).
set(OSMAG_REAL_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH
    "Folder of the real osmAG maps used by tests and benchmarks")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(LibXml2 REQUIRED)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
# GeographicLib ships no CMake config on Debian (its Find module sits off CMake's path):
# pkg-config finds it everywhere, here and in osmagConfig.cmake.
pkg_check_modules(OSMAG_GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
# The render module draws SVG itself and rasterises it to PNG with librsvg + cairo.
pkg_check_modules(OSMAG_RENDER_DEPS REQUIRED IMPORTED_TARGET librsvg-2.0 cairo libpng zlib)
# The generation module reads map_server YAML and PGM / PNG occupancy grids.
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
# core's checksums (the prepared planner file) are XXH3 from libxxhash.
pkg_check_modules(OSMAG_XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# One source for the version: project(VERSION) → include/osmag/version.hpp in the build
# tree (installed with the headers; target osmag::version, part of osmag::osmag),
# osmag --version and osmagConfigVersion.cmake.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/osmag/version.hpp @ONLY)
add_library(osmag_version INTERFACE)
add_library(osmag::version ALIAS osmag_version)
set_target_properties(osmag_version PROPERTIES EXPORT_NAME version)
target_include_directories(osmag_version INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_library(osmag_warnings INTERFACE)
target_compile_options(osmag_warnings INTERFACE -Wall -Wextra
  $<$<BOOL:${OSMAG_WARNINGS_AS_ERRORS}>:-Werror>)
if(OSMAG_SANITIZE)
  target_compile_options(osmag_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(osmag_warnings INTERFACE -fsanitize=address,undefined)
endif()

# One static library per module (include/osmag/<module> mirrored in src/<module>), each
# linking only the modules to its left: core → io (no CGAL) → model → geojson → render;
# model → geometry → {validation (which writes GeoJSON too), passages, costs, generation};
# costs → planning; passages → merge (Eigen); planning → interop. osmag::osmag is all of them.
set(OSMAG_MODULES core io model geojson render geometry validation passages costs planning generation merge interop)
set(OSMAG_DEPS_core Threads::Threads)
set(OSMAG_DEPS_io osmag_core)
set(OSMAG_DEPS_model osmag_io)
set(OSMAG_DEPS_geojson osmag_model)
set(OSMAG_DEPS_geometry osmag_model CGAL::CGAL)
set(OSMAG_DEPS_validation osmag_geometry osmag_geojson)
set(OSMAG_DEPS_passages osmag_geometry)
set(OSMAG_DEPS_costs osmag_geometry)
set(OSMAG_DEPS_planning osmag_costs)
set(OSMAG_DEPS_generation osmag_geometry)
set(OSMAG_DEPS_merge osmag_passages)
set(OSMAG_DEPS_interop osmag_planning osmag_geojson)
set(OSMAG_DEPS_render osmag_geojson)
set(OSMAG_MODULE_TARGETS)
foreach(module IN LISTS OSMAG_MODULES)
  file(GLOB module_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${module}/*.cpp)
  if(NOT module_sources)
    continue()
  endif()
  add_library(osmag_${module} STATIC ${module_sources})
  add_library(osmag::${module} ALIAS osmag_${module})
  set_target_properties(osmag_${module} PROPERTIES EXPORT_NAME ${module} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(osmag_${module} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(osmag_${module} PUBLIC ${OSMAG_DEPS_${module}}
    PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:osmag_warnings>)
  list(APPEND OSMAG_MODULE_TARGETS osmag_${module})
endforeach()
target_link_libraries(osmag_core PRIVATE PkgConfig::OSMAG_XXHASH)
# The prepared planner file records the osmag version that wrote it.
target_link_libraries(osmag_planning PRIVATE osmag_version)
if(TARGET osmag_io)
  target_link_libraries(osmag_io PRIVATE LibXml2::LibXml2)
endif()
if(TARGET osmag_model)
  target_link_libraries(osmag_model PRIVATE PkgConfig::OSMAG_GEOGRAPHICLIB)
endif()

# The GeoJSON writer's API is nlohmann::json values.
if(TARGET osmag_geojson)
  target_link_libraries(osmag_geojson PUBLIC nlohmann_json::nlohmann_json)
endif()
if(TARGET osmag_render)
  target_link_libraries(osmag_render PRIVATE PkgConfig::OSMAG_RENDER_DEPS)
endif()
if(TARGET osmag_generation)
  target_link_libraries(osmag_generation PRIVATE yaml-cpp PNG::PNG)
endif()
# The merge module fits transforms with Eigen (header-only: nothing to link or export).
if(TARGET osmag_merge)
  target_link_libraries(osmag_merge PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
endif()

add_library(osmag INTERFACE)
add_library(osmag::osmag ALIAS osmag)
set_target_properties(osmag PROPERTIES EXPORT_NAME osmag)
target_link_libraries(osmag INTERFACE ${OSMAG_MODULE_TARGETS} osmag_version)

# Command-line tool: one file per subcommand; each registers itself (src/cli/command.hpp).
file(GLOB OSMAG_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(osmag_cli ${OSMAG_CLI_SOURCES})
set_target_properties(osmag_cli PROPERTIES OUTPUT_NAME osmag)
target_link_libraries(osmag_cli PRIVATE osmag CLI11::CLI11 nlohmann_json::nlohmann_json osmag_warnings)
# The tool, not the library, picks the allocator: on a 100,000-area campus glibc's malloc
# and its page faults were a third of the load (docs/planning.md, "Scale"). Sanitizers
# bring their own allocator, so they build without it.
if(OSMAG_MIMALLOC AND NOT OSMAG_SANITIZE)
  find_package(mimalloc 2.0 CONFIG QUIET)
  if(mimalloc_FOUND)
    target_link_libraries(osmag_cli PRIVATE mimalloc)
    target_compile_definitions(osmag_cli PRIVATE OSMAG_WITH_MIMALLOC)
  else()
    message(WARNING "mimalloc not found (Debian: libmimalloc-dev, installed by tools/setup.sh): "
                    "the osmag tool uses the C library's malloc, and big maps load slower")
  endif()
endif()

# Map generator for benchmarks and property tests: the maps are built by a small library
# (tools/generator) that the tests link; osmag-generate writes them to files.
file(GLOB OSMAG_MAPGEN_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/generator/*.cpp)
add_library(osmag_mapgen STATIC ${OSMAG_MAPGEN_SOURCES})
target_include_directories(osmag_mapgen PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(osmag_mapgen PUBLIC osmag_model PRIVATE osmag_warnings)
add_executable(osmag-generate ${PROJECT_SOURCE_DIR}/tools/generate_map.cpp)
target_link_libraries(osmag-generate PRIVATE osmag_mapgen CLI11::CLI11 osmag_warnings)

if(OSMAG_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB OSMAG_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/bench/*.cpp)
  add_executable(osmag-bench ${OSMAG_BENCH_SOURCES})
  target_link_libraries(osmag-bench PRIVATE osmag osmag_mapgen benchmark::benchmark osmag_warnings)
  target_compile_definitions(osmag-bench PRIVATE
    OSMAG_REAL_DATA_DIR="${OSMAG_REAL_DATA_DIR}"
    OSMAG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

if(OSMAG_BUILD_FUZZERS AND EXISTS ${PROJECT_SOURCE_DIR}/tools/fuzz/CMakeLists.txt)
  add_subdirectory(tools/fuzz)
endif()

include(cmake/python.cmake)
if(OSMAG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install and export: find_package(osmag) → osmag::osmag.
install(TARGETS osmag osmag_version ${OSMAG_MODULE_TARGETS} EXPORT osmagTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS osmag_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/osmag DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/osmag/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/osmag)
install(EXPORT osmagTargets NAMESPACE osmag:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osmag)
configure_package_config_file(cmake/osmagConfig.cmake.in
  ${PROJECT_BINARY_DIR}/osmagConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osmag)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/osmagConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/osmagConfig.cmake ${PROJECT_BINARY_DIR}/osmagConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osmag)
