# The API reference: `cmake --build build --target api-docs` writes build/docs/api/html
# from the public headers with Doxygen (Debian's doxygen; the target is absent without it).
# The headers keep plain // comments; scripts/doxygen_filter.py turns them into
# Doxygen's forms while it reads them.
find_package(Doxygen OPTIONAL_COMPONENTS dot)
if(NOT DOXYGEN_FOUND)
  message(STATUS "loci: doxygen not found, no api-docs target")
  return()
endif()
find_program(LOCI_DOXYGEN_PYTHON python3 REQUIRED)

set(DOXYGEN_PROJECT_NAME "loci")
set(DOXYGEN_PROJECT_BRIEF "Probabilistic inference for robots that reason about space")
set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/docs/api)
set(DOXYGEN_FILE_PATTERNS *.h *.md)
set(DOXYGEN_RECURSIVE YES)
set(DOXYGEN_EXTRACT_ALL YES)
set(DOXYGEN_EXTRACT_STATIC YES)
set(DOXYGEN_FULL_PATH_NAMES YES)
set(DOXYGEN_STRIP_FROM_PATH ${LOCI_ROOT})
set(DOXYGEN_STRIP_FROM_INC_PATH ${LOCI_ROOT})
set(DOXYGEN_FILTER_PATTERNS "*.h=${LOCI_DOXYGEN_PYTHON} ${LOCI_ROOT}/scripts/doxygen_filter.py")
set(DOXYGEN_USE_MDFILE_AS_MAINPAGE ${LOCI_ROOT}/README.md)
set(DOXYGEN_GENERATE_LATEX NO)
set(DOXYGEN_GENERATE_TREEVIEW YES)
set(DOXYGEN_HAVE_DOT ${DOXYGEN_DOT_FOUND})
# Class diagrams only: include and collaboration graphs of every header triple the run
# time and say less than docs/architecture.png.
set(DOXYGEN_INCLUDE_GRAPH NO)
set(DOXYGEN_INCLUDED_BY_GRAPH NO)
set(DOXYGEN_COLLABORATION_GRAPH NO)
set(DOXYGEN_DOT_IMAGE_FORMAT svg)
set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
set(DOXYGEN_QUIET YES)
set(DOXYGEN_WARN_LOGFILE ${CMAKE_BINARY_DIR}/docs/api-warnings.txt)

# The rooms' headers and the C API; tests, benches and the CLI's private headers are
# not API.
set(loci_api_dirs)
foreach(room engine dsl kb geometry perception physics scene map search learn viz sim bindings/c)
  list(APPEND loci_api_dirs ${LOCI_ROOT}/${room})
endforeach()
doxygen_add_docs(api-docs ${loci_api_dirs} ${LOCI_ROOT}/README.md ${LOCI_ROOT}/docs
                 WORKING_DIRECTORY ${LOCI_ROOT}
                 COMMENT "loci: writing the API reference to ${DOXYGEN_OUTPUT_DIRECTORY}/html")
