// What the model commands (check, ground, query) share: the model files, the parameter
// and knowledge files and the instances file, and how to load them.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "cli/timings_option.h"
#include "dsl/ground/ground_model.h"
#include "dsl/parser/dsl_limits.h"
#include "dsl/semantic/model.h"
#include "dsl/semantic/parameter_set.h"

namespace loci::cli {

struct ModelInputs {
  std::vector<std::string> models;
  // Parameter YAML files and knowledge files (schema: loci-knowledge/1), later ones
  // override; the knowledge files together give the knowledge base's parameters
  // (ConceptualMapGrounding::parameters) and its class-pair priors at the paths of
  // models/spatial_classes.loci (classPriorParameters, as `loci scene --kb`).
  std::vector<std::string> kb;
  std::string instances;
  dsl::DslLimits limits;  // raised by --max-nesting, --max-model-bytes, ... (docs/limits.md)
  TimingsOption timings;  // --timings: check() times "read", ground() "read" and "ground"

  // Registers MODEL..., --kb, the limit flags and --timings on `cmd` (and --instances
  // when `withInstances`).
  void addOptions(CLI::App& cmd, bool withInstances);
  // Parses, follows includes and runs the semantic pass (checking parameter paths
  // when --kb is given).
  dsl::Model check() const;
  // check() and grounding against the instances file.
  dsl::GroundModel ground() const;
  std::unique_ptr<dsl::ParameterSet> parameters() const;
};

}  // namespace loci::cli
