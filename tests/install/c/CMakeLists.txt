# An outside C project using an installed loci through pkg-config (loci-c.pc);
# tests/install/run_install_test.sh points PKG_CONFIG_PATH at the prefix.
cmake_minimum_required(VERSION 3.25)
project(loci_outside_c LANGUAGES C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LOCI REQUIRED IMPORTED_TARGET loci-c)
add_executable(outside_c main.c)
target_link_libraries(outside_c PRIVATE PkgConfig::LOCI)
