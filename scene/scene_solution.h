// SceneSolution: what an inference stage of scene reasoning leaves (marginals, log Z,
// a MAP assignment over the grounding, exact or not) and how it becomes a SceneReasoning.
#pragma once

#include <optional>
#include <vector>

#include "engine/graph/inference_result.h"
#include "perception/scene.h"
#include "scene/scene_grounding.h"
#include "scene/scene_reasoning.h"
#include "scene/spatial_forest.h"
#include "scene/spatial_world_enumeration.h"

namespace loci {

struct SceneSolution {
  std::vector<std::vector<double>> marginals;  // per VarId of the grounding's graph
  std::optional<double> logZ;                  // exact, or the Bethe approximation
  std::optional<MapResult> map;                // its feasibility is checked on the graph by fill()
  bool exact = false;

  // A forest enumeration's answer in the grounding's terms: marginals per relation
  // variable (auxiliaries, which the output does not show, get [1, 0]), log Z, the MAP
  // world with its auxiliaries completed.
  static SceneSolution fromWorlds(const SpatialWorlds& w, const SceneGrounding& grounding);
  // The relation variables' marginals from the forest solvers' atoms (auxiliaries keep
  // what they had).
  void setRelationMarginals(const SpatialMarginals& m, const SceneGrounding& grounding);

  // Writes the result into `out` (whose solver, reason, iterations and convergence the
  // stages set): method, feasibility (the MAP's log score on the graph itself > -inf),
  // log Z, the MAP world, its log probability and description, and every relation.
  void fill(const Scene& scene, const SceneGrounding& grounding, SceneReasoning& out) const;
};

}  // namespace loci
