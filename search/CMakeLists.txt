# Object search: the explicit problem, beliefs and the policies of the decision layer;
# step densities, view cones, next best view and strategy evaluation; the problem
# derived from the conceptual map and the scenes.
loci_library(loci_search . PUBLIC loci_map loci_scene loci_perception loci_geometry loci_kb loci_engine)
