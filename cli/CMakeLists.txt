file(GLOB_RECURSE cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(loci ${cli_srcs})
target_include_directories(loci PRIVATE ${LOCI_ROOT})
target_link_libraries(loci PRIVATE loci_sim loci_viz loci_search loci_map loci_scene loci_perception loci_geometry loci_kb loci_dsl loci_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
