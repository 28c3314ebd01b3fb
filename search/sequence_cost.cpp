#include "search/sequence_cost.h"

#include "engine/base/error.h"

namespace loci::search {

SequenceCost evaluateSequence(const BeliefState& from, std::span<const std::size_t> sequence) {
  const Problem& problem = from.problem();
  std::vector<char> seen(problem.numActions(), 0);
  for (std::size_t a : sequence) {
    LOCI_REQUIRE(a < problem.numActions(), "sequence cost: no action " + std::to_string(a));
    LOCI_REQUIRE(!seen[a] && !from.executed(a),
                 "sequence cost: action '" + problem.action(a).id + "' would run twice (each runs at most once)");
    seen[a] = 1;
  }
  SequenceCost out;
  BeliefState state = from;
  double q = 1, c = 0;
  bool ended = false;
  for (std::size_t a : sequence) {
    out.stop = state.stopReason();
    if ((ended = out.stop != StopReason::None)) break;
    const double p = state.successProbability(a);
    const ActionCosts k = state.costs(a);
    c += q * (p * k.success + (1 - p) * k.failure);
    q *= 1 - p;
    out.steps.push_back({a, p, k, q, c});
    if ((ended = !(1 - p > 0))) {
      out.stop = StopReason::CertainSuccess;
      break;
    }
    state.fail(a);
  }
  if (!ended) out.stop = state.stopReason();  // did the sequence run to the stop?
  out.expectedCost = c;
  out.failureProbability = q;
  return out;
}

}  // namespace loci::search
