# osmag._core, the compiled half of the Python package, and the package's Python files,
# assembled in ${PROJECT_BINARY_DIR}/python/osmag/ (importable from the build) and installed
# into the interpreter's site-packages below the install prefix.
file(GLOB OSMAG_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO of the module (the archives it links are not LTO objects; a plain link
# is faster on small machines).
pybind11_add_module(osmag_python MODULE NO_EXTRAS ${OSMAG_PYTHON_SOURCES})
set(OSMAG_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/osmag)
set_target_properties(osmag_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${OSMAG_PYTHON_PACKAGE_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(osmag_python PRIVATE osmag nlohmann_json::nlohmann_json osmag_warnings)
# Keep the static libraries' symbols (CGAL, libxml2 glue, …) out of the module's dynamic
# symbol table: another extension module with its own copies cannot clash with them.
target_link_options(osmag_python PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python part, copied at configure time (configure_file re-runs CMake when one of
# them changes).
set(OSMAG_PYTHON_FILES __init__.py __init__.pyi _core.pyi py.typed)
foreach(file IN LISTS OSMAG_PYTHON_FILES)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/osmag/${file} ${OSMAG_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# site-packages relative to the prefix: the interpreter's default scheme (Debian's
# posix_local: /usr/local/lib/python3.X/dist-packages → lib/python3.X/dist-packages, on
# sys.path for the default prefix /usr/local), else the path below sys.prefix.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); b = next((b for b in ('/usr/local', sys.prefix) if p.startswith(b + os.sep)), None); print(os.path.relpath(p, b) if b else 'lib/python%d.%d/site-packages' % sys.version_info[:2], end='')"
  OUTPUT_VARIABLE _osmag_site_packages RESULT_VARIABLE _osmag_site_rc)
if(NOT _osmag_site_rc EQUAL 0 OR _osmag_site_packages STREQUAL "")
  set(_osmag_site_packages lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(OSMAG_PYTHON_INSTALL_DIR ${_osmag_site_packages} CACHE STRING
    "Where `cmake --install` puts the Python package osmag, relative to the install prefix")
install(TARGETS osmag_python LIBRARY DESTINATION ${OSMAG_PYTHON_INSTALL_DIR}/osmag)
foreach(file IN LISTS OSMAG_PYTHON_FILES)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/osmag/${file} DESTINATION ${OSMAG_PYTHON_INSTALL_DIR}/osmag)
endforeach()
