// Many marginals from one table with few passes over it: the junction tree computes
// every variable marginal and factor marginal clique by clique this way.
//
// serve(): first sum out what no target needs; with many targets, split them in two by
// their last variable and, when both halves need only part of the table, serve each
// from its own (smaller) marginal; otherwise split on a variable v that few targets
// hold, serving those without v from the table with v summed out (half the size or
// less) and the rest recursively. Pairwise marginals of a k-variable clique then cost
// O(table) instead of O(k * table).
#pragma once

#include <cstddef>
#include <vector>

#include "engine/graph/factor.h"

namespace loci {

// A marginal wanted: over `scope` (any order), normalised, written to *out.
struct MarginalTarget {
  std::vector<VarId> scope;
  Factor* out;
};

class MarginalServer {
 public:
  // `scratch` (capacity doubles) is memory the caller no longer needs; nested tables
  // are stacked there, larger ones get their own buffers.
  MarginalServer(double* scratch, std::size_t capacity) : base_(scratch), capacity_(capacity) {}

  // Every target's scope must be a subset of vars; values are laid out first var fastest.
  void serve(const double* values, const std::vector<VarId>& vars, const std::vector<std::size_t>& cards,
             std::vector<MarginalTarget*> targets);

 private:
  class Block;  // a LIFO piece of the scratch memory
  double* base_;
  std::size_t capacity_;
  std::size_t top_ = 0;
};

}  // namespace loci
