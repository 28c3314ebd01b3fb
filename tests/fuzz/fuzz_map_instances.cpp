// Fuzz target: the map's instance updates (places, objects, edges) against the default
// knowledge, and the instance knowledge built from them (kb/instance/instance_json).
#include "engine/base/json_file.h"
#include "kb/default/knowledge_base.h"
#include "kb/instance/instance_json.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const loci::KnowledgeBase kb = loci::KnowledgeBase::load({LOCI_SOURCE_DIR "/kb/default/conceptual-map.yaml"});
  return loci::fuzz::readOrRefuse(data, size, [](const std::string& text) {
    const auto updates = loci::readInstanceUpdates(loci::parseJsonText(text, "fuzz.json", "instance file"), &kb.knowledge());
    loci::instanceFromUpdates(updates);
  });
}
