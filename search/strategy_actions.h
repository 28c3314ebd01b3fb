// The actions of one room of a derived search problem (search/problem_derivation.h):
// every strategy of every configuration of the room (SearchStrategy::allFor), evaluated
// from the room's entry with mass 1 (search/strategy_evaluator.h), giving
//  - cost_success, cost_failure: the evaluation's, plus the room's exploration cost (a
//    placeholder's; 0 for a known room);
//  - detect(a, c): for a's own configuration the evaluation's detection; for the room's
//    other configurations StrategyEvaluation::detect of c's direct density (entries of
//    0 left out);
//  - after_failed: once action a has failed, action b (same room) costs less when
//      * a's landmark steps searched landmarks that b searches first: with F those
//        landmarks and w = min over F of P(found | a failed), the smallest of the
//        found-probabilities (a deeper landmark is found only when the outer ones
//        were), b's costs become w C(b with F located at a's assumed poses and not
//        searched) + (1 - w) C(b), each cost separately;
//      * the room is a placeholder: a has explored it, so b's exploration cost is gone.
//    An entry is listed when one of its costs is below b's own.
// The explicit problem keeps detect(b, c) as it was before a; only the costs change.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "search/derived_problem.h"
#include "search/problem.h"
#include "search/strategy_evaluator.h"

namespace loci {

struct RoomActions {
  std::vector<search::Action> actions;  // after_failed and detect by problem indices
  std::vector<DerivedAction> derived;
};

// `configurations`: the room's configurations with their problem indices; `firstAction`
// the problem index its first action will have.
RoomActions roomActions(const StrategyEvaluator& evaluator, const Eigen::Vector2d& entry, std::size_t room,
                        double explorationCost,
                        const std::vector<std::pair<std::size_t, const SearchConfiguration*>>& configurations,
                        std::size_t firstAction);

}  // namespace loci
