# Functional relations learned from physics (issue 15): random table scenes simulated
# with Bullet, the five micro-experiments, the relation data set, sparse Bayesian
# logistic regression. Bullet stays inside physics/*.cpp.
# Debian's BulletConfig.cmake gives paths relative to its prefix, so pkg-config it is.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(Threads REQUIRED)
loci_library(loci_physics . PUBLIC loci_perception loci_geometry loci_engine Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE PkgConfig::BULLET Threads::Threads)
# Bullet's headers warn under -Wshadow and -Wpedantic: include them as system headers.
get_target_property(bullet_includes PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(loci_physics SYSTEM PRIVATE ${bullet_includes})
