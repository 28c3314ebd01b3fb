#include "scene/scene_exact.h"

#include <cmath>
#include <sstream>

#include "engine/base/error.h"
#include "engine/exact/constrained_enumeration.h"
#include "engine/exact/junction_tree.h"

namespace loci {

namespace {

// A finished forest enumeration as the stage's answer: `lead` and its counts go into
// the reason, its placements into the iterations.
SceneSolution adoptWorlds(const SpatialWorlds& w, const SceneGrounding& grounding, const std::string& lead,
                          SceneReasoning& out) {
  out.solver = "forest-enumeration";
  out.reason += lead + " (" + reasonNumber(w.worlds) + " worlds, " + reasonNumber(w.nodes) + " placements)";
  out.iterations = static_cast<std::size_t>(w.nodes);
  SceneSolution s = SceneSolution::fromWorlds(w, grounding);
  s.exact = true;
  return s;
}

// Exact asked for, with the forests: within enumerationMaxNodes placements, else
// ModelTooLarge when forced and the approximate stage under Auto.
SceneSolution forestsWithinBudget(const Scene& scene, const SceneGrounding& grounding,
                                  const SceneReasonerParams& params, SceneReasoning& out) {
  SpatialWorldEnumerationParams wp;
  wp.maxNodes = params.enumerationMaxNodes;
  if (const auto w = enumerateWorlds(scene, grounding, wp))
    return adoptWorlds(*w, grounding, "the axioms' worlds enumerated as support and containment forests", out);
  if (params.method == SceneMethod::Exact)
    throw ModelTooLarge("scene: the forest enumeration needs more than " + reasonNumber(params.enumerationMaxNodes) +
                        " placements");
  out.reason = "exact refused (more than " + reasonNumber(params.enumerationMaxNodes) + " placements); approximate";
  return {};
}

// Exact asked for, on the grounded model: ModelTooLarge is rethrown when forced, else
// leaves the scene to the approximate stage.
SceneSolution groundModel(const SceneGrounding& grounding, const SceneReasonerParams& params, SceneReasoning& out) {
  GroundModelSolve solve;
  try {
    solve = solveGroundModel(grounding.graph(), params.jtMaxCliqueEntries, params.enumerationMaxNodes);
  } catch (const ModelTooLarge& e) {
    if (params.method == SceneMethod::Exact) throw;
    out.reason = std::string("exact refused (") + e.what() + "); approximate";
    return {};
  }
  const double clique = solve.maxCliqueEntries;
  if (solve.junctionTree) {
    out.solver = "junction-tree";
    out.reason =
        "junction tree plan fits (largest clique " + std::to_string(static_cast<long long>(clique)) + " entries)";
  } else {
    out.solver = "constrained-enumeration";
    out.reason = "junction tree too wide (largest clique 2^" +
                 std::to_string(static_cast<int>(std::lround(std::log2(clique)))) +
                 " entries); enumeration of the worlds satisfying the axioms";
    out.iterations = static_cast<std::size_t>(solve.nodes);
  }
  SceneSolution s;
  s.marginals = std::move(solve.result.marginals);
  s.logZ = solve.result.logZ;
  s.map = std::move(solve.result.map);
  s.exact = true;
  return s;
}

// Auto beyond maxExactNonBase: the forest enumeration when it finishes within
// largeSceneWorldMaxNodes placements.
SceneSolution largeScene(const Scene& scene, const SceneGrounding& grounding, const SceneReasonerParams& params,
                         SceneReasoning& out) {
  out.reason = std::to_string(grounding.nonBaseCount()) + " non-base objects > " +
               std::to_string(params.maxExactNonBase) + " (exact limit)";
  if (params.exactSolver != SceneExactSolver::WorldForests || !(params.largeSceneWorldMaxNodes > 0)) return {};
  SpatialWorldEnumerationParams wp;
  wp.maxNodes = params.largeSceneWorldMaxNodes;
  if (const auto w = enumerateWorlds(scene, grounding, wp))
    return adoptWorlds(*w, grounding, ", but the forest enumeration finished within its budget", out);
  out.reason += "; forest enumeration over " + reasonNumber(params.largeSceneWorldMaxNodes) + " placements";
  return {};
}

}  // namespace

std::vector<bool> baseFlags(const Scene& scene) {
  std::vector<bool> base;
  for (const SceneObject& o : scene.objects) base.push_back(o.base);
  return base;
}

std::vector<PerceivedRelation> perceivedOf(const SceneGrounding& grounding) {
  std::vector<PerceivedRelation> perceived;
  for (const GroundedRelation& r : grounding.relations())
    if (r.weight) perceived.push_back(PerceivedRelation{r.relation, r.trajector, r.landmark, r.weight, r.source});
  return perceived;
}

std::optional<SpatialWorlds> enumerateWorlds(const Scene& scene, const SceneGrounding& grounding,
                                             const SpatialWorldEnumerationParams& p) {
  try {
    return SpatialWorldEnumeration::run(baseFlags(scene), perceivedOf(grounding), p);
  } catch (const ModelTooLarge&) {
    return std::nullopt;
  }
}

GroundModelSolve solveGroundModel(const FactorGraph& g, double maxCliqueEntries, double maxNodes) {
  JunctionTreeParams jp;
  jp.map = true;
  jp.factorMarginals = false;
  const JunctionTree jt(jp);
  GroundModelSolve out;
  out.maxCliqueEntries = jt.plan(g).cost().maxCliqueEntries;
  out.junctionTree = out.maxCliqueEntries <= maxCliqueEntries;
  if (out.junctionTree) {
    out.result = jt.run(g);
  } else {
    ConstrainedEnumerationParams ep;
    ep.maxNodes = maxNodes;
    ConstrainedEnumeration::Stats stats;
    out.result = ConstrainedEnumeration(ep).run(g, {}, &stats);
    out.nodes = stats.nodes;
  }
  return out;
}

std::string reasonNumber(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

SceneSolution solveExact(const Scene& scene, const SceneGrounding& grounding, const SceneReasonerParams& params,
                         SceneReasoning& out) {
  const bool small = grounding.nonBaseCount() <= params.maxExactNonBase;
  const bool wanted = params.method == SceneMethod::Exact || (params.method == SceneMethod::Auto && small);
  if (wanted && params.exactSolver == SceneExactSolver::WorldForests)
    return forestsWithinBudget(scene, grounding, params, out);
  if (wanted) return groundModel(grounding, params, out);
  if (params.method == SceneMethod::Auto) return largeScene(scene, grounding, params, out);
  out.reason = "approximate requested";
  return {};
}

}  // namespace loci
