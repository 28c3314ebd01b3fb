find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area folder (tests/engine, tests/dsl, ...); its sources are
# the folder's .cpp files (tests/install holds outside projects, built by its script). Tests that read ../shared skip when it is absent.
file(GLOB areas CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${areas})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "support" AND NOT area STREQUAL "golden" AND NOT area STREQUAL "data" AND NOT area STREQUAL "install" AND NOT area STREQUAL "docs" AND NOT area STREQUAL "fuzz"
     AND (TARGET loci_example_mug_search OR NOT area STREQUAL "examples"))
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(srcs)
      set(exe loci_tests_${area})
      add_executable(${exe} ${srcs})
      target_include_directories(${exe} PRIVATE ${LOCI_ROOT})
      target_link_libraries(${exe} PRIVATE $<$<STREQUAL:${area},bindings>:loci_c> loci_sim loci_learn loci_search loci_map loci_scene loci_physics loci_perception loci_geometry loci_kb loci_dsl loci_engine GTest::gtest_main GTest::gmock)
      target_compile_definitions(${exe} PRIVATE
        LOCI_SOURCE_DIR="${LOCI_ROOT}"
        LOCI_SHARED_DIR="${LOCI_SHARED_DIR}"
        LOCI_CLI="$<TARGET_FILE:loci>")
      add_dependencies(${exe} loci)
      gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
    endif()
  endif()
endforeach()

# The compiled worked examples (examples/CMakeLists.txt), which tests/examples runs.
if(TARGET loci_tests_examples)
  target_compile_definitions(loci_tests_examples PRIVATE LOCI_EXAMPLE_CPP="$<TARGET_FILE:loci_example_mug_search>"
                                                         LOCI_EXAMPLE_C="$<TARGET_FILE:loci_example_c_mug_search>")
  add_dependencies(loci_tests_examples loci_example_mug_search loci_example_c_mug_search)
endif()

# The malformed corpus bounds each CLI child's memory by its address space, which an ASan
# process cannot start under (its shadow memory); a sanitized build uses ASan's own
# memory limits instead (tests/malformed/test_malformed.cpp).
if(LOCI_SANITIZED AND TARGET loci_tests_malformed)
  target_compile_definitions(loci_tests_malformed PRIVATE LOCI_SANITIZED=1)
endif()

# Under ThreadSanitizer (LOCI_TSAN, scripts/build-tsan.sh): the engine's tests that run
# threads (junction tree and CalibratedTree readers, parallel BP and the thread pool,
# Gibbs chains, progress from several threads), linked with the engine alone so that the
# TSan build compiles only loci_engine and these files.
if(LOCI_TSAN)
  add_executable(loci_tests_threads
    engine/test_junction_tree_threads.cpp engine/test_junction_tree_progress.cpp
    engine/test_loopy_bp_schedules.cpp engine/test_gibbs_marginals.cpp)
  target_include_directories(loci_tests_threads PRIVATE ${LOCI_ROOT})
  target_link_libraries(loci_tests_threads PRIVATE loci_engine GTest::gtest_main)
endif()

# The fuzz targets, one per reader (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# The layout rules of docs/architecture.md (includes follow the rooms' links, file and
# function sizes, header comments), checked on the source tree.
find_program(LOCI_PYTHON3 python3)
if(LOCI_PYTHON3)
  add_test(NAME layout.rules COMMAND ${LOCI_PYTHON3} ${LOCI_ROOT}/scripts/check_layout.py ${LOCI_ROOT})
  set_tests_properties(layout.rules PROPERTIES LABELS layout)
  # The filter that lets Doxygen read the headers' // comments (cmake/LociApiDocs.cmake).
  add_test(NAME docs.doxygen_filter COMMAND ${LOCI_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_doxygen_filter.py ${LOCI_ROOT})
  set_tests_properties(docs.doxygen_filter PROPERTIES LABELS docs)
endif()

# The Python module, tested with plain Python against its own enumeration. In a sanitized
# build the module needs the ASan runtime, which the (uninstrumented) interpreter gets by
# LD_PRELOAD (loci_asan_preload); the CLI the tests call links its own and refuses a
# second, so python_checks.cli_env drops it there. Leak detection is off in the
# interpreter (loci_python_asan_options), the one place it is off (docs/limits.md): the
# stripped interpreter's allocations show as one bare frame, so its leaks at exit cannot
# be told from the module's; the C++ tests check the same library code for leaks.
set(loci_asan_preload "")
set(loci_python_asan_options "")
if(LOCI_SANITIZED AND TARGET loci_python)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so
                  OUTPUT_VARIABLE loci_asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${loci_asan_runtime}")
    message(FATAL_ERROR "no shared ASan runtime for the Python tests: ${loci_asan_runtime}")
  endif()
  set(loci_asan_preload "LD_PRELOAD=${loci_asan_runtime}")
  set(loci_python_asan_options "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
set(loci_python_env "PYTHONPATH=${LOCI_PYTHON_DIR}" ${loci_asan_preload})
if(TARGET loci_python)
  add_test(NAME python.bindings COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/test_python.py)
  set_tests_properties(python.bindings PROPERTIES ENVIRONMENT "${loci_python_env}" ENVIRONMENT_MODIFICATION "${loci_python_asan_options}" LABELS bindings)
  add_test(NAME python.map_and_scene
           COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/test_python_map_scene.py ${LOCI_ROOT}
                   $<TARGET_FILE:loci>)
  set_tests_properties(python.map_and_scene PROPERTIES ENVIRONMENT "${loci_python_env}" ENVIRONMENT_MODIFICATION "${loci_python_asan_options}" LABELS bindings)
  add_test(NAME python.search
           COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/test_python_search.py ${LOCI_ROOT}
                   $<TARGET_FILE:loci>)
  set_tests_properties(python.search PROPERTIES ENVIRONMENT "${loci_python_env}" ENVIRONMENT_MODIFICATION "${loci_python_asan_options}" LABELS bindings)
  # pip install . into a fresh venv and a staged system tree, reusing this build (about 10 s
  # of CPU, mostly pip and the venv; 1-3 minutes of wall time on a loaded machine).
  add_test(NAME python.package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bindings/run_python_package_test.sh ${CMAKE_BINARY_DIR} ${LOCI_ROOT}
                   ${LOCI_PYTHON_EXECUTABLE})
  set_tests_properties(python.package PROPERTIES ENVIRONMENT "${loci_asan_preload}" ENVIRONMENT_MODIFICATION "${loci_python_asan_options}" LABELS bindings SKIP_RETURN_CODE 77 TIMEOUT 300)
  # pip install from a copy of the source with no build: setup.py's own CMake build of the
  # module (about 10 minutes of CPU cold, 2 with ccache warm), so only with LOCI_TEST_PIP_FULL=1 in the
  # environment; skipped otherwise (docs/python.md).
  add_test(NAME python.pip_from_source
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bindings/run_pip_from_source_test.sh ${LOCI_ROOT} ${LOCI_PYTHON_EXECUTABLE})
  set_tests_properties(python.pip_from_source PROPERTIES LABELS bindings SKIP_RETURN_CODE 77 TIMEOUT 3600)
endif()

# The model-language example (examples/models) through the CLI, against an enumeration
# written in the test; the Python examples (examples/python) against the CLI.
if(LOCI_PYTHON3 AND LOCI_BUILD_EXAMPLES)
  add_test(NAME examples.model_language
           COMMAND ${LOCI_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/examples/test_model_example.py ${LOCI_ROOT} $<TARGET_FILE:loci>)
  set_tests_properties(examples.model_language PROPERTIES LABELS examples)
endif()
if(TARGET loci_python AND LOCI_BUILD_EXAMPLES)
  add_test(NAME examples.python
           COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/test_python_examples.py ${LOCI_ROOT}
                   $<TARGET_FILE:loci>)
  set_tests_properties(examples.python PROPERTIES ENVIRONMENT "${loci_python_env}" ENVIRONMENT_MODIFICATION "${loci_python_asan_options}" LABELS "examples;bindings")
endif()

# The installed package from a moved prefix, used by outside C++ and C projects.
if(TARGET loci_c)
  add_test(NAME install.outside_projects
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_COMMAND})
  set_tests_properties(install.outside_projects PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 170)
endif()
