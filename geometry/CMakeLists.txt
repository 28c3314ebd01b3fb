# 3-D geometry of objects: convex shapes, Qhull, signed distance, contact regions.
loci_library(loci_geometry . PUBLIC loci_engine Eigen3::Eigen PRIVATE Qhull::qhullcpp Qhull::qhull_r NLopt::nlopt Boost::headers)
