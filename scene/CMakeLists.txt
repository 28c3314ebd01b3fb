# Scene reasoning over the spatial axioms: grounding, world enumeration, sampler, reasoner.
loci_library(loci_scene . PUBLIC loci_perception loci_dsl loci_engine)
target_compile_definitions(loci_scene PRIVATE LOCI_MODELS_DIR="${LOCI_ROOT}/models")
