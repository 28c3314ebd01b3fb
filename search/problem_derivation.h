// Derives the explicit object-search problem (search/problem.h) from the conceptual map,
// the knowledge's relation priors, the object prototypes and the scenes perceived in
// some rooms (docs/object-search.md, "Where the numbers come from"):
//  - rooms, their boxes, entries and travel: search/map_rooms.h (areas and placeholders);
//  - q_r, P(at least one object of the target class in room r): the map's presence for
//    an area, the placeholder's presence under its category belief (search/frontier.h);
//  - landmarks: in a room with a perceived scene, its objects with a shape (other than
//    objects of the target class), located at their poses, with the scene reasoner's
//    marginals (scene/scene_reasoner.h) between them; elsewhere one unlocated object per
//    landmark class the relation priors list for the target (and, for chains, for those
//    classes in turn, up to maxLinks), shaped as its prototype, with the map's presence
//    (an area) or the placeholder's;
//  - configurations and their prior: search/configuration_prior.h;
//  - actions: every strategy of every configuration (search/search_strategy.h), with
//    costs and detect(a, c) from the room's strategy evaluator and the cheaper costs
//    after another action failed (search/strategy_actions.h);
//  - start: `start`, else the area of the map's place with the smallest id;
//    stop_threshold: the parameter; future_cost (eq. 7): the sum over the rooms with
//    actions of the travel from the start plus the cost of failure of the direct
//    search for "target IN room" there (the room's largest cost of failure when that
//    configuration has no mass), the cost of reaching and sweeping every room once.
// Landmark classes without a prototype or a presence model, and objects that do not fit
// in a room, are left out, each with a note (DerivedProblem::notes).
#pragma once

#include <string>
#include <vector>

#include "map/conceptual_map.h"
#include "perception/scene.h"
#include "scene/scene_reasoner.h"
#include "search/configuration_prior.h"
#include "search/derived_problem.h"
#include "search/map_rooms.h"
#include "search/object_prototypes.h"
#include "search/perceived_room.h"
#include "search/strategy_evaluator.h"
#include "search/view_sampler.h"

namespace loci {

struct ProblemDerivationParams {
  MapRoomsParams rooms;
  ConfigurationPriorParams prior;
  StrategyEvaluatorParams evaluator;
  ViewSamplerParams views;       // room r samples its candidates with seed views.seed + r
  double cellSize = 0.1;         // metres, the search grid
  double stopThreshold = 0.05;
  double explorationCost = 8.0;  // metres of travel worth: driving through a placeholder to map it, once
  std::string start;             // a room name or place id; empty: the area of the smallest place id
  SceneReasonerParams scene;
};

class ProblemDerivation {
 public:
  using Params = ProblemDerivationParams;

  // Throws InvalidArgument for a target class without an object-class model or a
  // prototype, an unknown scene room or start; a scene's DataError and a scene without
  // a world satisfying the axioms (InconsistentEvidence) name its source.
  static DerivedProblem derive(const ConceptualMap& map, const ObjectPrototypes& prototypes,
                               const std::string& targetClass, const std::vector<PerceivedRoom>& scenes = {},
                               const Params& params = {});
};

}  // namespace loci
