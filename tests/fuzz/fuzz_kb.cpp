// Fuzz target: a knowledge YAML file, layered and read as default knowledge
// (kb/yaml, kb/default).
#include "kb/default/knowledge_base.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    loci::KnowledgeBase::fromTexts({{"fuzz.yaml", text}});
  });
}
