#include "scene/spatial_axiom_model.h"

#include "dsl/parser/parse.h"
#include "engine/base/data_files.h"
#include "dsl/semantic/semantic.h"
#include "scene/scene_grounding.h"

namespace loci {

std::string spatialAxiomModelPath() { return DataFiles::find("models/spatial_axioms.loci"); }

const dsl::Model& spatialAxiomModel() {
  // A function-local static: initialised once, thread-safe; a throw leaves it unset,
  // so the next call retries.
  static const dsl::Model model = dsl::checkModel(dsl::loadModels({spatialAxiomModelPath()}));
  return model;
}

std::string spatialClassModelPath() { return DataFiles::find("models/spatial_classes.loci"); }

const dsl::Model& spatialClassModel() {
  static const dsl::Model model = dsl::checkModel(dsl::loadModels({spatialClassModelPath()}));
  return model;
}

dsl::ParameterSet classPriorParameters(const RelationPriors& priors) {
  dsl::ParameterSet ps;
  for (const auto& [name, table] : {std::pair{"on", &priors.onTable()}, std::pair{"in", &priors.inTable()}})
    for (const auto& [pair, q] : *table) {
      const std::string path = "relations/" + SceneGrounding::classInstance(pair.first) + "/" + name + "/" +
                               SceneGrounding::classInstance(pair.second) + "/";
      ps.set(path + "0", 1.0 - q);
      ps.set(path + "1", q);
    }
  return ps;
}

}  // namespace loci
