# The conceptual map: area leaves, the category graph, map reasoning and its report.
loci_library(loci_map . PUBLIC loci_kb loci_dsl loci_engine)
