// perceiveRelations: the perceived On/In values a grounding of the spatial axioms needs
// (PerceivedRelation), from observations, else geometry.
//
// For every ordered pair (x, y) of distinct objects whose first argument x is not a
// base object, and for On and In, the perceived p:
//   1. the observation from the perception JSON, if one was given;
//   2. else the geometric value (ON or IN model) when both objects have geometry;
//   3. else none (the relation gets no unary factor).
// Order: by x, then y (scene order), On before In.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "perception/perception_params.h"
#include "perception/scene.h"

namespace loci {

enum class PerceptionSource { Observation, Geometry, None };

std::string perceptionSourceName(PerceptionSource s);

struct PerceivedRelation {
  SpatialRelation relation = SpatialRelation::On;
  std::size_t trajector = 0;  // indices into Scene::objects
  std::size_t landmark = 0;
  std::optional<double> p;
  PerceptionSource source = PerceptionSource::None;

  void print(std::ostream& os, const Scene& scene) const;
};

std::vector<PerceivedRelation> perceiveRelations(const Scene& scene, const PerceptionParams& params = {});

}  // namespace loci
