// Perceived On / In values with learned relation models (loci physics learn) in place of
// the hand-coded ON and IN models: LearnedPerception says which models stand for which,
// perceiveLearnedSparse / perceiveLearned are perceiveSparse / perceiveRelations with them
// (perception/perceive_relations.h: the same pairs, order, observations and broad phase).
//
// Mapping (learnedOnOrder / learnedInOrder in perception/learned_relation_model.h): ON
// from FOR, else SUP; IN from CON, else PRO. A learned model replaces the hand-coded one
// on the pairs the broad phase keeps: its logistic output is never exactly 0, but pairs
// whose bounding boxes are further apart than the broad phase's reach stay exactly 0, as
// with the hand-coded models, so scenes stay sparse (docs/physics.md).
#pragma once

#include <memory>
#include <vector>

#include "perception/learned_relation_model.h"
#include "perception/perceive_relations.h"

namespace loci {

struct LearnedPerception {
  std::shared_ptr<const LearnedRelationModel> on, in;  // null: the hand-coded model
  RelationFeatureParams features;                      // how the models' features are computed

  // on / in from `models` by the mapping above; a relation no model stands for stays
  // hand-coded, models standing for neither are not used (LOC; SUP next to FOR, PRO next
  // to CON). Throws InvalidArgument when models are given but none stands for ON or IN.
  static LearnedPerception from(const std::vector<LearnedRelationModel>& models);
  bool empty() const { return !on && !in; }
};

std::vector<PerceivedRelation> perceiveLearnedSparse(const Scene& scene, const PerceptionParams& params,
                                                     const LearnedPerception& learned, PerceptionStats* stats = nullptr);
std::vector<PerceivedRelation> perceiveLearned(const Scene& scene, const PerceptionParams& params,
                                               const LearnedPerception& learned);

}  // namespace loci
