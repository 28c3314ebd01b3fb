// Fuzz target: perception JSON, read into a scene (perception/perception_json).
#include "perception/perception_json.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) { loci::parsePerceptionText(text); });
}
