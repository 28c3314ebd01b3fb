// The landmarks of a room and the relation marginals between perceived ones, as object
// search (search/problem_derivation.h) and relation queries (search/relation_query.h)
// both read them (docs/object-search.md, "Landmarks" and "Chains"):
//  - in a room with a perceived scene: its objects with a shape and a class other than
//    the target's, located at their poses, presence 1;
//  - elsewhere: one landmark per class the relation priors list from the target on
//    (classesFor), with the room's presence of that class (the caller's);
//  - between perceived objects: P(On(x, y)) and P(In(x, y)) from the scene reasoner.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "kb/default/relation_priors.h"
#include "perception/scene.h"
#include "scene/scene_reasoner.h"
#include "search/configuration_prior.h"
#include "search/perceived_room.h"

namespace loci {

class RoomLandmarks {
 public:
  // The landmark classes the relation priors list from `target` on, up to maxLinks links
  // away, in name order (the target's own class excluded).
  static std::vector<std::string> classesFor(const RelationPriors& priors, const std::string& target,
                                             std::size_t maxLinks);
  // The scene's objects with a shape and a class other than `targetClass`, located.
  static std::vector<RoomLandmark> perceived(const Scene& scene, const std::string& targetClass);
  // The scene reasoner's P(On(x, y)) and P(In(x, y)) by object id. A DataError of the
  // scene names its source; a scene with no world satisfying the axioms throws
  // InconsistentEvidence naming it.
  static RelationMarginals marginals(const PerceivedRoom& room, const SceneReasonerParams& params);
};

}  // namespace loci
