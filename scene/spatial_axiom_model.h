// The shipped spatial-axioms model (models/spatial_axioms.loci) and the axioms with
// class-pair priors (models/spatial_classes.loci, eq. (15)), each parsed and checked once
// per process, and the knowledge's class-pair priors as that model's parameters.
#pragma once

#include <string>

#include "dsl/semantic/model.h"
#include "dsl/semantic/parameter_set.h"
#include "kb/default/relation_priors.h"

namespace loci {

// Path of the shipped model file (engine/base/data_files.h).
std::string spatialAxiomModelPath();

// The checked model, loaded on first use from spatialAxiomModelPath(). Throws
// MissingDataFile when the file is missing, the parser's errors (file:line) when broken.
const dsl::Model& spatialAxiomModel();

// The same for models/spatial_classes.loci.
std::string spatialClassModelPath();
const dsl::Model& spatialClassModel();

// The priors at the paths that model reads: relations/class:T/on/class:L/1 = P(T ON L)
// and .../0 = 1 - P(T ON L), the same with in; only the pairs the knowledge lists (the
// relation defaults are not used: a default of 0 would forbid every unlisted pair, so
// those keep the model's fallback 0.5, a constant factor).
dsl::ParameterSet classPriorParameters(const RelationPriors& priors);

}  // namespace loci
