#include "scene/scene_reasoner.h"

#include <algorithm>
#include <string>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "scene/scene_approximate.h"
#include "scene/scene_exact.h"
#include "scene/scene_solution.h"
#include "scene/scene_split.h"
#include "scene/spatial_axiom_model.h"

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

[[noreturn]] void contradiction(const InconsistentEvidence& e) {
  throw InconsistentEvidence(
      "scene: no world satisfying the spatial axioms has nonzero probability under the perceived values (perceived "
      "values of exactly 0 or 1 that contradict the axioms?): " +
      std::string(e.what()));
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
  if (!params_.byComponents) {
    const std::optional<dsl::ParameterSet> priors = classParameters(scene);
    return runWhole(scene, perceiveRelations(scene, params_.perception), priors ? &*priors : nullptr);
  }
  return runSparse(scene, perceiveSparse(scene, params_.perception));
}

SceneReasoning SceneReasoner::run(const Scene& scene, const std::vector<PerceivedRelation>& perceived) const {
  requireBaseObject(scene);
  if (params_.byComponents)
    if (const auto sparse = sparseOfDense(baseFlags(scene), perceived)) return runSparse(scene, *sparse);
  const std::optional<dsl::ParameterSet> priors = classParameters(scene);
  return runWhole(scene, perceived, priors ? &*priors : nullptr);
}

SceneReasoning SceneReasoner::runSparse(const Scene& scene, const std::vector<PerceivedRelation>& sparse) const {
  requireBaseObject(scene);
  const std::optional<dsl::ParameterSet> priors = classParameters(scene);
  const dsl::ParameterSet* classes = priors ? &*priors : nullptr;
  if (!params_.byComponents) return runWhole(scene, densePerceived(baseFlags(scene), sparse), classes);
  const std::vector<ScenePart> parts = splitScene(scene, sparse);
  // One component of everything: as without the split (the same relations listed).
  if (parts.empty() || (parts.size() == 1 && parts[0].objects.size() == scene.objects.size()))
    return runWhole(scene, densePerceived(baseFlags(scene), sparse), classes);
  std::vector<SceneReasoning> reasonings;
  reasonings.reserve(parts.size());
  for (const ScenePart& part : parts) {
    // The forests need no grounding, unless class priors are to be folded in by it.
    std::optional<SceneReasoning> r;
    try {
      if (!classes) r = reasonByForests(part, params_);
    } catch (const InconsistentEvidence& e) {
      contradiction(e);
    }
    reasonings.push_back(r ? std::move(*r) : runWhole(part.scene, part.perceived, classes));
  }
  return combineParts(scene, parts, reasonings);
}

std::optional<dsl::ParameterSet> SceneReasoner::classParameters(const Scene& scene) const {
  const bool classed = std::any_of(scene.objects.begin(), scene.objects.end(),
                                   [](const SceneObject& o) { return !o.objectClass.empty(); });
  if (!classPriors_ || !classed) return std::nullopt;
  return classPriorParameters(*classPriors_);
}

SceneReasoning SceneReasoner::runWhole(const Scene& scene, const std::vector<PerceivedRelation>& perceived,
                                       const dsl::ParameterSet* classes) const {
  const Stopwatch clock;
  const SceneGrounding grounding(scene, perceived, classes ? spatialClassModel() : spatialAxiomModel(),
                                 params_.grounding, classes);
  const double groundingSeconds = clock.seconds();
  SceneReasoning out = infer(scene, grounding);
  out.groundingSeconds = groundingSeconds;
  out.model = classes ? "spatial_classes" : "spatial_axioms";
  out.classPriorsUsed = grounding.hasPriors();
  return out;
}

SceneReasoning SceneReasoner::infer(const Scene& scene, const SceneGrounding& grounding) const {
  requireBaseObject(scene);
  const Stopwatch clock;
  SceneReasoning out;
  SceneSolution solution;
  try {
    solution = solveExact(scene, grounding, params_, out);
    if (!solution.exact) solution = solveApproximate(scene, grounding, params_, out);
  } catch (const InconsistentEvidence& e) {
    contradiction(e);
  }
  solution.fill(scene, grounding, out);
  out.inferenceSeconds = clock.seconds();
  return out;
}

}  // namespace loci
