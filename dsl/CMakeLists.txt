# The model language. X3 stays behind dsl/parse.h, so nothing else includes Boost.
file(GLOB_RECURSE dsl_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(dsl_srcs)
  loci_library(loci_dsl . PUBLIC loci_engine nlohmann_json::nlohmann_json PRIVATE Boost::headers yaml-cpp)
else()
  add_library(loci_dsl INTERFACE)
  target_link_libraries(loci_dsl INTERFACE loci_engine)
endif()
