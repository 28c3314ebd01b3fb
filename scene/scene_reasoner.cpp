#include "scene/scene_reasoner.h"
#include "engine/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/graph/arc_consistency.h"
#include "engine/graph/clamped_graph.h"
#include "engine/base/error.h"
#include "engine/exact/junction_tree.h"
#include "scene/scene_description.h"
#include "scene/spatial_axiom_model.h"
#include "scene/spatial_world_enumeration.h"

namespace loci {

namespace {

void requireBaseObject(const Scene& scene) {
  bool base = false, nonBase = false;
  for (const SceneObject& o : scene.objects) (o.base ? base : nonBase) = true;
  if (nonBase && !base)
    throw DataError("/objects",
                    "a scene with non-base objects needs at least one base object (\"base\": true): otherwise no "
                    "world satisfies the spatial axioms (every object must rest on or in something)");
}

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
    if (!r.perceived) continue;
    if (r.relation == SpatialRelation::In && *r.perceived >= 1.0) return std::nullopt;
    if (r.relation == SpatialRelation::On) pOn[r.trajector][r.landmark] = *r.perceived;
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

std::vector<bool> baseFlags(const Scene& scene) {
  std::vector<bool> base;
  for (const SceneObject& o : scene.objects) base.push_back(o.base);
  return base;
}

// The perceived values the grounding holds, as the forest solvers read them.
std::vector<PerceivedRelation> perceivedOf(const SceneGrounding& grounding) {
  std::vector<PerceivedRelation> perceived;
  for (const GroundedRelation& r : grounding.relations())
    if (r.perceived) perceived.push_back(PerceivedRelation{r.relation, r.trajector, r.landmark, r.perceived, r.source});
  return perceived;
}

// Marginals of the relation variables from the forest solvers' atoms (auxiliaries,
// which the output does not show, keep what they had).
void setMarginals(const SpatialMarginals& m, const SceneGrounding& grounding, InferenceResult& r) {
  for (const GroundedRelation& g : grounding.relations()) {
    const double p = std::clamp(m.marginal(g.relation, g.trajector, g.landmark), 0.0, 1.0);
    r.marginals[g.var] = {1.0 - p, p};
  }
}

// The forest enumeration of the axioms' worlds on the grounding's perceived values;
// nullopt past maxNodes. Throws InconsistentEvidence when no world has weight.
std::optional<SpatialWorlds> enumerateWorlds(const Scene& scene, const SceneGrounding& grounding,
                                             const SpatialWorldEnumerationParams& p) {
  try {
    return SpatialWorldEnumeration::run(baseFlags(scene), perceivedOf(grounding), p);
  } catch (const ModelTooLarge&) {
    return std::nullopt;
  }
}

// The enumeration's answer in the grounding's terms: marginals per relation variable
// (auxiliaries, which the output does not show, get [1, 0]), log Z, the MAP world with
// its auxiliaries completed.
void fromWorlds(const SpatialWorlds& w, const SceneGrounding& grounding, InferenceResult& r,
                std::optional<MapResult>& map) {
  r.marginals.assign(grounding.graph().numVariables(), {1.0, 0.0});
  setMarginals(w, grounding, r);
  r.logZ = w.logZ;
  MapResult m;
  m.assignment = grounding.assignment(w.map);
  m.feasible = true;
  map = m;
}

std::string placements(double n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

[[noreturn]] void contradiction(const InconsistentEvidence& e) {
  throw InconsistentEvidence(
      "scene: no world satisfying the spatial axioms has nonzero probability under the perceived values (perceived "
      "values of exactly 0 or 1 that contradict the axioms?): " +
      std::string(e.what()));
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

}  // namespace

std::string toString(SceneMethod m) {
  switch (m) {
    case SceneMethod::Auto: return "auto";
    case SceneMethod::Exact: return "exact";
    case SceneMethod::Approximate: return "approximate";
  }
  return "?";
}

std::optional<SceneMethod> parseSceneMethod(const std::string& s) {
  for (SceneMethod m : {SceneMethod::Auto, SceneMethod::Exact, SceneMethod::Approximate})
    if (toString(m) == s) return m;
  return std::nullopt;
}

SceneReasoning SceneReasoner::run(const Scene& scene) const {
  requireBaseObject(scene);
  return run(scene, perceiveRelations(scene, params_.perception));
}

SceneReasoning SceneReasoner::run(const Scene& scene, const std::vector<PerceivedRelation>& perceived) const {
  requireBaseObject(scene);
  const Stopwatch clock;
  const SceneGrounding grounding(scene, perceived, spatialAxiomModel(), params_.grounding);
  const double groundingSeconds = clock.seconds();
  SceneReasoning out = infer(scene, grounding);
  out.groundingSeconds = groundingSeconds;
  return out;
}

bool SceneReasoner::exactOnResidual(const FactorGraph& free, const ClampedGraph& clamped, InferenceResult& r,
                                    MapResult& best, SceneReasoning& out) const {
  try {
    JunctionTreeParams jp;
    jp.map = true;
    jp.factorMarginals = false;
    const JunctionTree jt(jp);
    const double clique = jt.plan(free).cost().maxCliqueEntries;
    std::string how;
    if (clique <= params_.jtMaxCliqueEntries) {
      r = jt.run(free);
      out.solver = "arc-consistency+junction-tree";
      how = "junction tree";
    } else {
      ConstrainedEnumerationParams ep;
      ep.maxNodes = params_.residualEnumerationMaxNodes;
      ConstrainedEnumeration::Stats stats;
      r = ConstrainedEnumeration(ep).run(free, {}, &stats);
      out.iterations = static_cast<std::size_t>(stats.nodes);
      out.solver = "arc-consistency+constrained-enumeration";
      how = "constrained enumeration";
    }
    r.marginals = clamped.expandMarginals(r.marginals);
    if (r.logZ) r.logZ = *r.logZ + clamped.logConstant();
    best.assignment = clamped.expand(r.map->assignment);
    out.reason += "; exact on the " + std::to_string(free.numVariables()) +
                  " variables arc consistency left free (" + how + ")";
    return true;
  } catch (const ModelTooLarge&) {
    return false;  // too large even after clamping: approximate
  }
}

SceneReasoning SceneReasoner::infer(const Scene& scene, const SceneGrounding& grounding) const {
  requireBaseObject(scene);
  const Stopwatch clock;
  const FactorGraph& g = grounding.graph();
  SceneReasoning out;
  for (const SceneObject& o : scene.objects) out.objectIds.push_back(o.id);
  out.variables = g.numVariables();
  out.factors = g.numFactors();
  for (bool a : grounding.ground().auxiliary) out.auxiliaryVariables += a ? 1 : 0;

  InferenceResult r;
  std::optional<MapResult> map;
  bool exact = false;
  const bool small = grounding.nonBaseCount() <= params_.maxExactNonBase;
  const bool forests = params_.exactSolver == SceneExactSolver::WorldForests;
  if (forests && (params_.method == SceneMethod::Exact || (params_.method == SceneMethod::Auto && small))) {
    try {
      SpatialWorldEnumerationParams wp;
      wp.maxNodes = params_.enumerationMaxNodes;
      if (const auto w = enumerateWorlds(scene, grounding, wp)) {
        fromWorlds(*w, grounding, r, map);
        out.solver = "forest-enumeration";
        out.reason = "the axioms' worlds enumerated as support and containment forests (" + placements(w->worlds) +
                     " worlds, " + placements(w->nodes) + " placements)";
        out.iterations = static_cast<std::size_t>(w->nodes);
        exact = true;
      } else if (params_.method == SceneMethod::Exact) {
        throw ModelTooLarge("scene: the forest enumeration needs more than " + placements(params_.enumerationMaxNodes) +
                            " placements");
      } else {
        out.reason = "exact refused (more than " + placements(params_.enumerationMaxNodes) +
                     " placements); approximate";
      }
    } catch (const InconsistentEvidence& e) {
      contradiction(e);
    }
  } else if (params_.method == SceneMethod::Exact || (params_.method == SceneMethod::Auto && small)) {
    try {
      JunctionTreeParams jp;
      jp.map = true;
      jp.factorMarginals = false;
      const JunctionTree jt(jp);
      const double clique = jt.plan(g).cost().maxCliqueEntries;
      if (clique <= params_.jtMaxCliqueEntries) {
        out.solver = "junction-tree";
        out.reason = "junction tree plan fits (largest clique " + std::to_string(static_cast<long long>(clique)) +
                     " entries)";
        r = jt.run(g);
      } else {
        out.solver = "constrained-enumeration";
        out.reason = "junction tree too wide (largest clique 2^" +
                     std::to_string(static_cast<int>(std::lround(std::log2(clique)))) +
                     " entries); enumeration of the worlds satisfying the axioms";
        ConstrainedEnumerationParams ep;
        ep.maxNodes = params_.enumerationMaxNodes;
        ConstrainedEnumeration::Stats stats;
        r = ConstrainedEnumeration(ep).run(g, {}, &stats);
        out.iterations = static_cast<std::size_t>(stats.nodes);
      }
      map = r.map;
      exact = true;
    } catch (const ModelTooLarge& e) {
      if (params_.method == SceneMethod::Exact) throw;
      out.reason = std::string("exact refused (") + e.what() + "); approximate";
    } catch (const InconsistentEvidence& e) {
      contradiction(e);
    }
  } else if (params_.method == SceneMethod::Auto) {
    out.reason = std::to_string(grounding.nonBaseCount()) + " non-base objects > " +
                 std::to_string(params_.maxExactNonBase) + " (exact limit)";
    if (forests && params_.largeSceneWorldMaxNodes > 0) {
      try {
        SpatialWorldEnumerationParams wp;
        wp.maxNodes = params_.largeSceneWorldMaxNodes;
        if (const auto w = enumerateWorlds(scene, grounding, wp)) {
          fromWorlds(*w, grounding, r, map);
          out.solver = "forest-enumeration";
          out.reason += ", but the forest enumeration finished within its budget (" + placements(w->worlds) +
                        " worlds, " + placements(w->nodes) + " placements)";
          out.iterations = static_cast<std::size_t>(w->nodes);
          exact = true;
        } else {
          out.reason += "; forest enumeration over " + placements(params_.largeSceneWorldMaxNodes) + " placements";
        }
      } catch (const InconsistentEvidence& e) {
        contradiction(e);
      }
    }
  } else {
    out.reason = "approximate requested";
  }

  if (!exact) {
    out.solver = "loopy-bp+local-search";
    out.iterations = 0;
    try {
      // States in no world of nonzero probability are pruned by arc consistency over
      // the hard zeros (certain perceived values, p = 0 or 1, start it: geometry gives
      // exactly 0 for far pairs), and the variables left with one state are clamped.
      // They leave the graph (engine/graph/clamped_graph.h): BP and the search see only the
      // free variables, under the same conditional distribution.
      const std::optional<Evidence> forced = ArcConsistency::forcedStates(g);
      if (!forced) throw InconsistentEvidence("arc consistency emptied a domain");
      const ClampedGraph clamped(g, *forced);
      if (clamped.logConstant() == -std::numeric_limits<double>::infinity())
        throw InconsistentEvidence("the forced states give a factor the value 0");
      const FactorGraph& free = clamped.graph();
      MapResult best;
      const bool residualExact = params_.method == SceneMethod::Auto && params_.residualEnumerationMaxNodes > 0;
      if (free.numVariables() == 0) {
        // Arc consistency determined every variable: the one world of nonzero
        // probability, nothing to propagate or search.
        r.marginals = clamped.expandMarginals({});
        r.logZ = clamped.logConstant();
        best.assignment = clamped.expand({});
        if (residualExact) {
          exact = true;
          out.solver = "arc-consistency";
          out.reason += "; arc consistency determined every variable";
        }
      } else if (residualExact && exactOnResidual(free, clamped, r, best, out)) {
        exact = true;
      } else {
        r = runBP(free, params_.sumProduct, params_.dampingIfNeeded, out.iterations);
        out.converged = r.converged();
        r.marginals = clamped.expandMarginals(r.marginals);
        if (r.logZ) r.logZ = *r.logZ + clamped.logConstant();
        LoopyBPParams mp = params_.maxProduct;
        mp.semiring = BPSemiring::MaxProduct;
        const InferenceResult m = runBP(free, mp, params_.dampingIfNeeded, out.iterations);
        const LocalSearchMap search(params_.search);
        MapResult reducedBest = search.run(free, m.map->assignment);
        if (!reducedBest.feasible) {
          // From a world known to satisfy the axioms: the search keeps it feasible.
          const RelationValues start = supportForest(scene, grounding).value_or(safeWorld(scene));
          const MapResult fromSafe = search.run(free, clamped.restrict(grounding.assignment(start)));
          if (fromSafe.feasible) reducedBest = fromSafe;
        }
        best.assignment = clamped.expand(reducedBest.assignment);
        if (params_.approximateMarginals == ApproximateMarginals::Sampling && reducedBest.feasible) {
          const SpatialSamples est = SpatialWorldSampler::run(baseFlags(scene), perceivedOf(grounding),
                                                              grounding.truth(best.assignment), params_.sampler);
          setMarginals(est, grounding, r);
          out.solver += "+forest-sampling";
          out.reason += "; marginals from " + std::to_string(est.sweeps) + " Gibbs sweeps over forest-form worlds" +
                        (est.timeLimited ? " (time limit)" : "");
          const std::vector<std::size_t> better = grounding.assignment(est.best);
          if (g.logScore(better) > g.logScore(best.assignment)) best.assignment = better;
        } else if (params_.approximateMarginals != ApproximateMarginals::Bethe && reducedBest.feasible) {
          double logZS = 0.0;
          const auto nb =
              neighbourhoodMarginals(free, clamped, grounding, reducedBest.assignment, params_.neighbourhoodMaxNodes, logZS);
          if (nb) {
            std::vector<std::vector<double>> mixed = clamped.expandMarginals(*nb);
            if (params_.approximateMarginals == ApproximateMarginals::Blend && r.logZ) {
              // The worlds of S count exactly (Z_S); BP accounts for the rest of its
              // Bethe mass Z_B, if any: weights Z_S and max(0, Z_B - Z_S).
              const double rest = std::max(0.0, std::exp(*r.logZ - clamped.logConstant() - logZS) - 1.0);
              for (VarId v = 0; v < mixed.size(); ++v)
                for (std::size_t st = 0; st < mixed[v].size(); ++st)
                  mixed[v][st] = (mixed[v][st] + rest * r.marginals[v][st]) / (1.0 + rest);
            }
            r.marginals = std::move(mixed);
          }
        }
      }
      // Scored on g itself below.
      best.feasible = true;
      map = best;
      // With a feasible MAP known, the forest enumeration pruned around it bounds every
      // marginal's error (and finds the exact MAP: no world at least as good as the
      // known one can be pruned).
      const double known = g.logScore(best.assignment);
      if (params_.method == SceneMethod::Auto && forests && params_.largeSceneWorldMaxNodes > 0 &&
          params_.certifiedPruneBelow > 0 && known > -std::numeric_limits<double>::infinity()) {
        SpatialWorldEnumerationParams wp;
        wp.maxNodes = params_.largeSceneWorldMaxNodes;
        wp.pruneBelow = params_.certifiedPruneBelow;
        wp.knownLogWeight = known;
        const auto w = enumerateWorlds(scene, grounding, wp);
        if (w && w->droppedMass <= params_.certifiedMaxError) {
          fromWorlds(*w, grounding, r, map);
          out.marginalErrorBound = w->droppedMass;
          out.solver += "+certified-forest-enumeration";
          out.reason += "; marginals certified by the forest enumeration pruned below " +
                        placements(params_.certifiedPruneBelow) + " of the MAP (" + placements(w->nodes) +
                        " placements)";
          exact = w->exact();
        }
      }
    } catch (const InconsistentEvidence& e) {
      contradiction(e);
    }
  }

  // The MAP must satisfy every hard factor: checked here on the graph itself.
  out.method = exact ? "exact" : "approximate";
  if (exact) out.marginalErrorBound = 0.0;
  const double mapScore = map ? g.logScore(map->assignment) : -std::numeric_limits<double>::infinity();
  out.feasible = map && map->feasible && mapScore > -std::numeric_limits<double>::infinity();
  out.logZ = r.logZ;
  out.mapWorld = RelationValues(scene.objects.size());
  if (out.feasible) {
    out.mapWorld = grounding.truth(map->assignment);
    out.mapLogScore = mapScore;
    if (r.logZ) out.mapLogProbability = *out.mapLogScore - *r.logZ;
    out.description = describeSceneText(out.objectIds, out.mapWorld);
  }
  for (const GroundedRelation& gr : grounding.relations()) {
    SceneRelation s;
    s.relation = gr.relation;
    s.trajector = gr.trajector;
    s.landmark = gr.landmark;
    s.perceived = gr.perceived;
    s.source = gr.source;
    s.marginal = r.marginals.at(gr.var).at(1);
    s.map = out.feasible && out.mapWorld.get(gr.relation, gr.trajector, gr.landmark);
    out.relations.push_back(s);
  }
  out.inferenceSeconds = clock.seconds();
  return out;
}

}  // namespace loci
