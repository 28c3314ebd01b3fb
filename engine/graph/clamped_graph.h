// A factor graph with some variables clamped, reduced to the variables left free: the
// clamped variables and every factor left with no free variable are dropped, the
// other factors are reduced by the clamps, and the free variables are renumbered
// 0, 1, ... in VarId order (so every reduced scope stays sorted).
//
// For clamps c and free variables y, p(y | c) ∝ prod_a f_a(y_a, c_a): the reduced graph
// defines exactly the conditional, and
//   log Z(g, c) = logConstant + log Z(reduced),
//   logConstant = sum over the dropped factors of log f_a(c_a)   (-inf: Z = 0).
// Unlike condition() (engine/graph/evidence.h), which keeps every variable and adds delta
// unaries, solvers here never see the clamped variables: with most variables forced
// (arc consistency on hard constraints) the reduced graph is a small fraction of g.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"

namespace loci {

class ClampedGraph {
 public:
  // Uses e.hard() only; soft likelihoods are refused (InvalidArgument).
  ClampedGraph(const FactorGraph& g, const Evidence& e);

  const FactorGraph& graph() const { return reduced_; }
  double logConstant() const { return logConstant_; }
  // Reduced id -> id in the original graph.
  const std::vector<VarId>& original() const { return original_; }
  // Id in the reduced graph, or nullopt for a clamped variable.
  std::optional<VarId> reducedId(VarId v) const;

  // A full assignment (original ids) from one of the reduced graph: the clamps plus it.
  std::vector<std::size_t> expand(const std::vector<std::size_t>& reducedAssignment) const;
  // The reduced graph's part of a full assignment.
  std::vector<std::size_t> restrict(const std::vector<std::size_t>& fullAssignment) const;
  // Marginals of every original variable: a delta at the clamp, else the reduced one.
  std::vector<std::vector<double>> expandMarginals(const std::vector<std::vector<double>>& reduced) const;

 private:
  std::size_t n_ = 0;
  std::vector<std::optional<std::size_t>> clamp_;  // per original variable
  std::vector<std::size_t> cards_;                 // per original variable
  std::vector<VarId> original_;
  std::vector<std::optional<VarId>> reducedId_;
  FactorGraph reduced_;
  double logConstant_ = 0.0;
};

}  // namespace loci
