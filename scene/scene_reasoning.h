// SceneReasoning, what scene reasoning returns: per grounded relation its perceived
// value, marginal P(true) and MAP value; the MAP world and its description; how it ran.
//
// Prints as a table and as the JSON of `loci scene`.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perception/perceive_relations.h"
#include "scene/relation_values.h"

namespace loci {

struct SceneRelation {
  SpatialRelation relation = SpatialRelation::On;
  std::size_t trajector = 0;  // indices into objectIds
  std::size_t landmark = 0;
  std::optional<double> perceived;
  PerceptionSource source = PerceptionSource::None;
  std::optional<double> prior;  // the class-pair prior's factor [1 - q, q], if any
  double marginal = 0.0;  // P(true), exact or approximate as SceneReasoning::method says
  bool map = false;       // value in the MAP world
};

struct SceneReasoning {
  std::string method;  // "exact" | "approximate"
  // Which solver ran: "forest-enumeration", "junction-tree" or "constrained-enumeration"
  // (the exact stage); else "arc-consistency", "arc-consistency+junction-tree",
  // "arc-consistency+constrained-enumeration" or "loopy-bp+local-search" (with
  // "+forest-sampling" when sampled), any of these four possibly followed by
  // "+certified-forest-enumeration" (scene/scene_reasoner.h).
  std::string solver;
  std::string reason;  // why this method (the automatic rule's decision)
  // The model grounded: "spatial_axioms" (models/spatial_axioms.loci) or
  // "spatial_classes" (models/spatial_classes.loci: the axioms with class-pair priors,
  // when the reasoner has priors and some object a class); classPriorsUsed: some
  // relation got a class prior (a listed class pair occurs in the scene).
  std::string model = "spatial_axioms";
  bool classPriorsUsed = false;
  std::vector<std::string> objectIds;
  std::vector<SceneRelation> relations;  // one per grounded relation variable
  RelationValues mapWorld;
  // The MAP world has nonzero probability (satisfies every hard axiom). When false, no
  // feasible world was found: mapWorld, description and the log values are not given.
  bool feasible = false;
  std::vector<std::string> description;
  std::optional<double> mapLogProbability;  // log P(MAP); with an approximate log Z when approximate
  std::optional<double> mapLogScore;        // sum_a log f_a at the MAP
  std::optional<double> logZ;               // exact, or the Bethe approximation
  bool converged = true;                    // sum-product BP reached its tolerance (exact: true)
  // Largest possible error of any marginal: 0 when exact, the dropped mass of a
  // certified (pruned) enumeration, none when unknown (loopy BP).
  std::optional<double> marginalErrorBound;
  // BP passes (both runs), placements (forest enumeration) or search nodes (constrained
  // enumeration); 0 for the junction tree.
  std::size_t iterations = 0;
  std::size_t variables = 0, factors = 0, auxiliaryVariables = 0;  // the grounding (summed over components)
  // Independent components grounded and solved one by one (scene/scene_split.h; 1: the
  // whole scene at once), and the On/In/On_t atoms with a non-base first argument that
  // carry no variable and are not in `relations` (false in every world: marginal 0).
  std::size_t components = 1;
  std::size_t omittedRelations = 0;
  double groundingSeconds = 0.0, inferenceSeconds = 0.0;

  // The JSON of `loci scene --json` (issue 4), plus feasible, converged,
  // marginal_error_bound, solver, reason, iterations, map_log_score, log_z and the
  // grounding counts (with components and omitted_relations).
  nlohmann::ordered_json toJson() const;
  // The description and a readable table.
  void print(std::ostream& os) const;
};

}  // namespace loci
