# Object search: step densities, view cones, next best view and strategy evaluation.
loci_library(loci_search . PUBLIC loci_perception loci_geometry loci_kb loci_engine)
