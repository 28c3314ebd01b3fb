# Pictures for people: PNG plots (cairo) and Graphviz DOT output.
file(GLOB_RECURSE viz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(viz_srcs)
  loci_library(loci_viz . PUBLIC loci_engine PRIVATE PkgConfig::CAIRO)
else()
  add_library(loci_viz INTERFACE)
endif()
