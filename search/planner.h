// The search policies as one choice, and the whole plan under repeated failure: ask the
// policy for an action, assume it failed (eq. 2), ask again, until the stop rule; the
// plan's expected cost is then eq. (6) over the sequence from the start state (E = 0 at
// the stop). Eq7/Eq8/Eq9 are the decomposed planner (decomposed_planner.h) with the
// future-cost approximation of that equation; Exhaustive is the baseline
// (exhaustive_planner.h) with eq. (8).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "search/belief_state.h"
#include "search/lookahead.h"
#include "search/sequence_cost.h"

namespace loci::search {

enum class Policy { Eq7, Eq8, Eq9, Exhaustive };
inline constexpr Policy kPolicies[] = {Policy::Eq7, Policy::Eq8, Policy::Eq9, Policy::Exhaustive};
// "eq7", "eq8", "eq9", "exhaustive": the names the CLI and the Python module print.
std::string toString(Policy p);

struct PlannerParams {
  Policy policy = Policy::Eq8;
  std::size_t depth = 3;     // look-ahead depth n, >= 1
  double maxSequences = 1e8;  // larger look-aheads are refused (ModelTooLarge)
};

struct Plan {
  std::vector<std::size_t> sequence;  // the actions, assuming each failed
  SequenceCost cost;                  // of the sequence from the start state; cost.stop says why it ended
  double milliseconds = 0;            // planning time (every replanning)
  double msPerAction = 0;             // milliseconds / actions (the stop decision when none)
};

class Planner {
 public:
  using Params = PlannerParams;
  explicit Planner(const Params& params = {});

  const Params& params() const { return params_; }
  Lookahead lookahead(const BeliefState& state) const;
  // None once the state has stopped.
  std::optional<std::size_t> nextAction(const BeliefState& state) const { return lookahead(state).first(); }
  Plan plan(const BeliefState& from) const;
  Plan plan(const Problem& problem) const { return plan(BeliefState(problem)); }

 private:
  Params params_;
};

}  // namespace loci::search
