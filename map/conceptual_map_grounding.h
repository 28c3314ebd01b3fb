// Grounds the shipped conceptual-map models (models/object_properties.loci, which
// includes models/room_topology.loci) with everything taken from the knowledge base:
//  - domains: the models' `Category` domain is replaced, at load time, by the
//    knowledge's categories, and each property domain (`Shape`, `Size`, `Appearance`:
//    the property whose name is the domain's name in lower case) by that property's
//    values. The models' tables list one param() per property value, so a property
//    domain keeps its size: a knowledge base with another number of values is refused
//    with a message naming both. The category list can change freely (the models read
//    every category-dependent number through `{$k}` paths).
//  - numbers: a ParameterSet of the knowledge's values in the models' param paths
//      connectivity/A/B            phi(A, B) for every ordered pair (the knowledge's
//                                  default filled in, so the model's 0.1 fallback is unused)
//      P/given_category/C/i        p(value i of P | C)
//      objects/lambda/C/K          lambda of class K in category C
//  - instances: the areas of the segmentation ("area<id>"), their places ("place<id>",
//    with in_area(p, a); door places belong to no area), the knowledge's object
//    classes, and adjacent(a, b) for each door link.
// The evidence unaries of ConceptualMapGraph are then appended (role Evidence).
// This is the full-rebuild path and the cross-check of ConceptualMapGraph, which builds
// the same graph without grounding.
#pragma once

#include <string>

#include "dsl/ground/ground_model.h"
#include "dsl/ground/instances.h"
#include "dsl/semantic/model.h"
#include "dsl/semantic/parameter_set.h"
#include "kb/default/default_knowledge.h"
#include "kb/instance/map_state.h"

namespace loci {

class ConceptualMapGrounding {
 public:
  // The shipped models/object_properties.loci (engine/base/data_files.h).
  static std::string modelFile();
  // The knowledge's numbers in the models' param() paths (above), set directly.
  static dsl::ParameterSet parameters(const DefaultKnowledge& k);
  // Throws InvalidArgument when a property domain and the knowledge disagree in size.
  static dsl::Model loadModel(const DefaultKnowledge& k, const std::string& modelFile = ConceptualMapGrounding::modelFile());
  static dsl::Instances instances(const DefaultKnowledge& k, const MapSegmentation& s);
  static dsl::GroundModel ground(const DefaultKnowledge& k, const MapState& m,
                                 const std::string& modelFile = ConceptualMapGrounding::modelFile());
};

}  // namespace loci
