// SpatialWorldSampler: approximate marginals of the shipped spatial axioms by Gibbs
// sampling over their worlds in forest form (scene/spatial_forest.h).
//
// The state is every non-base object's direct support p(x) and direct container q(x),
// so every state visited satisfies all twelve axioms. A step redraws one object's
// (p, q) from its exact conditional: every candidate pair is tried, the world
// re-derived (In, On_t) and checked, and a pair drawn with probability proportional to
// the world's weight. A sweep updates every object once, in a random order.
//
// Estimates are Rao-Blackwellised: at each step the object's own atoms (On, In, On_t
// from it) are accumulated as their conditional expectations under the step's
// distribution, not as the drawn values. The chain starts from a given world (an
// approximate MAP) and keeps the best world it visits.
//
// The default marginals of scene reasoning's approximate stage
// (scene/scene_approximate.h), for scenes exact enumeration cannot take: for loopy BP
// the hard axioms form short cycles of certain constraints, where its marginals can be
// far off (docs/scene-reasoning.md, accuracy table).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "perception/perceive_relations.h"
#include "scene/relation_values.h"
#include "scene/spatial_forest.h"

namespace loci {

struct SpatialWorldSamplerParams {
  std::size_t burnIn = 100;     // sweeps not counted
  std::size_t sweeps = 4000;    // counted sweeps, at most
  double maxSeconds = 0.25;     // wall-time limit of all sweeps, burn-in included
  std::uint64_t seed = 1;
  UnlistedPairs unlisted = UnlistedPairs::Unperceived;  // what a pair not in `perceived` is
};

struct SpatialSamples : SpatialMarginals {  // estimated
  RelationValues best;              // the most probable world visited
  double bestLogWeight = 0.0;
  std::size_t sweeps = 0;           // counted sweeps done
  bool timeLimited = false;         // stopped by maxSeconds before `sweeps`
};

class SpatialWorldSampler {
 public:
  using Params = SpatialWorldSamplerParams;

  // `start` must satisfy the axioms with nonzero weight (InvalidArgument otherwise).
  static SpatialSamples run(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                            const RelationValues& start, const Params& p = {});
};

}  // namespace loci
