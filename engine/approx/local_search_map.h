// Approximate MAP by stochastic local search, for models with hard constraints.
//
// Objective, compared lexicographically: first the number of factors at zero at x
// (hard violations, V(x)), then the log score S(x) = sum_a log f_a(x_a) over the others.
// Each step changes one variable:
//   repair (V > 0): pick a violated factor at random; with probability `noise` set one of
//     its variables to a random state, otherwise make the change among its variables
//     and states that is best under the objective (WalkSAT-style min-conflicts);
//   improve (V = 0): iterated conditional modes, x_v <- argmax_s S(x | x_v = s) while
//     V stays 0, sweeping until no change.
// Restarts perturb the best feasible assignment so far. The result keeps the best
// assignment seen; MapResult.feasible says whether it satisfies every hard constraint,
// so an infeasible answer is never silent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

struct LocalSearchMapParams {
  std::size_t maxFlipsPerRestart = 20000;  // repair steps before giving up a restart
  std::size_t restarts = 40;               // perturbation rounds after the first descent
  double noise = 0.2;                      // chance of a random repair move
  double perturbFraction = 0.3;            // at most this share of variables is randomised on restart
  double timeLimitSeconds = 10.0;
  std::uint64_t seed = 1;
};

class LocalSearchMap {
 public:
  using Params = LocalSearchMapParams;

  LocalSearchMap() = default;
  explicit LocalSearchMap(Params p) : params_(p) {}

  // Starts from `initial` (indexed by VarId; all zeros when empty).
  MapResult run(const FactorGraph& g, std::vector<std::size_t> initial = {}) const;

 private:
  Params params_;
};

}  // namespace loci
