# The conceptual map: area leaves, the category graph, map reasoning and its report.
loci_library(loci_map . PUBLIC loci_kb loci_dsl loci_engine)
target_compile_definitions(loci_map PRIVATE LOCI_MODELS_DIR="${LOCI_ROOT}/models")
