#include "scene/scene_approximate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "engine/approx/local_search_map.h"
#include "engine/approx/loopy_bp.h"
#include "engine/base/error.h"
#include "engine/exact/constrained_enumeration.h"
#include "engine/graph/arc_consistency.h"
#include "engine/graph/clamped_graph.h"
#include "scene/scene_exact.h"
#include "scene/spatial_world_sampler.h"

namespace loci {

namespace {

// Every non-base object directly on the first base object: satisfies all twelve axioms.
RelationValues safeWorld(const Scene& scene) {
  RelationValues w(scene.objects.size());
  std::size_t b = 0;
  while (b < scene.objects.size() && !scene.objects[b].base) ++b;
  for (std::size_t x = 0; x < scene.objects.size() && b < scene.objects.size(); ++x)
    if (!scene.objects[x].base) {
      w.set(SpatialRelation::On, x, b);
      w.set(SpatialRelation::OnT, x, b);
    }
  return w;
}

// A support forest: every non-base object directly on one object, base objects the
// roots, On_t the transitive closure of On, no In. Such a world satisfies all twelve
// axioms. Each object is attached, breadth-first from the base objects, to the
// already attached object with the largest perceived On value that is not exactly 0
// (unperceived counts as 0.5), so certain zeros (far pairs) are respected. nullopt
// when some object cannot be attached or some In value is certain (p = 1).
std::optional<RelationValues> supportForest(const Scene& scene, const SceneGrounding& grounding) {
  const std::size_t n = scene.objects.size();
  std::vector<std::vector<double>> pOn(n, std::vector<double>(n, 0.5));
  for (const GroundedRelation& r : grounding.relations()) {
    if (!r.weight) continue;
    if (r.relation == SpatialRelation::In && *r.weight >= 1.0) return std::nullopt;
    if (r.relation == SpatialRelation::On) pOn[r.trajector][r.landmark] = *r.weight;
  }
  std::vector<std::optional<std::size_t>> parent(n);
  std::vector<bool> attached(n, false);
  std::size_t left = 0;
  for (std::size_t x = 0; x < n; ++x) {
    attached[x] = scene.objects[x].base;
    if (!attached[x]) ++left;
  }
  while (left > 0) {
    // Attach one object: the best (object, support) pair with the support attached.
    double best = 0.0;
    std::size_t bx = n, by = n;
    for (std::size_t x = 0; x < n; ++x) {
      if (attached[x]) continue;
      for (std::size_t y = 0; y < n; ++y)
        if (attached[y] && y != x && pOn[x][y] > best) {
          best = pOn[x][y];
          bx = x;
          by = y;
        }
    }
    if (bx == n) return std::nullopt;
    parent[bx] = by;
    attached[bx] = true;
    --left;
  }
  RelationValues w(n);
  for (std::size_t x = 0; x < n; ++x) {
    if (!parent[x]) continue;
    w.set(SpatialRelation::On, x, *parent[x]);
    for (std::optional<std::size_t> y = parent[x]; y; y = parent[*y]) w.set(SpatialRelation::OnT, x, *y);
  }
  return w;
}

// Marginals over the set S of worlds that differ from the MAP world m only in the
// relations of one trajector x, computed on the clamped graph `free`: for each
// non-base x, every free relation variable of another trajector is clamped at m, and
// the constrained enumeration sums x's relations and the auxiliaries (determined by
// the rest) exactly. The sets S_x meet only in m, so with weights relative to w(m),
//   Z_S = sum_x Z_x - (k - 1),   Z_S p_S(v = s) = sum_x Z_x p_x(v = s) - (k - 1) [m_v = s]
// (k trajectors with free relations). Every world of S satisfies the axioms, so these
// marginals respect them (P(On) <= P(On_t), ...), which loopy BP's need not; they are
// exact when S holds all the mass. nullopt when an enumeration exceeds `maxNodes`.
// logZ gets log Z_S of `free`.
std::optional<std::vector<std::vector<double>>> neighbourhoodMarginals(const FactorGraph& free,
                                                                      const ClampedGraph& clamped,
                                                                      const SceneGrounding& grounding,
                                                                      const std::vector<std::size_t>& map,
                                                                      double maxNodes, double& logZ) {
  const std::size_t n = free.numVariables();
  const double mapScore = free.logScore(map);
  std::vector<std::vector<double>> acc(n);
  for (VarId v = 0; v < n; ++v) acc[v].assign(free.variable(v).card(), 0.0);
  std::vector<std::vector<VarId>> rowOf(grounding.objectCount());
  std::vector<bool> isRelation(n, false);
  for (const GroundedRelation& r : grounding.relations())
    if (const auto v = clamped.reducedId(r.var)) {
      rowOf[r.trajector].push_back(*v);
      isRelation[*v] = true;
    }
  double total = 0.0;
  std::size_t k = 0;
  for (const auto& row : rowOf) {
    if (row.empty()) continue;
    ++k;
    std::vector<bool> isFree(n, false);
    for (VarId v : row) isFree[v] = true;
    Evidence e;
    for (VarId v = 0; v < n; ++v)
      if (isRelation[v] && !isFree[v]) e.clamp(v, map[v]);
    const ClampedGraph c(free, e);
    ConstrainedEnumerationParams ep;
    ep.maxNodes = maxNodes;
    InferenceResult r;
    try {
      r = ConstrainedEnumeration(ep).run(c.graph());
    } catch (const ModelTooLarge&) {
      return std::nullopt;
    }
    const double zx = std::exp(*r.logZ + c.logConstant() - mapScore);
    const auto mx = c.expandMarginals(r.marginals);
    for (VarId v = 0; v < n; ++v)
      for (std::size_t st = 0; st < mx[v].size(); ++st) acc[v][st] += zx * mx[v][st];
    total += zx;
  }
  if (k == 0) return std::nullopt;
  const double overlap = static_cast<double>(k - 1);
  total -= overlap;
  for (VarId v = 0; v < n; ++v) {
    acc[v][map[v]] -= overlap;
    for (double& x : acc[v]) x = std::clamp(x / total, 0.0, 1.0);
  }
  logZ = mapScore + std::log(total);
  return acc;
}

// Sum-product or max-product BP, continued with damping when the undamped run does
// not converge (warm start from its messages).
InferenceResult runBP(const FactorGraph& g, const LoopyBPParams& p, double damping, std::size_t& iterations) {
  LoopyBP bp(g, p);
  InferenceResult r = bp.run();
  iterations += r.iterations;
  if (!r.converged() && damping > 0.0 && p.damping < damping) {
    LoopyBPParams q = p;
    q.damping = damping;
    bp.setParams(q);
    r = bp.run();
    iterations += r.iterations;
  }
  return r;
}


// Arc consistency determined every variable: the one world of nonzero probability,
// nothing to propagate or search. Exact when the residual step may run.
SceneSolution determined(const ClampedGraph& clamped, bool residualExact, SceneReasoning& out) {
  SceneSolution s;
  s.marginals = clamped.expandMarginals({});
  s.logZ = clamped.logConstant();
  s.map = MapResult{};
  s.map->assignment = clamped.expand({});
  if (residualExact) {
    s.exact = true;
    out.solver = "arc-consistency";
    out.reason += "; arc consistency determined every variable";
  }
  return s;
}

// Exact marginals and MAP on the variables arc consistency left free; nullopt when
// they are too many even so.
std::optional<SceneSolution> exactOnResidual(const ClampedGraph& clamped, const SceneReasonerParams& params,
                                             SceneReasoning& out) {
  const FactorGraph& free = clamped.graph();
  GroundModelSolve solve;
  try {
    solve = solveGroundModel(free, params.jtMaxCliqueEntries, params.residualEnumerationMaxNodes);
  } catch (const ModelTooLarge&) {
    return std::nullopt;  // too large even after clamping: approximate
  }
  std::string how;
  if (solve.junctionTree) {
    out.solver = "arc-consistency+junction-tree";
    how = "junction tree";
  } else {
    out.iterations = static_cast<std::size_t>(solve.nodes);
    out.solver = "arc-consistency+constrained-enumeration";
    how = "constrained enumeration";
  }
  const InferenceResult& r = solve.result;
  SceneSolution s;
  s.marginals = clamped.expandMarginals(r.marginals);
  if (r.logZ) s.logZ = *r.logZ + clamped.logConstant();
  s.map = MapResult{};
  s.map->assignment = clamped.expand(r.map->assignment);
  s.exact = true;
  out.reason += "; exact on the " + std::to_string(free.numVariables()) +
                " variables arc consistency left free (" + how + ")";
  return s;
}

// The approximate marginals other than Bethe, from a feasible MAP (reducedMap, on the
// clamped graph): Gibbs sampling over forest-form worlds (whose best world replaces the
// MAP when it weighs more), or the MAP's neighbourhood, blended with BP for Blend.
void refineMarginals(const Scene& scene, const SceneGrounding& grounding, const ClampedGraph& clamped,
                     const std::vector<std::size_t>& reducedMap, const SceneReasonerParams& params, SceneSolution& s,
                     SceneReasoning& out) {
  const FactorGraph& g = grounding.graph();
  std::vector<std::size_t>& best = s.map->assignment;
  if (params.approximateMarginals == ApproximateMarginals::Sampling) {
    const SpatialSamples est =
        SpatialWorldSampler::run(baseFlags(scene), perceivedOf(grounding), grounding.truth(best), params.sampler);
    s.setRelationMarginals(est, grounding);
    out.solver += "+forest-sampling";
    out.reason += "; marginals from " + std::to_string(est.sweeps) + " Gibbs sweeps over forest-form worlds" +
                  (est.timeLimited ? " (time limit)" : "");
    const std::vector<std::size_t> better = grounding.assignment(est.best);
    if (g.logScore(better) > g.logScore(best)) best = better;
  } else if (params.approximateMarginals != ApproximateMarginals::Bethe) {
    double logZS = 0.0;
    const auto nb =
        neighbourhoodMarginals(clamped.graph(), clamped, grounding, reducedMap, params.neighbourhoodMaxNodes, logZS);
    if (!nb) return;
    std::vector<std::vector<double>> mixed = clamped.expandMarginals(*nb);
    if (params.approximateMarginals == ApproximateMarginals::Blend && s.logZ) {
      // The worlds of S count exactly (Z_S); BP accounts for the rest of its
      // Bethe mass Z_B, if any: weights Z_S and max(0, Z_B - Z_S).
      const double rest = std::max(0.0, std::exp(*s.logZ - clamped.logConstant() - logZS) - 1.0);
      for (VarId v = 0; v < mixed.size(); ++v)
        for (std::size_t st = 0; st < mixed[v].size(); ++st)
          mixed[v][st] = (mixed[v][st] + rest * s.marginals[v][st]) / (1.0 + rest);
    }
    s.marginals = std::move(mixed);
  }
}

// Sum-product BP for the marginals and log Z, max-product BP decoded for a MAP start,
// local search from it (and, when that stays infeasible, from a world known to satisfy
// the axioms), then the chosen approximate marginals.
SceneSolution propagateAndSearch(const Scene& scene, const SceneGrounding& grounding, const ClampedGraph& clamped,
                                 const SceneReasonerParams& params, SceneReasoning& out) {
  const FactorGraph& free = clamped.graph();
  const InferenceResult r = runBP(free, params.sumProduct, params.dampingIfNeeded, out.iterations);
  out.converged = r.converged();
  SceneSolution s;
  s.marginals = clamped.expandMarginals(r.marginals);
  if (r.logZ) s.logZ = *r.logZ + clamped.logConstant();
  LoopyBPParams mp = params.maxProduct;
  mp.semiring = BPSemiring::MaxProduct;
  const InferenceResult m = runBP(free, mp, params.dampingIfNeeded, out.iterations);
  const LocalSearchMap search(params.search);
  MapResult reducedBest = search.run(free, m.map->assignment);
  if (!reducedBest.feasible) {
    // From a world known to satisfy the axioms: the search keeps it feasible.
    const RelationValues start = supportForest(scene, grounding).value_or(safeWorld(scene));
    const MapResult fromSafe = search.run(free, clamped.restrict(grounding.assignment(start)));
    if (fromSafe.feasible) reducedBest = fromSafe;
  }
  s.map = MapResult{};
  s.map->assignment = clamped.expand(reducedBest.assignment);
  if (reducedBest.feasible) refineMarginals(scene, grounding, clamped, reducedBest.assignment, params, s, out);
  return s;
}

// With a feasible MAP known, the forest enumeration pruned around it bounds every
// marginal's error (and finds the exact MAP: no world at least as good as the known
// one can be pruned); its answer replaces s when the bound is small enough.
void certify(const Scene& scene, const SceneGrounding& grounding, const SceneReasonerParams& params, SceneSolution& s,
             SceneReasoning& out) {
  const double known = grounding.graph().logScore(s.map->assignment);
  if (!(params.method == SceneMethod::Auto && params.exactSolver == SceneExactSolver::WorldForests &&
        params.largeSceneWorldMaxNodes > 0 && params.certifiedPruneBelow > 0 &&
        known > -std::numeric_limits<double>::infinity()))
    return;
  SpatialWorldEnumerationParams wp;
  wp.maxNodes = params.largeSceneWorldMaxNodes;
  wp.pruneBelow = params.certifiedPruneBelow;
  wp.knownLogWeight = known - grounding.foldedLogConstant();  // in the folded weights' terms
  const auto w = enumerateWorlds(scene, grounding, wp);
  if (!w || !(w->droppedMass <= params.certifiedMaxError)) return;
  s = SceneSolution::fromWorlds(*w, grounding);
  s.exact = w->exact();
  out.marginalErrorBound = w->droppedMass;
  out.solver += "+certified-forest-enumeration";
  out.reason += "; marginals certified by the forest enumeration pruned below " +
                reasonNumber(params.certifiedPruneBelow) + " of the MAP (" + reasonNumber(w->nodes) + " placements)";
}

}  // namespace

SceneSolution solveApproximate(const Scene& scene, const SceneGrounding& grounding, const SceneReasonerParams& params,
                               SceneReasoning& out) {
  out.solver = "loopy-bp+local-search";
  out.iterations = 0;
  // States in no world of nonzero probability are pruned by arc consistency over the
  // hard zeros (certain perceived values, p = 0 or 1, start it: geometry gives exactly
  // 0 for far pairs), and the variables left with one state are clamped. They leave
  // the graph (engine/graph/clamped_graph.h): BP and the search see only the free
  // variables, under the same conditional distribution.
  const FactorGraph& g = grounding.graph();
  const std::optional<Evidence> forced = ArcConsistency::forcedStates(g);
  if (!forced) throw InconsistentEvidence("arc consistency emptied a domain");
  const ClampedGraph clamped(g, *forced);
  if (clamped.logConstant() == -std::numeric_limits<double>::infinity())
    throw InconsistentEvidence("the forced states give a factor the value 0");
  const bool residualExact = params.method == SceneMethod::Auto && params.residualEnumerationMaxNodes > 0;
  std::optional<SceneSolution> s;
  if (clamped.graph().numVariables() == 0) s = determined(clamped, residualExact, out);
  else if (residualExact) s = exactOnResidual(clamped, params, out);
  if (!s) s = propagateAndSearch(scene, grounding, clamped, params, out);
  s->map->feasible = true;  // scored on the graph itself by SceneSolution::fill
  certify(scene, grounding, params, *s, out);
  return std::move(*s);
}

}  // namespace loci
