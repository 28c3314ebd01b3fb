# Install rules and the exported package (included last by the top-level CMakeLists.txt).
# <prefix>/lib: the static libraries; <prefix>/include/loci: the headers, under the paths
# the code includes them by (-I<prefix>/include/loci, #include "engine/graph/factor.h");
# <prefix>/bin/loci; <prefix>/share/loci: LOCI_DATA_FILES; <prefix>/share/doc/loci: the
# docs; <prefix>/lib/cmake/loci: lociConfig.cmake; <prefix>/lib/pkgconfig/loci-c.pc.
include(CMakePackageConfigHelpers)

get_property(LOCI_ROOMS GLOBAL PROPERTY LOCI_ROOMS)
set(LOCI_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/loci)
set(LOCI_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/loci)

# loci::loci: every room library.
add_library(loci_everything INTERFACE)
set_target_properties(loci_everything PROPERTIES EXPORT_NAME loci)
target_link_libraries(loci_everything INTERFACE ${LOCI_ROOMS})
add_library(loci::loci ALIAS loci_everything)

set(exported ${LOCI_ROOMS} loci_everything loci_suitesparse)
if(TARGET loci_c)
  list(APPEND exported loci_c)
endif()
install(TARGETS ${exported} EXPORT lociTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/loci)
install(TARGETS loci RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(room IN LISTS LOCI_ROOMS)
  string(REPLACE "loci_" "" dir ${room})
  install(DIRECTORY ${LOCI_ROOT}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/loci/${dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(DIRECTORY ${LOCI_ROOT}/bindings/c/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/loci/bindings/c
        FILES_MATCHING PATTERN "*.h")

foreach(data IN LISTS LOCI_DATA_FILES)
  get_filename_component(dir ${data} DIRECTORY)
  install(FILES ${LOCI_ROOT}/${data} DESTINATION ${LOCI_INSTALL_DATADIR}/${dir})
endforeach()
install(DIRECTORY ${LOCI_ROOT}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${LOCI_ROOT}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

install(EXPORT lociTargets NAMESPACE loci:: DESTINATION ${LOCI_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/lociConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/lociConfig.cmake
                              INSTALL_DESTINATION ${LOCI_INSTALL_CMAKEDIR}
                              PATH_VARS LOCI_INSTALL_DATADIR)
# 0.x: a minor version may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lociConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lociConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lociConfigVersion.cmake
        DESTINATION ${LOCI_INSTALL_CMAKEDIR})

# loci-c.pc: the C API's libraries in link order, then what they link, for C programs
# (tests/install/c checks that this list links).
if(TARGET loci_c)
  set(LOCI_PC_LIBS "-lloci_c -lloci_search -lloci_map -lloci_scene -lloci_dsl -lloci_perception -lloci_geometry -lloci_kb -lloci_engine")
  string(APPEND LOCI_PC_LIBS " -lyaml-cpp -lqhullcpp -lqhull_r -lnlopt -lamd -lcamd -lsuitesparseconfig -l${CMAKE_DL_LIBS} -lstdc++ -lm")
  file(RELATIVE_PATH LOCI_PC_TO_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/loci-c.pc.in ${CMAKE_CURRENT_BINARY_DIR}/loci-c.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/loci-c.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
