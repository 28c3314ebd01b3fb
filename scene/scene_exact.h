// The exact stage of scene reasoning (solveExact): the forest enumeration, and on a
// grounded graph the junction tree or the constrained enumeration, and the choice.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"
#include "perception/perceive_relations.h"
#include "perception/scene.h"
#include "scene/scene_grounding.h"
#include "scene/scene_reasoner.h"
#include "scene/scene_reasoning.h"
#include "scene/scene_solution.h"
#include "scene/spatial_world_enumeration.h"

namespace loci {

// The forest solvers' inputs: which objects are base objects, and the weights the
// grounding holds (the perceived values, folded with the class priors if any).
std::vector<bool> baseFlags(const Scene& scene);
std::vector<PerceivedRelation> perceivedOf(const SceneGrounding& grounding);

// The forest enumeration of the axioms' worlds on the grounding's perceived values;
// nullopt past p.maxNodes. Throws InconsistentEvidence when no world has weight.
std::optional<SpatialWorlds> enumerateWorlds(const Scene& scene, const SceneGrounding& grounding,
                                             const SpatialWorldEnumerationParams& p);

// Exact inference on a grounded graph (MAP included): the junction tree when its plan
// (no tables built) has a largest clique of at most maxCliqueEntries entries, else the
// constrained enumeration within maxNodes search nodes. Throws ModelTooLarge past them.
struct GroundModelSolve {
  InferenceResult result;
  bool junctionTree = false;    // else the constrained enumeration ran
  double maxCliqueEntries = 0;  // of the junction tree's plan
  double nodes = 0;             // the enumeration's search nodes (0 for the junction tree)
};
GroundModelSolve solveGroundModel(const FactorGraph& g, double maxCliqueEntries, double maxNodes);

// A count or a parameter as the reasons print it ("2e+06").
std::string reasonNumber(double x);

// The exact stage of SceneReasoner::infer: the exact solver params.exactSolver names
// when params.method asks for exact (Exact, or Auto with at most maxExactNonBase
// non-base objects), else for Auto the forest enumeration within
// largeSceneWorldMaxNodes. Sets out.solver, out.reason and out.iterations; a solution
// with exact = false leaves the scene to the approximate stage. Throws ModelTooLarge
// when Exact is forced beyond the budget, InconsistentEvidence when no world has weight.
SceneSolution solveExact(const Scene& scene, const SceneGrounding& grounding, const SceneReasonerParams& params,
                         SceneReasoning& out);

}  // namespace loci
