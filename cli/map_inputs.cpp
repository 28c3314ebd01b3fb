#include "cli/map_inputs.h"

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "kb/instance/instance_json.h"

namespace loci::cli {

std::unique_ptr<ConceptualMap> loadMap(const KnowledgeBase& kb, const std::string& instances, UpdateReport* report) {
  std::vector<InstanceUpdate> updates;
  try {
    updates = readInstanceFile(instances, &kb.knowledge());
  } catch (const DataError& e) {
    throw e.file().empty() ? e.inFile(instances) : e;  // a repeated key names the file already
  }
  auto map = std::make_unique<ConceptualMap>(kb.knowledge());
  try {
    const UpdateReport u = map->applyAll(updates);
    if (report) *report = u;
  } catch (const InvalidArgument& e) {
    throw Error(instances + ": " + e.what());
  }
  return map;
}

}  // namespace loci::cli
