// Fuzz target: a UAI model and its .evid evidence (engine/io/uai_format). The input is
// the model, then optionally a line "#evid" and the evidence for it.
#include "engine/io/uai_format.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    const std::string mark = "\n#evid\n";
    const std::size_t at = text.find(mark);
    const loci::IoLimits& limits = loci::fuzz::kFuzzIoLimits;
    const loci::UaiModel model = loci::UaiFormat::parse(text.substr(0, at), "fuzz.uai", limits);
    if (at != std::string::npos)
      loci::UaiFormat::parseEvidence(text.substr(at + mark.size()), model.graph, "fuzz.evid", limits);
  });
}
