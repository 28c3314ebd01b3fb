#include "scene/scene_solution.h"

#include <algorithm>
#include <limits>

#include "scene/scene_description.h"

namespace loci {

SceneSolution SceneSolution::fromWorlds(const SpatialWorlds& w, const SceneGrounding& grounding) {
  SceneSolution s;
  s.marginals.assign(grounding.graph().numVariables(), {1.0, 0.0});
  s.setRelationMarginals(w, grounding);
  s.logZ = w.logZ + grounding.foldedLogConstant();
  MapResult m;
  m.assignment = grounding.assignment(w.map);
  m.feasible = true;
  s.map = m;
  return s;
}

void SceneSolution::setRelationMarginals(const SpatialMarginals& m, const SceneGrounding& grounding) {
  for (const GroundedRelation& g : grounding.relations()) {
    const double p = std::clamp(m.marginal(g.relation, g.trajector, g.landmark), 0.0, 1.0);
    marginals[g.var] = {1.0 - p, p};
  }
}

void SceneSolution::fill(const Scene& scene, const SceneGrounding& grounding, SceneReasoning& out) const {
  const FactorGraph& g = grounding.graph();
  out.objectIds.clear();
  for (const SceneObject& o : scene.objects) out.objectIds.push_back(o.id);
  out.variables = g.numVariables();
  out.factors = g.numFactors();
  out.auxiliaryVariables = 0;
  for (bool a : grounding.ground().auxiliary) out.auxiliaryVariables += a ? 1 : 0;

  // The MAP must satisfy every hard factor: checked here on the graph itself.
  out.method = exact ? "exact" : "approximate";
  if (exact) out.marginalErrorBound = 0.0;
  const double mapScore = map ? g.logScore(map->assignment) : -std::numeric_limits<double>::infinity();
  out.feasible = map && map->feasible && mapScore > -std::numeric_limits<double>::infinity();
  out.logZ = logZ;
  out.mapWorld = RelationValues(scene.objects.size());
  if (out.feasible) {
    out.mapWorld = grounding.truth(map->assignment);
    out.mapLogScore = mapScore;
    if (logZ) out.mapLogProbability = *out.mapLogScore - *logZ;
    out.description = describeSceneText(out.objectIds, out.mapWorld);
  }
  out.relations.clear();
  for (const GroundedRelation& gr : grounding.relations()) {
    SceneRelation s;
    s.relation = gr.relation;
    s.trajector = gr.trajector;
    s.landmark = gr.landmark;
    s.perceived = gr.perceived;
    s.source = gr.source;
    s.prior = gr.prior;
    s.marginal = marginals.at(gr.var).at(1);
    s.map = out.feasible && out.mapWorld.get(gr.relation, gr.trajector, gr.landmark);
    out.relations.push_back(s);
  }
}

}  // namespace loci
