// Fuzz target: libDAI's .fg factor-graph format (engine/io/fg_format).
#include <sstream>

#include "engine/io/fg_format.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    std::istringstream in(text);
    loci::readFg(in, "fuzz.fg", loci::fuzz::kFuzzIoLimits);
  });
}
