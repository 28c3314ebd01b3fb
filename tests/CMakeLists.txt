find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area folder (tests/engine, tests/dsl, ...); its sources are
# the folder's .cpp files. Tests that read ../shared skip when it is absent.
file(GLOB areas CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${areas})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "support" AND NOT area STREQUAL "golden" AND NOT area STREQUAL "data")
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
    if(srcs)
      set(exe loci_tests_${area})
      add_executable(${exe} ${srcs})
      target_include_directories(${exe} PRIVATE ${LOCI_ROOT})
      target_link_libraries(${exe} PRIVATE $<$<STREQUAL:${area},bindings>:loci_c> loci_sim loci_search loci_map loci_scene loci_perception loci_geometry loci_kb loci_dsl loci_engine GTest::gtest_main GTest::gmock)
      target_compile_definitions(${exe} PRIVATE
        LOCI_SOURCE_DIR="${LOCI_ROOT}"
        LOCI_SHARED_DIR="${LOCI_SHARED_DIR}"
        LOCI_CLI="$<TARGET_FILE:loci>")
      add_dependencies(${exe} loci)
      gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
    endif()
  endif()
endforeach()

# The Python module, tested with plain Python against its own enumeration.
if(TARGET loci_python)
  add_test(NAME python.bindings COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/test_python.py)
  set_tests_properties(python.bindings PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:loci_python>" LABELS bindings)
  add_test(NAME python.map_and_scene
           COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/test_python_map_scene.py ${LOCI_ROOT}
                   $<TARGET_FILE:loci>)
  set_tests_properties(python.map_and_scene PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:loci_python>" LABELS bindings)
  add_test(NAME python.search
           COMMAND ${LOCI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/test_python_search.py ${LOCI_ROOT}
                   $<TARGET_FILE:loci>)
  set_tests_properties(python.search PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:loci_python>" LABELS bindings)
endif()
