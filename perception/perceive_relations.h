// perceiveRelations: the perceived On/In values a grounding of the spatial axioms needs
// (PerceivedRelation), from observations, else geometry; perceiveSparse, the same
// without the pairs geometry rules out exactly.
//
// For every ordered pair (x, y) of distinct objects whose first argument x is not a
// base object, and for On and In, the perceived p:
//   1. the observation from the perception JSON, if one was given;
//   2. else the geometric value (ON or IN model) when both objects have geometry;
//   3. else none (the relation gets no unary factor).
// Order: by x, then y (scene order), On before In.
//
// Broad phase. ON is exactly 0 when its distance term D(d) is below
// OnParams::negligible, which for a gap d >= 0 holds beyond OnModel::zeroBeyondGap()
// (separationFalloff * ln(1 / negligible), 0.138 m with the defaults); IN is exactly 0
// as soon as the bounding boxes are apart (no overlap with the container's hull). The
// bounding boxes, grown by that reach, go through nearBoxPairs (geometry/box_pairs.h);
// only the pairs it returns are tested further (bounding-box gap, then the exact
// models), every other pair of shaped objects is exactly 0 for both relations.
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

  // A geometric value of exactly 0: what perceiveSparse leaves out.
  bool geometricZero() const { return source == PerceptionSource::Geometry && p && *p == 0.0; }
  void print(std::ostream& os, const Scene& scene) const;
};

// What the broad phase did.
struct PerceptionStats {
  double reach = 0.0;              // the growth of the bounding boxes (metres)
  std::size_t nearPairs = 0;       // unordered pairs of shaped objects it returned
  std::size_t evaluatedPairs = 0;  // ordered pairs the exact models evaluated
};

// Every ordered pair, as above (n (n - 1) pairs with a non-base first argument, twice).
std::vector<PerceivedRelation> perceiveRelations(const Scene& scene, const PerceptionParams& params = {});

// The entries of perceiveRelations, same order and values, except those that are
// geometric zeros (geometricZero()): every pair not listed is perceived as exactly 0
// by geometry. Listed are the observations, the positive geometric values and the
// unperceived pairs. Time and memory linear in the objects plus the near pairs,
// observations and pairs with an object without geometry.
std::vector<PerceivedRelation> perceiveSparse(const Scene& scene, const PerceptionParams& params = {},
                                              PerceptionStats* stats = nullptr);

}  // namespace loci
