// The approximate stage of scene reasoning (solveApproximate), with its certification
// by the forest enumeration pruned around the MAP it finds.
//
// Arc consistency, exact inference on what it leaves free, else loopy BP, local search
// and the chosen approximate marginals; then, under Auto, the certification.
#pragma once

#include "perception/scene.h"
#include "scene/scene_grounding.h"
#include "scene/scene_reasoner.h"
#include "scene/scene_reasoning.h"
#include "scene/scene_solution.h"

namespace loci {

// What SceneReasoner::infer runs when the exact stage (scene/scene_exact.h) leaves the
// scene to it; scene/scene_reasoner.h describes the method. Sets out.solver (from
// "loopy-bp+local-search" or "arc-consistency..." on), appends to out.reason, and sets
// out.iterations, out.converged and out.marginalErrorBound. The solution's MAP is
// marked feasible; SceneSolution::fill checks it on the graph. Throws
// InconsistentEvidence when arc consistency finds no world of nonzero probability.
SceneSolution solveApproximate(const Scene& scene, const SceneGrounding& grounding, const SceneReasonerParams& params,
                               SceneReasoning& out);

}  // namespace loci
