#include "scene/scene_reasoner.h"

#include <string>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "scene/scene_approximate.h"
#include "scene/scene_exact.h"
#include "scene/scene_solution.h"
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
  return run(scene, perceiveRelations(scene, params_.perception));
}

SceneReasoning SceneReasoner::run(const Scene& scene, const std::vector<PerceivedRelation>& perceived) const {
  requireBaseObject(scene);
  const Stopwatch clock;
  bool classed = false;
  for (const SceneObject& o : scene.objects) classed = classed || !o.objectClass.empty();
  const bool withClasses = classPriors_ && classed;
  const dsl::ParameterSet priors = withClasses ? classPriorParameters(*classPriors_) : dsl::ParameterSet{};
  const SceneGrounding grounding(scene, perceived, withClasses ? spatialClassModel() : spatialAxiomModel(),
                                 params_.grounding, withClasses ? &priors : nullptr);
  const double groundingSeconds = clock.seconds();
  SceneReasoning out = infer(scene, grounding);
  out.groundingSeconds = groundingSeconds;
  out.model = withClasses ? "spatial_classes" : "spatial_axioms";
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
