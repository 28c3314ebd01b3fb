# Learning the models' param("...") values from data (NLopt), sampling data from a
# model (forward over chain components, Gibbs inside them), and fitting the ON/IN
# perceptual-model constants from labelled pairs.
loci_library(loci_learn . PUBLIC loci_map loci_perception loci_kb loci_dsl loci_engine nlohmann_json::nlohmann_json
             PRIVATE NLopt::nlopt yaml-cpp)
