// What the commands that read a map share (`loci map run`, `loci search problem`): the
// conceptual map of an instance file, updated once with all of it. The file's data
// errors name it and their JSON path; a refused update names the file.
#pragma once

#include <memory>
#include <string>

#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"

namespace loci::cli {

// The knowledge base must outlive the map; `report` (optional) gets the update's report.
std::unique_ptr<ConceptualMap> loadMap(const KnowledgeBase& kb, const std::string& instances,
                                       UpdateReport* report = nullptr);

}  // namespace loci::cli
