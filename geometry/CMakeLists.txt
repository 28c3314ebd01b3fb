# 3-D geometry of objects: convex shapes, Qhull, signed distance, contact regions and
# patches, the attention vector sum, and the broad phase over object boxes.
loci_library(loci_geometry . PUBLIC loci_engine Eigen3::Eigen PRIVATE Qhull::qhullcpp Qhull::qhull_r NLopt::nlopt Boost::headers)
