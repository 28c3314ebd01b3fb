# dladdr (engine/base/data_files.cpp) finds the binary that holds the library.
loci_library(loci_engine . PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE loci_suitesparse yaml-cpp ${CMAKE_DL_LIBS})
