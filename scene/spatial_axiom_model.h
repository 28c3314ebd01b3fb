// The shipped spatial-axioms model (models/spatial_axioms.loci), parsed and checked
// once per process: scene reasoning grounds it against every scene it sees.
#pragma once

#include <string>

#include "dsl/semantic/model.h"

namespace loci {

// Path of the shipped model file (under LOCI_MODELS_DIR, the source models/ folder).
std::string spatialAxiomModelPath();

// The checked model, loaded on first use from spatialAxiomModelPath(). Throws the
// parser's errors (file:line) when the file is missing or broken.
const dsl::Model& spatialAxiomModel();

}  // namespace loci
