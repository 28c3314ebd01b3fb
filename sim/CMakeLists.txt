# Simulated worlds for demos, experiments, tests and benchmarks: floor plans, grid buildings, the
# exploration simulator and its sensors, random scenes, object-search episodes, and
# labelled floor plans and scenes to learn from. The only library that draws.
loci_library(loci_sim . PUBLIC loci_learn loci_search loci_map loci_scene loci_perception loci_kb loci_viz)
