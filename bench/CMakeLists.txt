find_package(benchmark REQUIRED)
# Each bench/*.cpp is one benchmark program; none is run by ctest.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${LOCI_ROOT})
  target_link_libraries(${name} PRIVATE loci_sim loci_learn loci_search loci_map loci_scene loci_physics loci_perception loci_geometry loci_kb loci_dsl loci_engine benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE LOCI_SOURCE_DIR="${LOCI_ROOT}" LOCI_SHARED_DIR="${LOCI_SHARED_DIR}"
    LOCI_CLI="$<TARGET_FILE:loci>")
endforeach()
