// A solved junction tree kept for reading: log Z and the marginal of any variable, or
// the joint of any set of variables that share a clique, read from its calibrated tables.
//
// Construction runs the junction tree's sum-product (JunctionTreeParams: ordering,
// limits, threads) on g given e and keeps every clique table, each the normalised joint
// marginal of its clique. A read sums the smallest clique holding the scope onto it.
// Thread safety: after construction the object is immutable; every read is const,
// touches no shared scratch memory and may run from any number of threads at once.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "engine/exact/junction_tree.h"
#include "engine/graph/evidence.h"
#include "engine/graph/factor.h"
#include "engine/graph/factor_graph.h"

namespace loci {

class CalibratedTree {
 public:
  // Throws what JunctionTree::run throws: InconsistentEvidence when Z = 0,
  // ModelTooLarge above the table limits.
  CalibratedTree(const FactorGraph& g, const Evidence& e = {}, JunctionTreeParams p = {});
  ~CalibratedTree();
  CalibratedTree(CalibratedTree&&) noexcept;
  CalibratedTree& operator=(CalibratedTree&&) noexcept;

  double logZ() const;
  std::size_t numVariables() const;
  // p(x_v), normalised. InvalidArgument for an unknown variable.
  std::vector<double> marginal(VarId v) const;
  // The joint marginal over `scope` (any order, no repeats), normalised; InvalidArgument
  // when no clique holds the whole scope (see holdsJointly).
  Factor joint(const std::vector<VarId>& scope) const;
  // Whether one clique holds every variable of scope.
  bool holdsJointly(const std::vector<VarId>& scope) const;

 private:
  struct State;
  std::size_t smallestHolding(const std::vector<VarId>& scope) const;  // CliqueTree::kNone: none
  std::unique_ptr<State> s_;
};

}  // namespace loci
