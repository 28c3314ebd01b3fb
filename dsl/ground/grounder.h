// Grounding: a checked Model plus Instances (and a ParameterSet for param("...")
// references) give a GroundModel. Semantics (LWF chain graph):
//   - every variable template gives one variable per binding of its typed parameters
//     that satisfies its condition, named like On(A,B); a template atom whose binding
//     fails the condition does not exist and reads as false in formulas;
//   - cpt/poisson/function/conditional potential `children | parents` are directed
//     edges parent -> child; unconditional potentials and formulas are undirected;
//   - chain components are the connected components of the undirected part; for a
//     component tau with parents, f(x_tau | x_pa) = prod phi / Z(x_pa), and the
//     grounder adds the factor 1/Z(x_pa), computed exactly per parent configuration
//     (refused with ModelTooLarge above Params::maxComponentStates). A component
//     holding a single cpt/poisson/function is normalised already (Z = 1);
//   - a formula with weight mode hard gives [sat ? 1 : 0], `weight w` gives
//     [sat ? e^w : 1], `prob p` gives [sat ? p : 1-p]; wide formulas are cut with
//     auxiliary variables (dsl/ground/formula_compiler.h);
//   - poisson over 0..N: p(k) = e^-l l^k / k! for k < N; the last state N takes the
//     remaining tail mass 1 - sum_{k<N} p(k);
//   - soft evidence: an observation p of evidence template E(args) -> V(...) adds the
//     unary [1-p, p] on V. Evidence factors are likelihoods: they take no part in the
//     chain-component normalisation.
// Grounding works on a fresh GroundModel that is returned only on success, so an error
// (loci::DataError naming the JSON path, GroundingError naming the model line,
// ModelTooLarge) leaves nothing half-built behind. Behind this front: the bindings
// (dsl/ground/bindings.h), the factor tables (factor_generator.h) and the chain
// components (chain_components.h).
#pragma once

#include <cstddef>

#include "dsl/ground/formula_compiler.h"
#include "dsl/ground/ground_model.h"
#include "dsl/ground/instances.h"
#include "dsl/semantic/model.h"
#include "dsl/semantic/parameter_set.h"

namespace loci::dsl {

struct GrounderParams {
  FormulaCompilerParams formulas;
  std::size_t maxComponentStates = std::size_t{1} << 22;  // |tau u pa(tau)| joint states for Z
  // A hard formula's ground table equal to one it already gave for another binding
  // (e.g. the y <-> z swap of a symmetric axiom) is dropped: f * f = f for 0/1
  // tables, so the distribution is the same, with fewer factors. The kept factor's
  // provenance names the first binding; the report counts the factors kept.
  bool dropDuplicateHardFactors = false;
};

class Grounder {
 public:
  using Params = GrounderParams;

  Grounder() = default;
  explicit Grounder(Params p) : params_(p) {}

  GroundModel ground(const Model& model, const Instances& instances, const ParameterSet* parameters = nullptr) const;

 private:
  Params params_;
};

}  // namespace loci::dsl
