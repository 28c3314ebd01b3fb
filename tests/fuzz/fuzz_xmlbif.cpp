// Fuzz target: the XMLBIF reader and its XML subset reader (engine/io/xmlbif_format,
// engine/io/xml_reader). A network it accepts must also write and read back equal, or
// the target aborts.
#include <cstdlib>
#include <sstream>

#include "engine/io/xmlbif_format.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    const loci::FactorGraph g = loci::XmlBifFormat::parse(text, "fuzz.xml", loci::fuzz::kFuzzIoLimits);
    std::ostringstream os;
    loci::XmlBifFormat::write(os, g);
    if (!loci::XmlBifFormat::parse(os.str(), "fuzz-back.xml", loci::fuzz::kFuzzIoLimits).equals(g, 0.0)) std::abort();
  });
}
