# Pictures for people: PNG plots (cairo) and Graphviz DOT output.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
loci_library(loci_viz . PUBLIC loci_engine PRIVATE PkgConfig::CAIRO)
