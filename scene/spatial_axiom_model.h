// The shipped spatial-axioms model (models/spatial_axioms.loci), parsed and checked
// once per process: scene reasoning grounds it against every scene it sees.
#pragma once

#include <string>

#include "dsl/semantic/model.h"

namespace loci {

// Path of the shipped model file (engine/base/data_files.h).
std::string spatialAxiomModelPath();

// The checked model, loaded on first use from spatialAxiomModelPath(). Throws
// MissingDataFile when the file is missing, the parser's errors (file:line) when broken.
const dsl::Model& spatialAxiomModel();

}  // namespace loci
