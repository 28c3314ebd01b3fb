// Exact inference by depth-first enumeration of the assignments with nonzero
// probability, for models whose hard zeros leave few of them (logical constraints:
// spatial axioms, CSP-like models) but whose interaction graph is too dense for a
// junction tree.
//
// Variables are assigned in a fixed order o(0), o(1), ... (greedy: next the variable
// that completes the most factors, then the one sharing the most factors with the
// variables already ordered, then the lowest id), so constraints close early. A factor
// is checked at the position of its last variable; a node whose newly completed factor
// is zero is pruned. Forward checking looks one step further: when all but one
// variable u of a factor are assigned, every state of u at which the factor is zero is
// banned until backtracking, and a variable left without states prunes the node.
//
// With W(x_{o(0..k)}) = sum of log f_a over the factors completed by position k, the
// subtree sums
//   log Z_k(prefix) = log sum_{x_{o(k+1..)}} exp(W(full) - W(prefix))
// are returned by the recursion and combined with log-sum-exp, so
//   log Z = log Z_{-1},
//   log p(x_{o(k)} = s) = log sum_{nodes at depth k with state s} [W(prefix) + log Z_k(prefix)] - log Z,
// one accumulation per node (never per leaf and variable), and the MAP is the leaf of
// largest W (ties: the first leaf met, lowest states first). Everything stays in the
// log domain; zeros are -inf and never meet an arithmetic operation, so no NaN.
//
// Cost: the number of nodes visited, at most about (#variables) x (#solutions) times
// the dead ends; Params::maxNodes bounds it (ModelTooLarge), so a caller can try this
// first and fall back to an approximate method.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

struct ConstrainedEnumerationParams {
  double maxNodes = 5e7;       // search nodes before giving up (ModelTooLarge); <= 0: no limit
  bool forwardChecking = true;  // ban states of a factor's last free variable
  bool marginals = true;        // per-variable marginals (log Z and MAP are always computed)
};

class ConstrainedEnumeration {
 public:
  using Params = ConstrainedEnumerationParams;

  struct Stats {
    double nodes = 0;      // search nodes visited (assignments of one variable)
    double solutions = 0;  // full assignments with nonzero probability
    void print(std::ostream& os) const;
  };

  ConstrainedEnumeration() = default;
  explicit ConstrainedEnumeration(Params p) : params_(p) {}

  // Marginals, log Z and an exact MAP of g given e. Throws InconsistentEvidence when
  // Z = 0 and ModelTooLarge when the search exceeds maxNodes.
  InferenceResult run(const FactorGraph& g, const Evidence& e = {}, Stats* stats = nullptr) const;

  // The static variable order run() uses.
  static std::vector<VarId> order(const FactorGraph& g);

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
