// Fuzz target: the BIF reader (engine/io/bif_format). A network it accepts must also
// write and read back equal (names, states and tables), or the target aborts.
#include <cstdlib>
#include <sstream>

#include "engine/io/bif_format.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    const loci::FactorGraph g = loci::BifFormat::parse(text, "fuzz.bif", loci::fuzz::kFuzzIoLimits);
    std::ostringstream os;
    try {
      loci::BifFormat::write(os, g);
    } catch (const loci::InvalidArgument&) {
      return;  // a quoted name with a carriage return, which BIF cannot write back
    }
    if (!loci::BifFormat::parse(os.str(), "fuzz-back.bif", loci::fuzz::kFuzzIoLimits).equals(g, 0.0)) std::abort();
  });
}
