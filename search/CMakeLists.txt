# Object search: the explicit problem, beliefs and the policies of the decision layer.
loci_library(loci_search . PUBLIC loci_engine)
