// Scene splitting for scene reasoning at building scale (issue 11): a perceived scene
// cut into its independent components (scene/spatial_components.h) as small sub-scenes
// to ground and solve one by one, and their reasonings combined into the whole scene's.
//
// Why the answer is the whole scene's: in the sparse convention (a pair not listed is
// perceived as exactly 0), a world's weight is the product of its components' world
// weights and every axiom condition of an object involves only its component
// (scene/spatial_components.h). So the MAP world is the union of the components' MAP
// worlds, log Z (and the MAP's log score) the sum of theirs, each listed relation's
// marginal its component's, and every relation between two components (or to a base
// object the component never names) is false in every world of nonzero weight: it
// carries no variable, and is not listed (marginal exactly 0). A component is solved
// by the forests on its sparse pairs (reasonByForests), else grounded densely: its
// pairs that are not listed become the geometric zeros they stand for, as
// perceiveRelations gives them.
//
// One caveat: with class-pair priors, the constant factors that the model puts on the
// omitted pairs (the prior's 1 - q at "false") are not part of log Z or the MAP's log
// score (they change no probability: log P(MAP) and every marginal are the same).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "perception/perceive_relations.h"
#include "perception/scene.h"
#include "scene/scene_reasoner.h"
#include "scene/scene_reasoning.h"

namespace loci {

struct ScenePart {
  Scene scene;                      // the component's objects (id, class, base; no geometry, no observations)
  std::vector<std::size_t> objects;  // their indices in the whole scene, ascending
  std::vector<PerceivedRelation> perceived;  // dense over the part's pairs, part indices (perceiveRelations order)
  std::vector<PerceivedRelation> sparse;     // the part's listed entries alone (part indices)
};

// The dense list (every On/In pair with a non-base first argument, perceiveRelations'
// order) of a sparse one: pairs not listed become geometric zeros. Entries must be
// valid (the solvers' checks report a bad one; here it is skipped).
std::vector<PerceivedRelation> densePerceived(const std::vector<bool>& base,
                                              const std::vector<PerceivedRelation>& sparse);

// The sparse list of a dense one (its geometric zeros left out), or nothing when the
// list does not name every On/In pair with a non-base first argument exactly once:
// then its unlisted pairs mean "unperceived", which the sparse convention cannot say.
std::optional<std::vector<PerceivedRelation>> sparseOfDense(const std::vector<bool>& base,
                                                            const std::vector<PerceivedRelation>& dense);

// The independent components of the scene under the sparse perceived list, as parts
// ordered by their smallest object. Throws InconsistentEvidence for a component
// without a base object (its objects can rest on or be in nothing else: no world).
std::vector<ScenePart> splitScene(const Scene& scene, const std::vector<PerceivedRelation>& sparse);

// A part solved by the forest enumeration on its sparse entries, without grounding
// (the axioms alone, no class priors): only the atoms the forests can make true are
// listed (their pairs' On, In, On_t; variables counts them, factors 0), every other
// atom of the part is false. The budget is enumerationMaxNodes placements for at most
// maxExactNonBase non-base objects, else (Auto only) largeSceneWorldMaxNodes; nothing
// when the exact solver is not the forests, the method is Approximate, or the budget
// is exceeded (then the part is grounded). Throws InconsistentEvidence for no world.
std::optional<SceneReasoning> reasonByForests(const ScenePart& part, const SceneReasonerParams& params);

// The whole scene's reasoning from its parts' (one per part, same order), as above.
SceneReasoning combineParts(const Scene& scene, const std::vector<ScenePart>& parts,
                            const std::vector<SceneReasoning>& reasonings);

}  // namespace loci
