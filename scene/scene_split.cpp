#include "scene/scene_split.h"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>

#include "engine/base/error.h"
#include "scene/scene_description.h"
#include "scene/scene_exact.h"
#include "scene/spatial_components.h"
#include "scene/spatial_world_enumeration.h"

namespace loci {

namespace {

std::vector<bool> baseOf(const Scene& scene) {
  std::vector<bool> base;
  base.reserve(scene.objects.size());
  for (const SceneObject& o : scene.objects) base.push_back(o.base);
  return base;
}

bool onOrIn(const PerceivedRelation& r) { return r.relation != SpatialRelation::OnT; }

void requireValid(const std::vector<bool>& base, const PerceivedRelation& r) {
  const std::size_t n = base.size();
  if (r.trajector >= n || r.landmark >= n || r.trajector == r.landmark || base[r.trajector])
    throw InvalidArgument("scene: a perceived " + relationName(r.relation) + " entry (" + std::to_string(r.trajector) +
                          ", " + std::to_string(r.landmark) +
                          ") names no pair of distinct objects with a non-base first argument");
  if (r.p && !(*r.p >= 0.0 && *r.p <= 1.0))
    throw InvalidArgument("scene: a perceived value outside [0, 1] for " + relationName(r.relation) + "(" +
                          std::to_string(r.trajector) + ", " + std::to_string(r.landmark) + ")");
}

// Slot of relation r (On 0, In 1) of the pair (x, y) among n objects.
std::size_t slotOf(const PerceivedRelation& r, std::size_t n) {
  return (r.trajector * n + r.landmark) * 2 + (r.relation == SpatialRelation::In ? 1 : 0);
}

[[noreturn]] void baseless(const Scene& scene, const SpatialComponent& c) {
  std::string ids;
  for (std::size_t k = 0; k < c.objects.size() && k < 5; ++k)
    ids += (k ? ", " : "") + scene.objects[c.objects[k]].id;
  if (c.objects.size() > 5) ids += ", ...";
  throw InconsistentEvidence("scene: no world satisfying the spatial axioms has nonzero probability: the objects " +
                             ids + " can rest on or be in no base object (every pair linking them to one is perceived "
                             "as exactly 0), but every object must rest on or be in something");
}

}  // namespace

std::vector<PerceivedRelation> densePerceived(const std::vector<bool>& base,
                                              const std::vector<PerceivedRelation>& sparse) {
  const std::size_t n = base.size();
  std::vector<const PerceivedRelation*> listed(2 * n * n, nullptr);
  for (const PerceivedRelation& r : sparse) {
    if (!onOrIn(r)) continue;
    requireValid(base, r);
    listed[slotOf(r, n)] = &r;  // a repeated pair: the last entry, as the grounding takes it
  }
  std::vector<PerceivedRelation> out;
  for (std::size_t x = 0; x < n; ++x) {
    if (base[x]) continue;
    for (std::size_t y = 0; y < n; ++y) {
      if (y == x) continue;
      for (SpatialRelation rel : {SpatialRelation::On, SpatialRelation::In}) {
        const PerceivedRelation zero{rel, x, y, 0.0, PerceptionSource::Geometry};
        const PerceivedRelation* r = listed[slotOf(zero, n)];
        out.push_back(r ? *r : zero);
      }
    }
  }
  return out;
}

std::optional<std::vector<PerceivedRelation>> sparseOfDense(const std::vector<bool>& base,
                                                            const std::vector<PerceivedRelation>& dense) {
  const std::size_t n = base.size();
  const std::size_t nonBase = static_cast<std::size_t>(std::count(base.begin(), base.end(), false));
  const std::size_t pairs = 2 * nonBase * (n == 0 ? 0 : n - 1);
  std::size_t onIn = 0;
  for (const PerceivedRelation& r : dense) onIn += onOrIn(r) ? 1 : 0;
  if (onIn != pairs) return std::nullopt;
  std::vector<bool> seen(2 * n * n, false);
  std::vector<PerceivedRelation> out;
  for (const PerceivedRelation& r : dense) {
    if (!onOrIn(r)) continue;
    requireValid(base, r);
    if (seen[slotOf(r, n)]) return std::nullopt;
    seen[slotOf(r, n)] = true;
    if (!r.geometricZero()) out.push_back(r);
  }
  return out;
}

std::vector<ScenePart> splitScene(const Scene& scene, const std::vector<PerceivedRelation>& sparse) {
  const std::vector<bool> base = baseOf(scene);
  for (const PerceivedRelation& r : sparse)
    if (onOrIn(r)) requireValid(base, r);
  std::vector<ScenePart> parts;
  for (SpatialComponent& c : spatialComponents(base, sparse)) {
    if (std::none_of(c.base.begin(), c.base.end(), [](bool b) { return b; })) baseless(scene, c);
    ScenePart part;
    for (std::size_t g : c.objects) {
      const SceneObject& o = scene.objects[g];
      SceneObject copy;
      copy.id = o.id;
      copy.objectClass = o.objectClass;
      copy.base = o.base;
      part.scene.objects.push_back(std::move(copy));
    }
    part.objects = std::move(c.objects);
    part.perceived = densePerceived(c.base, c.perceived);
    part.sparse = std::move(c.perceived);
    parts.push_back(std::move(part));
  }
  return parts;
}

std::optional<SceneReasoning> reasonByForests(const ScenePart& part, const SceneReasonerParams& params) {
  std::vector<bool> base;
  for (const SceneObject& o : part.scene.objects) base.push_back(o.base);
  const std::size_t nonBase = static_cast<std::size_t>(std::count(base.begin(), base.end(), false));
  const bool small = nonBase <= params.maxExactNonBase;
  if (params.exactSolver != SceneExactSolver::WorldForests || params.method == SceneMethod::Approximate ||
      (!small && params.method != SceneMethod::Exact && !(params.largeSceneWorldMaxNodes > 0)))
    return std::nullopt;
  SpatialWorldEnumerationParams wp;
  wp.unlisted = UnlistedPairs::Zero;
  wp.maxNodes = small || params.method == SceneMethod::Exact ? params.enumerationMaxNodes
                                                               : params.largeSceneWorldMaxNodes;
  SpatialWorlds w;
  try {
    w = SpatialWorldEnumeration::run(base, part.sparse, wp);
  } catch (const ModelTooLarge&) {
    return std::nullopt;
  }
  std::map<std::tuple<std::size_t, std::size_t, SpatialRelation>, const PerceivedRelation*> listed;
  for (const PerceivedRelation& r : part.sparse) listed[{r.trajector, r.landmark, r.relation}] = &r;
  SceneReasoning out;
  for (const SceneObject& o : part.scene.objects) out.objectIds.push_back(o.id);
  for (std::size_t x = 0; x < w.rows.size(); ++x)
    for (const SpatialMarginals::Entry& e : w.rows[x])
      for (const auto& [rel, marginal] : {std::pair{SpatialRelation::On, e.on}, std::pair{SpatialRelation::In, e.in},
                                          std::pair{SpatialRelation::OnT, e.onT}}) {
        SceneRelation r;
        r.relation = rel, r.trajector = x, r.landmark = e.landmark;
        if (rel != SpatialRelation::OnT) r.perceived = 0.0, r.source = PerceptionSource::Geometry;
        if (const auto it = listed.find({x, e.landmark, rel}); it != listed.end())
          r.perceived = it->second->p, r.source = it->second->source;
        r.marginal = std::clamp(marginal, 0.0, 1.0);
        r.map = w.map.get(rel, x, e.landmark);
        out.relations.push_back(r);
      }
  out.method = "exact";
  out.solver = "forest-enumeration";
  out.reason = "the axioms' worlds enumerated as support and containment forests over the pairs perception allows, "
               "without grounding (" + reasonNumber(w.worlds) + " worlds, " + reasonNumber(w.nodes) + " placements)";
  out.mapWorld = w.map;
  out.feasible = true;
  out.logZ = w.logZ;
  out.mapLogScore = w.mapLogScore;
  out.mapLogProbability = w.mapLogScore - w.logZ;
  out.marginalErrorBound = 0.0;
  out.iterations = static_cast<std::size_t>(w.nodes);
  out.variables = out.relations.size();
  return out;
}

SceneReasoning combineParts(const Scene& scene, const std::vector<ScenePart>& parts,
                            const std::vector<SceneReasoning>& reasonings) {
  LOCI_REQUIRE(parts.size() == reasonings.size(), "combineParts: one reasoning per part");
  const std::size_t n = scene.objects.size();
  SceneReasoning out;
  for (const SceneObject& o : scene.objects) out.objectIds.push_back(o.id);
  out.mapWorld = RelationValues(n);
  out.method = "exact";
  out.feasible = true;
  out.logZ = 0.0;
  out.mapLogScore = 0.0;
  out.marginalErrorBound = 0.0;
  out.components = parts.size();
  std::map<std::string, std::size_t> solvers;  // how many parts each solver answered
  std::size_t largest = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const ScenePart& part = parts[k];
    const SceneReasoning& r = reasonings[k];
    for (SceneRelation rel : r.relations) {
      rel.trajector = part.objects[rel.trajector];
      rel.landmark = part.objects[rel.landmark];
      out.relations.push_back(rel);
    }
    for (std::size_t x = 0; x < r.mapWorld.size(); ++x)
      for (const RelationValues::Entry& e : r.mapWorld.row(x))
        for (SpatialRelation rel : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT})
          if (e.has(rel)) out.mapWorld.set(rel, part.objects[x], part.objects[e.landmark]);
    if (r.method != "exact") out.method = r.method;
    out.feasible = out.feasible && r.feasible;
    out.converged = out.converged && r.converged;
    out.logZ = r.logZ && out.logZ ? std::optional<double>(*out.logZ + *r.logZ) : std::nullopt;
    out.mapLogScore = r.mapLogScore && out.mapLogScore ? std::optional<double>(*out.mapLogScore + *r.mapLogScore)
                                                       : std::nullopt;
    out.marginalErrorBound = r.marginalErrorBound && out.marginalErrorBound
                                 ? std::optional<double>(std::max(*out.marginalErrorBound, *r.marginalErrorBound))
                                 : std::nullopt;
    out.classPriorsUsed = out.classPriorsUsed || r.classPriorsUsed;
    out.model = r.model;
    out.iterations += r.iterations;
    out.variables += r.variables;
    out.factors += r.factors;
    out.auxiliaryVariables += r.auxiliaryVariables;
    out.groundingSeconds += r.groundingSeconds;
    out.inferenceSeconds += r.inferenceSeconds;
    ++solvers[r.solver];
    if (part.objects.size() > parts[largest].objects.size()) largest = k;
  }
  // Scene order: by trajector, landmark, then On, In, On_t, as one grounding lists them.
  std::sort(out.relations.begin(), out.relations.end(), [](const SceneRelation& a, const SceneRelation& b) {
    return std::tie(a.trajector, a.landmark, a.relation) < std::tie(b.trajector, b.landmark, b.relation);
  });
  std::size_t nonBase = 0;
  for (const SceneObject& o : scene.objects) nonBase += o.base ? 0 : 1;
  out.omittedRelations = 3 * nonBase * (n == 0 ? 0 : n - 1) - out.relations.size();
  std::string counts;
  for (const auto& [solver, count] : solvers) {
    out.solver += (out.solver.empty() ? "" : ", ") + solver;
    counts += (counts.empty() ? "" : ", ") + std::to_string(count) + " " + solver;
  }
  if (parts.size() == 1)
    out.reason = reasonings[0].reason;
  else if (!parts.empty())
    out.reason = std::to_string(parts.size()) + " independent components, each solved alone (" + counts +
                 "); the largest, " + std::to_string(parts[largest].objects.size()) +
                 " objects: " + reasonings[largest].reason;
  if (!out.feasible) {
    out.mapWorld = RelationValues(n);
    out.mapLogScore.reset();
    for (SceneRelation& rel : out.relations) rel.map = false;
  } else {
    out.description = describeSceneText(out.objectIds, out.mapWorld);
    if (out.logZ) out.mapLogProbability = *out.mapLogScore - *out.logZ;
  }
  return out;
}

}  // namespace loci
