# Scene reasoning over the spatial axioms: grounding, world enumeration, sampler, reasoner.
loci_library(loci_scene . PUBLIC loci_perception loci_kb loci_dsl loci_engine)
