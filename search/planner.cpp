#include "search/planner.h"

#include <algorithm>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "search/decomposed_planner.h"
#include "search/exhaustive_planner.h"

namespace loci::search {

namespace {

FutureCost futureCostOf(Policy p) {
  switch (p) {
    case Policy::Eq7:
      return FutureCost::Constant;
    case Policy::Eq9:
      return FutureCost::Proportional;
    case Policy::Eq8:
    case Policy::Exhaustive:
      break;
  }
  return FutureCost::SelfConsistent;
}

}  // namespace

std::string toString(Policy p) {
  switch (p) {
    case Policy::Eq7:
      return "eq7";
    case Policy::Eq8:
      return "eq8";
    case Policy::Eq9:
      return "eq9";
    case Policy::Exhaustive:
      break;
  }
  return "exhaustive";
}

Planner::Planner(const Params& params) : params_(params) {
  LOCI_REQUIRE(params.depth >= 1, "search planner: the depth must be at least 1");
}

Lookahead Planner::lookahead(const BeliefState& state) const {
  if (params_.policy == Policy::Exhaustive)
    return ExhaustivePlanner({params_.depth, futureCostOf(params_.policy), params_.maxSequences}).lookahead(state);
  return DecomposedPlanner({params_.depth, futureCostOf(params_.policy), true, params_.maxSequences}).lookahead(state);
}

Plan Planner::plan(const BeliefState& from) const {
  Plan out;
  BeliefState state = from;
  const Stopwatch clock;
  while (const auto a = nextAction(state)) {
    out.sequence.push_back(*a);
    if (!(1 - state.successProbability(*a) > 0)) break;  // it cannot fail: the search ends
    state.fail(*a);
  }
  out.milliseconds = clock.milliseconds();
  out.msPerAction = out.milliseconds / static_cast<double>(std::max<std::size_t>(1, out.sequence.size()));
  out.cost = evaluateSequence(from, out.sequence);
  return out;
}

}  // namespace loci::search
