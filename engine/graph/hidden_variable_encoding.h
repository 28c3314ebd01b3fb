// The hidden-variable encoding of a factor graph: an equivalent pairwise factor graph,
// for methods that take pairwise models only (tree-reweighted BP).
//
// First, every factor of arity >= 2 whose scope lies within the scope of a factor of
// arity > 2 is multiplied into one such host (the largest scope, then the lowest
// index; a host is never absorbed itself): exact, and it removes the short cycle
// h_a - i - j - h_a that the absorbed factor would close. Then each remaining factor a
// of arity > 2 (times what it absorbed) becomes a hidden variable h_a whose states are
// the nonzero entries of its table, k = 1..K_a with x_a^(k) the scope states of entry k:
//   unary        phi_a(h_a = k)        = f_a(x_a^(k))
//   consistency  c_{a,j}(h_a = k, x_j) = [x_j = x_a^(k)_j]        for every j in a,
// and the other factors are kept as they are. Summing h_a out gives back f_a:
//   sum_k phi_a(k) prod_{j in a} c_{a,j}(k, x_j) = f_a(x_a),
// so Z, the marginals of the original variables and every assignment's probability are
// unchanged. The original variables keep their ids 0..n-1 and names; h_a gets the next
// free id and the name "#factor<a>" ('#' appended while that name is taken). Dropping
// the zero entries keeps the hidden domains small and makes the hard zeros structural
// (0/1 consistency edges). h_a takes a's place in the variable-factor graph, so when
// that graph of g is a tree (a tree of factors), the encoding's pairwise graph is one.
//
// A factor with no nonzero entry makes Z = 0: the constructor throws InconsistentEvidence.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci {

class HiddenVariableEncoding {
 public:
  explicit HiddenVariableEncoding(const FactorGraph& g);

  // The pairwise graph: g's variables first, then the hidden ones.
  const FactorGraph& graph() const { return pairwise_; }
  std::size_t numOriginalVariables() const { return original_; }
  // The factor of g that hidden variable h (an id >= numOriginalVariables()) stands for
  // (times the factors it absorbed).
  std::size_t factorOf(VarId h) const { return factorOf_[h - original_]; }

 private:
  FactorGraph pairwise_;
  std::size_t original_ = 0;
  std::vector<std::size_t> factorOf_;
};

}  // namespace loci
