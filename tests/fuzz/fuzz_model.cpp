// Fuzz target: the model language, parsed and checked (dsl/parser, dsl/semantic).
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    loci::dsl::checkModel(loci::dsl::parseModel(text, "fuzz.loci"));
  });
}
