# Perceived scenes (perception JSON), the ON/IN perceptual models over them (hand-coded,
# or learned from physics and read from YAML) and relation densities.
loci_library(loci_perception . PUBLIC loci_geometry loci_engine nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
