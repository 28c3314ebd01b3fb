#include "search/exhaustive_planner.h"

#include "engine/base/error.h"

namespace loci::search {

namespace {

struct Search {
  const FutureCostModel model;
  const std::size_t depth;
  Projection pr;
  std::vector<std::size_t> path;
  Lookahead best;

  void leaf(bool stopped) {
    ++best.leaves;
    const double v = model.leafValue(pr, stopped);
    if (v < best.value) {
      best.value = v;
      best.sequence = path;
    }
  }

  void descend() {
    if (!path.empty() && pr.belowThreshold()) return leaf(true);
    const std::size_t n = pr.problem().numActions();
    bool any = false;
    for (std::size_t a = 0; a < n; ++a) {
      if (!pr.available(a)) continue;
      if (path.size() == depth) return leaf(false);  // an action is left: estimate the rest
      any = true;
      path.push_back(a);
      pr.push(a);
      descend();
      pr.pop();
      path.pop_back();
    }
    if (!any) leaf(true);
  }
};

}  // namespace

ExhaustivePlanner::ExhaustivePlanner(const Params& params) : params_(params) {
  LOCI_REQUIRE(params.depth >= 1, "exhaustive planner: the depth must be at least 1");
}

Lookahead ExhaustivePlanner::lookahead(const BeliefState& state) const {
  if (state.stopReason() != StopReason::None) return {};
  const Problem& p = state.problem();
  std::size_t open = 0;
  for (std::size_t a = 0; a < p.numActions(); ++a) open += state.available(a);
  double sequences = 1;
  for (std::size_t k = 0; k < params_.depth && k < open; ++k) sequences *= static_cast<double>(open - k);
  requireLookaheadSize(sequences, params_.maxSequences,
                       "exhaustive planner: depth " + std::to_string(params_.depth) + " over " + std::to_string(open) +
                           " actions");
  Search s{{params_.futureCost, state.absent(), p.futureCost()}, params_.depth, state.projection(), {}, {}};
  s.descend();
  return s.best;
}

}  // namespace loci::search
