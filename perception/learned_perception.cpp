#include "perception/learned_perception.h"

#include "engine/base/error.h"

namespace loci {

// perceiveLearnedSparse and perceiveLearned share the pair loop of perceiveSparse in
// perceive_relations.cpp.

LearnedPerception LearnedPerception::from(const std::vector<LearnedRelationModel>& models) {
  LearnedPerception l;
  if (models.empty()) return l;
  const auto* forOn = pickLearnedModel(models, learnedOnOrder());
  const auto* forIn = pickLearnedModel(models, learnedInOrder());
  LOCI_REQUIRE(forOn || forIn, "no learned model stands for ON (FOR, else SUP) or IN (CON, else PRO)");
  if (forOn) l.on = std::make_shared<LearnedRelationModel>(*forOn);
  if (forIn) l.in = std::make_shared<LearnedRelationModel>(*forIn);
  return l;
}

}  // namespace loci
