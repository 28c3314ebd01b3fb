# The model language. X3 stays behind dsl/parser/parse.h, so nothing else includes Boost.
loci_library(loci_dsl . PUBLIC loci_engine nlohmann_json::nlohmann_json PRIVATE Boost::headers yaml-cpp)
