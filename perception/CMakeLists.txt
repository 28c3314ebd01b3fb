# Perceived scenes (perception JSON) and the ON/IN perceptual models over them.
loci_library(loci_perception . PUBLIC loci_geometry loci_engine nlohmann_json::nlohmann_json)
