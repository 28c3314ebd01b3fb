# The knowledge base: layered YAML (yaml/), the default knowledge (default/) and the
# instance knowledge of one building (instance/).
loci_library(loci_kb . PUBLIC loci_engine nlohmann_json::nlohmann_json yaml-cpp)
