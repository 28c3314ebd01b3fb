cmake_minimum_required(VERSION 3.25)
project(loci VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LOCI_WERROR "Treat warnings as errors" OFF)
option(LOCI_BUILD_TESTS "Build the tests" ON)
option(LOCI_BUILD_BENCH "Build the benchmarks" ON)
option(LOCI_BUILD_PYTHON "Build the Python module" ON)
option(LOCI_BUILD_EXAMPLES "Build the worked examples of examples/ (docs/examples.md)" ON)
option(LOCI_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOCI_BUILD_FUZZ "Build tests/fuzz as libFuzzer targets (clang; implies LOCI_SANITIZE)" OFF)
option(LOCI_TSAN "Build with ThreadSanitizer; adds loci_tests_threads (scripts/build-tsan.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports std::string operator+ as overlapping memcpy (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(LOCI_WERROR)
  add_compile_options(-Werror)
endif()
# Sanitized builds (scripts/test.sh --sanitize, scripts/fuzz.sh) stop at the first UBSan
# report as ASan does; the fuzz build also gives libFuzzer every library's coverage.
if(LOCI_BUILD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LOCI_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(LOCI_SANITIZE OR LOCI_BUILD_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(LOCI_SANITIZED ON)  # for the targets that must know (tests/CMakeLists.txt)
endif()
if(LOCI_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# ThreadSanitizer cannot share a process with ASan, so it is a build of its own
# (build-tsan/), used only for the concurrent tests (tests/CMakeLists.txt).
if(LOCI_TSAN)
  if(LOCI_SANITIZE OR LOCI_BUILD_FUZZ)
    message(FATAL_ERROR "LOCI_TSAN cannot be combined with LOCI_SANITIZE or LOCI_BUILD_FUZZ")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Qhull REQUIRED)
find_package(NLopt REQUIRED)
# Debian 12's SuiteSparse 5.12 ships no CMake package: find AMD and CAMD directly.
find_path(SUITESPARSE_INCLUDE_DIR amd.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(SUITESPARSE_AMD_LIB amd REQUIRED)
find_library(SUITESPARSE_CAMD_LIB camd REQUIRED)
find_library(SUITESPARSE_CONFIG_LIB suitesparseconfig REQUIRED)
add_library(loci_suitesparse INTERFACE)
target_include_directories(loci_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(loci_suitesparse INTERFACE ${SUITESPARSE_AMD_LIB} ${SUITESPARSE_CAMD_LIB} ${SUITESPARSE_CONFIG_LIB})
set_target_properties(loci_suitesparse PROPERTIES EXPORT_NAME suitesparse)

# Every library target includes from the project root: #include "engine/graph/factor.h";
# installed, from <prefix>/include/loci (cmake/LociInstall.cmake).
set(LOCI_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(LOCI_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Shared benchmarks and reference (optional)")

# Sources of each library are the .cpp files of its folder (CONFIGURE_DEPENDS keeps
# the list fresh), so adding a class pair needs no CMake edit. loci_engine is also
# loci::engine, the name the installed package exports it under.
function(loci_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${LOCI_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/loci>)
  target_link_libraries(${name} ${ARGN})
  string(REPLACE "loci_" "" short ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
  add_library(loci::${short} ALIAS ${name})
  set_property(GLOBAL APPEND PROPERTY LOCI_ROOMS ${name})
endfunction()

# The shipped data, by path under the data root (engine/base/data_files.h): the text
# models, the default knowledge and the map demo's inputs. The build tree links them under
# build/share/loci, the layout an install gives <prefix>/share/loci, so that binaries find
# them the same way in both; installing them is install(FILES ...) of this list.
file(GLOB LOCI_MODEL_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.loci)
set(LOCI_DATA_FILES ${LOCI_MODEL_FILES} kb/default/conceptual-map.yaml kb/default/object-prototypes.json
    examples/map/floorplan.json examples/map/sensors.json examples/map/site-example.yaml)
foreach(data IN LISTS LOCI_DATA_FILES)
  set(link ${CMAKE_CURRENT_BINARY_DIR}/share/loci/${data})
  get_filename_component(dir ${link} DIRECTORY)
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${data} ${link} SYMBOLIC)
endforeach()

# The rooms, lowest first; a room includes only from rooms above it in this list.
add_subdirectory(engine)
add_subdirectory(dsl)
add_subdirectory(kb)
add_subdirectory(geometry)
add_subdirectory(perception)
add_subdirectory(physics)
add_subdirectory(scene)
add_subdirectory(map)
add_subdirectory(search)
add_subdirectory(learn)
add_subdirectory(viz)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(bindings)  # the C API always; the Python module with LOCI_BUILD_PYTHON
if(LOCI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
include(cmake/LociInstall.cmake)
include(cmake/LociApiDocs.cmake)
if(LOCI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LOCI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
