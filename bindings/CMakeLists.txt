# C API (static library loci_c), built always, and the Python module `loci` (pybind11),
# built with LOCI_BUILD_PYTHON (the C API's tests do not depend on it).
add_library(loci_c STATIC c/loci_c_api.cpp c/loci_map_c_api.cpp c/loci_search_c_api.cpp)
target_include_directories(loci_c PUBLIC $<BUILD_INTERFACE:${LOCI_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/loci>)
set_target_properties(loci_c PROPERTIES EXPORT_NAME c)
add_library(loci::c ALIAS loci_c)
# Only what the entry points use: the engine (loci.h), the conceptual map (loci_map.h) and
# object search (loci_search.h).
target_link_libraries(loci_c PUBLIC loci_search loci_map loci_perception loci_geometry loci_kb loci_engine)

if(NOT LOCI_BUILD_PYTHON)
  return()
endif()

# Debian's interpreter, which matches Debian's python3-dev headers.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB loci_python_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/*.cpp)
pybind11_add_module(loci_python NO_EXTRAS ${loci_python_srcs})
# The package `loci` is laid out in build/python/loci as it is installed (setup.py copies
# it from here): the extension loci._loci, the Python files of python/loci and, for the
# wheel, share/loci. From build/python/loci/_loci.so the data root build/share/loci is
# two levels up, where engine/base/data_files.h looks.
set(LOCI_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
file(MAKE_DIRECTORY ${LOCI_PYTHON_DIR}/loci)
set_target_properties(loci_python PROPERTIES OUTPUT_NAME _loci LIBRARY_OUTPUT_DIRECTORY ${LOCI_PYTHON_DIR}/loci)
file(GLOB loci_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/loci/*)
foreach(f IN LISTS loci_python_files)
  get_filename_component(name ${f} NAME)
  file(CREATE_LINK ${f} ${LOCI_PYTHON_DIR}/loci/${name} SYMBOLIC)
endforeach()
target_include_directories(loci_python PRIVATE ${LOCI_ROOT})
# Only what the module binds: engine, the model language, map (with the knowledge base),
# scene reasoning and object search; no sim/ or viz/ (and so no cairo).
target_link_libraries(loci_python PRIVATE loci_search loci_map loci_scene loci_perception loci_geometry loci_kb loci_dsl loci_engine)
set(LOCI_PYTHON_DIR ${LOCI_PYTHON_DIR} PARENT_SCOPE)
set(LOCI_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
target_compile_definitions(loci_python PRIVATE LOCI_VERSION="${PROJECT_VERSION}")
