// Fuzz target: the object-search problem JSON (search/problem).
#include "search/problem.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    loci::search::Problem::fromJsonText(text, "fuzz.json");
  });
}
