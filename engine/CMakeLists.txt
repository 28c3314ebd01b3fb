loci_library(loci_engine . PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE loci_suitesparse yaml-cpp)
