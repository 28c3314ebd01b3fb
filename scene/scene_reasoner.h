// Scene reasoning (issue 4): a perceived scene -> perceived On/In values -> the
// spatial axioms grounded against the objects -> MAP world, marginals and a
// qualitative description.
//
// Methods:
//   exact (exactSolver = WorldForests, the default): the worlds of the axioms
//     enumerated as support and containment forests (scene/spatial_world_enumeration.h,
//     solver "forest-enumeration"), within enumerationMaxNodes placements. This is
//     exact for the shipped axiom model and needs no search over the grounded
//     variables. exactSolver = GroundModel runs a generic solver on the grounding
//     instead: the junction tree when its plan (JunctionTree::plan, no tables built) has
//     a largest clique of at most jtMaxCliqueEntries entries; otherwise the constrained
//     enumeration (engine/exact/constrained_enumeration.h), which visits only worlds that
//     satisfy the hard axioms, within enumerationMaxNodes search nodes.
//   approximate: arc consistency over the hard zeros (engine/graph/arc_consistency.h; the
//     certain perceived values p = 0 or 1 seed it) clamps every variable left with one
//     state and removes it (ClampedGraph: the same conditional distribution over the
//     free variables, log Z shifted by the dropped factors' constant); then sum-product
//     loopy BP in the log domain for the marginals (undamped first; if it does not
//     converge, continued with damping `dampingIfNeeded`), max-product BP decoded for a
//     MAP start, then LocalSearchMap from that start (repair of violated axioms, then
//     ICM improvement). If that is still infeasible, local search runs again from a
//     support forest (every non-base object directly on one object, attached from the
//     base objects along the largest perceived On values that are not exactly 0; On_t
//     its closure, no In), which satisfies all twelve axioms and respects certain zeros,
//     with the auxiliaries completed exactly (SceneGrounding::assignment); failing
//     that, from "every non-base object on the first base object". The result is checked (log score > -inf); an infeasible one is
//     reported with feasible = false, never silently. log P(MAP) uses the Bethe log Z.
//     Marginals (approximateMarginals, default Blend): the worlds S that differ from the
//     MAP world in one trajector's relations are summed exactly (one constrained
//     enumeration per trajector on the clamped graph; the sets meet only in the MAP
//     world), and BP's marginals cover the Bethe mass beyond Z_S:
//       p = (Z_S p_S + max(0, Z_Bethe - Z_S) p_BP) / (Z_S + max(0, Z_Bethe - Z_S)).
//     Measured by bench_scene_accuracy; Bethe alone and MapNeighbourhood alone remain.
//     The default, Sampling, instead runs the Gibbs sampler over forest-form worlds
//     from the MAP world (scene/spatial_world_sampler.h): every state satisfies the
//     axioms, and the best world it visits replaces the MAP when it weighs more.
// Automatic rule (SceneMethod::Auto): exact when the scene has at most
// maxExactNonBase non-base objects and the chosen exact solver finishes within its
// budget (a ModelTooLarge from the enumeration falls back to approximate, and
// SceneReasoning::reason says so). Larger scenes first try the forest enumeration
// within largeSceneWorldMaxNodes placements (geometry rules out most pairs exactly,
// so a 30-object table scene takes ~1e5); then, with the approximate MAP known, the
// same enumeration pruned to worlds within certifiedPruneBelow of it, whose dropped
// mass bounds every marginal's error (SceneReasoning::marginalErrorBound; used when
// the bound is at most certifiedMaxError). Otherwise arc consistency first, and exact on the
// variables it leaves free when they are few (solver "arc-consistency" when it
// determined all, else "arc-consistency+junction-tree" or "+constrained-enumeration",
// within residualEnumerationMaxNodes); approximate when that is too large. Forcing Exact throws
// ModelTooLarge when the budget is exceeded.
//
// A scene with non-base objects but no base object has no world satisfying the axioms
// (On_t u In is a strict partial order by (3)-(9), and by (11) every non-base object
// must have a successor in it, so a maximal element must be a base object); it is
// rejected with a DataError at /objects before grounding.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "dsl/ground/grounder.h"
#include "engine/graph/clamped_graph.h"
#include "engine/exact/constrained_enumeration.h"
#include "engine/approx/local_search_map.h"
#include "engine/approx/loopy_bp.h"
#include "perception/perception_params.h"
#include "perception/scene.h"
#include "scene/scene_grounding.h"
#include "scene/scene_reasoning.h"
#include "scene/spatial_world_sampler.h"

namespace loci {

enum class SceneMethod { Auto, Exact, Approximate };
std::string toString(SceneMethod m);
// "auto", "exact", "approximate"; nullopt otherwise.
std::optional<SceneMethod> parseSceneMethod(const std::string& s);

// Approximate marginals: Bethe (sum-product BP); MapNeighbourhood (exact over the
// worlds differing from the MAP world in one trajector's relations); Blend (those
// worlds exactly, plus BP for the Bethe mass beyond them); Sampling (Gibbs sampling
// of the axioms' worlds in forest form from the MAP, scene/spatial_world_sampler.h;
// the default: an order of magnitude closer to exact than the others).
enum class ApproximateMarginals { Bethe, MapNeighbourhood, Blend, Sampling };

// The exact solver: the shipped axioms' worlds as forests, or a generic solver on the
// grounded model (junction tree, else constrained enumeration).
enum class SceneExactSolver { WorldForests, GroundModel };

struct SceneReasonerParams {
  SceneMethod method = SceneMethod::Auto;
  PerceptionParams perception;
  dsl::GrounderParams grounding = SceneGrounding::defaultParams();
  // Automatic rule.
  std::size_t maxExactNonBase = 5;
  // Exact solvers.
  SceneExactSolver exactSolver = SceneExactSolver::WorldForests;
  double jtMaxCliqueEntries = double(std::size_t{1} << 22);
  // Forests: 5 non-base + 3 base objects with uninformative values take 1e8 (3.5 s);
  // the generic enumeration needs 4e8 for 5 + 2.
  double enumerationMaxNodes = 5e8;
  // Auto beyond maxExactNonBase: the forest enumeration within this many placements
  // (0: skip), and the certified pruned one after the approximate MAP.
  double largeSceneWorldMaxNodes = 2e6;
  double certifiedPruneBelow = 1e-12;
  double certifiedMaxError = 1e-6;
  // Auto beyond maxExactNonBase: after arc consistency, exact inference on the free
  // variables when they are few enough (junction tree within jtMaxCliqueEntries, else
  // constrained enumeration within this many nodes; 0: never, straight to
  // approximate). Forced Approximate never takes this step.
  double residualEnumerationMaxNodes = 1e6;
  // Approximate.
  LoopyBPParams sumProduct = defaultBP(BPSemiring::SumProduct);
  LoopyBPParams maxProduct = defaultBP(BPSemiring::MaxProduct);
  double dampingIfNeeded = 0.5;
  ApproximateMarginals approximateMarginals = ApproximateMarginals::Sampling;
  SpatialWorldSamplerParams sampler;
  double neighbourhoodMaxNodes = 1e6;  // per trajector
  LocalSearchMapParams search = defaultSearch();

  static LoopyBPParams defaultBP(BPSemiring s) {
    LoopyBPParams p;
    p.semiring = s;
    p.schedule = BPSchedule::Sequential;
    p.tolerance = 1e-4;  // marginals to 1e-4 suffice for a description
    // Perceived values as small as exp(-200) occur (far pairs); in linear mode their
    // ratios underflow to spurious zeros, which BP reports as a contradiction.
    p.logDomain = true;
    p.maxIterations = 200;
    p.factorBeliefs = false;
    return p;
  }
  static LocalSearchMapParams defaultSearch() {
    LocalSearchMapParams p;
    p.restarts = 10;
    p.timeLimitSeconds = 0.5;
    return p;
  }
};

class SceneReasoner {
 public:
  SceneReasoner() = default;
  explicit SceneReasoner(SceneReasonerParams p) : params_(std::move(p)) {}

  // Perceives (observations, else geometry), grounds the shipped axiom model and infers.
  SceneReasoning run(const Scene& scene) const;
  // The same with perceived values given by the caller.
  SceneReasoning run(const Scene& scene, const std::vector<PerceivedRelation>& perceived) const;
  // Inference on a grounding already made (for benchmarks that time the stages).
  SceneReasoning infer(const Scene& scene, const SceneGrounding& grounding) const;

  const SceneReasonerParams& params() const { return params_; }

 private:
  // Exact marginals and MAP on the clamped graph; false when it is too large.
  bool exactOnResidual(const FactorGraph& free, const ClampedGraph& clamped, InferenceResult& r, MapResult& best,
                       SceneReasoning& out) const;

  SceneReasonerParams params_;
};

}  // namespace loci
