# libFuzzer harnesses (OSMAG_BUILD_FUZZERS=ON, clang only). Built by tools/fuzz.sh with
# CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" and OSMAG_SANITIZE=ON, so that the library
# code is instrumented for coverage and ASan + UBSan; each harness links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OSMAG_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(OSMAG_FUZZ_LIBS_fuzz_reader osmag_io)
set(OSMAG_FUZZ_LIBS_fuzz_model osmag_model)
set(OSMAG_FUZZ_LIBS_fuzz_validate osmag_validation)
set(OSMAG_FUZZ_LIBS_fuzz_plan osmag_planning)
set(OSMAG_FUZZ_LIBS_fuzz_grid osmag_generation)
set(OSMAG_FUZZ_LIBS_fuzz_pairs osmag_merge)
set(OSMAG_FUZZ_LIBS_fuzz_places osmag_interop)
set(OSMAG_FUZZ_LIBS_fuzz_prepared osmag_planning osmag_mapgen)
foreach(harness fuzz_reader fuzz_model fuzz_validate fuzz_plan fuzz_grid fuzz_pairs fuzz_places fuzz_prepared)
  add_executable(${harness} ${CMAKE_CURRENT_SOURCE_DIR}/${harness}.cpp)
  target_link_libraries(${harness} PRIVATE ${OSMAG_FUZZ_LIBS_${harness}} osmag_warnings)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
