# Simulated worlds for demos, experiments, tests and benchmarks: floor plans, the
# exploration simulator and its sensors, random scenes. The only library that draws.
loci_library(loci_sim . PUBLIC loci_map loci_scene loci_perception loci_kb loci_viz)
