#include "scene/spatial_axiom_model.h"

#include "dsl/parser/parse.h"
#include "engine/base/data_files.h"
#include "dsl/semantic/semantic.h"

namespace loci {

std::string spatialAxiomModelPath() { return DataFiles::find("models/spatial_axioms.loci"); }

const dsl::Model& spatialAxiomModel() {
  // A function-local static: initialised once, thread-safe; a throw leaves it unset,
  // so the next call retries.
  static const dsl::Model model = dsl::checkModel(dsl::loadModels({spatialAxiomModelPath()}));
  return model;
}

}  // namespace loci
