// The baseline policy: a plain exhaustive search over every sequence of up to `depth`
// distinct available actions from the current belief state, each valued by eqs. (4)-(6)
// with the chosen future-cost approximation (lookahead.h); the first action of the
// cheapest sequence is executed. The number of sequences grows as A^depth (A actions).
// Ties go to the sequence enumerated first (actions in index order).
#pragma once

#include <cstddef>
#include <optional>

#include "search/belief_state.h"
#include "search/lookahead.h"

namespace loci::search {

struct ExhaustivePlannerParams {
  std::size_t depth = 3;  // >= 1
  FutureCost futureCost = FutureCost::SelfConsistent;
  // A look-ahead of more sequences than this is refused (ModelTooLarge), never a hang.
  double maxSequences = 1e8;
};

class ExhaustivePlanner {
 public:
  using Params = ExhaustivePlannerParams;
  explicit ExhaustivePlanner(const Params& params = {});

  // The best sequence to the depth; empty when the state has stopped.
  Lookahead lookahead(const BeliefState& state) const;
  std::optional<std::size_t> nextAction(const BeliefState& state) const { return lookahead(state).first(); }

 private:
  Params params_;
};

}  // namespace loci::search
