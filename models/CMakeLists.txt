# C++ drivers of the shipped models (scene reasoning, conceptual map); the model
# files themselves are data, found through LOCI_MODELS_DIR.
file(GLOB_RECURSE models_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(models_srcs)
  loci_library(loci_models . PUBLIC loci_dsl loci_kb loci_viz)
  target_compile_definitions(loci_models PRIVATE LOCI_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
else()
  add_library(loci_models INTERFACE)
  target_link_libraries(loci_models INTERFACE loci_dsl loci_kb loci_viz)
endif()
