// Exact inference by enumerating every joint assignment: the reference the other
// algorithms are tested against, and a solver for tiny models.
//   Z = sum_x prod_a f_a(x_a),  p(x_v = s) = (1/Z) sum_{x: x_v = s} prod_a f_a(x_a),
//   x* = argmax_x sum_a log f_a(x_a)  (ties: the first in enumeration order, variable 0
//   changing fastest).
// All sums run in the log domain, so tiny products do not underflow.
#pragma once

#include <cstddef>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

struct BruteForceParams {
  std::size_t maxStates = std::size_t{1} << 24;  // refuse larger joint spaces
};

class BruteForce {
 public:
  using Params = BruteForceParams;

  BruteForce() = default;
  explicit BruteForce(Params p) : params_(p) {}

  // Marginals, factor marginals, log Z and the MAP assignment. Throws
  // InconsistentEvidence when Z = 0, ModelTooLarge above maxStates.
  InferenceResult run(const FactorGraph& g, const Evidence& e = {}) const;

 private:
  Params params_;
};

}  // namespace loci
