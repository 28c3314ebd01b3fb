# The worked examples that compile (docs/examples.md): examples/cpp against the C++
# libraries, examples/c against the C API. tests/examples runs them and checks what they
# print; the Python and model-language examples need no build.
enable_language(C)
add_executable(loci_example_mug_search cpp/mug_search.cpp)
target_link_libraries(loci_example_mug_search PRIVATE loci_engine)
set_target_properties(loci_example_mug_search PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cpp)

add_executable(loci_example_c_mug_search c/mug_search.c)
target_link_libraries(loci_example_c_mug_search PRIVATE loci_c)
# loci_c is C++ inside: link with the C++ driver (its runtime) and libm.
set_target_properties(loci_example_c_mug_search PROPERTIES LINKER_LANGUAGE CXX
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/c)
target_link_libraries(loci_example_c_mug_search PRIVATE m)
