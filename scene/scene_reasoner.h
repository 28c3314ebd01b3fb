// SceneReasoner and its parameters: scene reasoning (issue 4) from a perceived scene
// to the MAP world, marginals and a qualitative description under the spatial axioms.
//
// Pipeline: perceived On/In values (perception/perceive_relations.h) -> the shipped
// axioms grounded against the objects (scene/scene_grounding.h) -> an exact stage
// (scene/scene_exact.h), else an approximate one (scene/scene_approximate.h) -> the
// result (scene/scene_solution.h fills SceneReasoning).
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
//     that, from "every non-base object on the first base object". The result is
//     checked (log score > -inf); an infeasible one is reported with feasible = false,
//     never silently. log P(MAP) uses the Bethe log Z.
//     Marginals (approximateMarginals), from a feasible MAP:
//       Sampling (the default): the Gibbs sampler over forest-form worlds from the MAP
//         world (scene/spatial_world_sampler.h); every state satisfies the axioms, and
//         the best world it visits replaces the MAP when it weighs more.
//       Blend: the worlds S that differ from the MAP world in one trajector's relations
//         are summed exactly (one constrained enumeration per trajector on the clamped
//         graph, within neighbourhoodMaxNodes; the sets meet only in the MAP world),
//         and BP's marginals cover the Bethe mass beyond Z_S:
//           p = (Z_S p_S + max(0, Z_Bethe - Z_S) p_BP) / (Z_S + max(0, Z_Bethe - Z_S)).
//       MapNeighbourhood: the worlds S alone. Bethe: BP's marginals alone.
//     Measured against exact by bench_scene_accuracy.
// Automatic rule (SceneMethod::Auto): exact when the scene has at most
// maxExactNonBase non-base objects and the chosen exact solver finishes within its
// budget (a ModelTooLarge from the enumeration falls back, and SceneReasoning::reason
// says so). Larger scenes first try the forest enumeration (exactSolver =
// WorldForests) within largeSceneWorldMaxNodes placements (geometry rules out most
// pairs exactly, so a 30-object table scene takes ~1e5). A scene still without an
// answer goes to arc consistency, then to exact inference on the variables it leaves
// free when they are few (solver "arc-consistency" when it determined all, else
// "arc-consistency+junction-tree" or "+constrained-enumeration", within
// residualEnumerationMaxNodes), else to the approximate method. Last, with the MAP
// known (and exactSolver = WorldForests), the forest enumeration within
// largeSceneWorldMaxNodes pruned to worlds within certifiedPruneBelow of it: its
// dropped mass bounds every marginal's error (SceneReasoning::marginalErrorBound), and
// its answer replaces the one before when that bound is at most certifiedMaxError.
// Forcing Exact throws ModelTooLarge when the budget is exceeded; forcing Approximate
// skips every exact step (the residual one and the certification too).
//
// Components (byComponents, the default): the scene is first split into its
// independent components under the sparse perception (scene/scene_split.h: objects
// linked by a pair whose perceived On or In is not exactly 0), and each is solved
// alone: by the forests on its sparse pairs without grounding when they finish within
// the rule's budgets (no class priors), else grounded and solved by the rule above (its
// own non-base objects counted). The answers are combined exactly: MAP world the union,
// log Z the sum, marginals the components'. The pairs between components carry no
// variable and are not listed. A scene of one component holding every object is solved
// whole, as without the split.
//
// A scene with non-base objects but no base object has no world satisfying the axioms
// (On_t u In is a strict partial order by (3)-(9), and by (11) every non-base object
// must have a successor in it, so a maximal element must be a base object); it is
// rejected with a DataError at /objects before grounding.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dsl/ground/grounder.h"
#include "engine/approx/local_search_map.h"
#include "engine/approx/loopy_bp.h"
#include "kb/default/relation_priors.h"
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
  // Split into independent components before grounding (false: ground the whole scene,
  // cubic in the objects).
  bool byComponents = true;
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
  // Auto: beyond maxExactNonBase, the forest enumeration within this many placements;
  // after the approximate stage, the certified pruned one within as many (0: neither).
  double largeSceneWorldMaxNodes = 2e6;
  double certifiedPruneBelow = 1e-12;
  double certifiedMaxError = 1e-6;
  // Auto, when the exact stage gave no answer: after arc consistency, exact inference
  // on the free variables when they are few enough (junction tree within jtMaxCliqueEntries, else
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
  // With class-pair priors (eq. (15)): scenes with a classed object are grounded with
  // models/spatial_classes.loci and these priors as its parameters.
  SceneReasoner(SceneReasonerParams p, RelationPriors classPriors)
      : params_(std::move(p)), classPriors_(std::move(classPriors)) {}

  // Perceives (observations, else geometry), grounds the shipped axiom model and infers.
  SceneReasoning run(const Scene& scene) const;
  // The same with perceived values given by the caller, in the dense convention of
  // perceiveRelations (a pair not listed is unperceived: no unary). With byComponents,
  // a list naming every pair once is split as its sparse form; any other list is
  // grounded whole.
  SceneReasoning run(const Scene& scene, const std::vector<PerceivedRelation>& perceived) const;
  // The same in the sparse convention of perceiveSparse: a pair not listed is perceived
  // as exactly 0 (by geometry). Throws InvalidArgument for an entry naming no pair.
  SceneReasoning runSparse(const Scene& scene, const std::vector<PerceivedRelation>& sparse) const;
  // Inference on a grounding already made (for benchmarks that time the stages).
  SceneReasoning infer(const Scene& scene, const SceneGrounding& grounding) const;

  const SceneReasonerParams& params() const { return params_; }

 private:
  // The scene grounded and solved at once: with the class model and these parameters
  // (the class priors), or the axioms alone when null.
  SceneReasoning runWhole(const Scene& scene, const std::vector<PerceivedRelation>& perceived,
                          const dsl::ParameterSet* classes) const;
  // The class priors' parameters when the reasoner has priors and some object a class.
  std::optional<dsl::ParameterSet> classParameters(const Scene& scene) const;

  SceneReasonerParams params_;
  std::optional<RelationPriors> classPriors_;
};

}  // namespace loci
