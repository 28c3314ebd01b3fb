// Fuzz target: the instances JSON a model is grounded against (dsl/ground/instances).
#include "dsl/ground/instances.h"
#include "engine/base/json_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    loci::dsl::Instances::fromJson(loci::parseJsonText(text, "fuzz.json", "instances file"));
  });
}
