# An outside C++ project using an installed loci (tests/install/run_install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(loci_outside_cpp LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(loci 0.1 REQUIRED)
add_executable(outside main.cpp)
target_link_libraries(outside PRIVATE loci::loci)
