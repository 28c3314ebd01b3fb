# Object search: the explicit problem, beliefs and the policies of the decision layer;
# step densities, view cones, next best view and strategy evaluation.
loci_library(loci_search . PUBLIC loci_perception loci_geometry loci_kb loci_engine)
